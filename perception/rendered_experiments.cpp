#include "perception/rendered_experiments.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/check.hpp"
#include "common/svg_plot.hpp"
#include "devices/cog_sim.hpp"
#include "devices/renderer.hpp"
#include "devices/trainer.hpp"
#include "devices/vocabulary.hpp"
#include "perception/experiments.hpp"
#include "perception/head_controller.hpp"
#include "perception/vision_pipeline.hpp"

namespace cog::perception {
namespace {

constexpr double kDeg = 180.0 / kPi;

// ---------------------------------------------------------------- the rig
/// PD gains holding one torque joint at its posture (N*m/rad, N*m*s/rad).
struct Hold {
  double kp, kd;
};
Hold hold_gains(std::string_view joint) {
  if (joint == "hip_a" || joint == "hip_b") return {400, 40};
  if (joint == "yoke") return {100, 10};
  if (joint == "r_thumb" || joint == "r_paddle") return {0.5, 0.02};
  if (joint.find("wr_") != std::string_view::npos) return {4, 0.2};
  if (joint.find("elbow") != std::string_view::npos || joint.find("sh_c") != std::string_view::npos) return {15, 1};
  return {40, 3};
}

/// The simulated robot, its trainer and one renderer, stepped in a plain loop.
struct Rig {
  std::unique_ptr<devices::CogSim> sim;
  devices::Trainer trainer;
  std::unique_ptr<devices::Renderer> renderer;
  std::array<double, devices::kTorqueJoints.size()> posture{};  ///< held joint angles (rad)
  /// If set, replaces the posture at each step (time-varying targets, e.g. a moving arm).
  std::function<void(double t, std::array<double, devices::kTorqueJoints.size()>&)> posture_at;
  std::array<Hold, devices::kTorqueJoints.size()> gains{};
  long last_frame = -1;

  explicit Rig(std::uint64_t seed) {
    devices::CogSimParams p;
    p.seed = seed;
    sim = devices::make_cog_sim(p);
    trainer = devices::make_trainer(*sim);
    renderer = std::make_unique<devices::Renderer>(*sim);
    for (std::size_t i = 0; i < devices::kTorqueJoints.size(); ++i) {
      posture[i] = devices::joint_angle(*sim, devices::kTorqueJoints[i]);
      gains[i] = hold_gains(devices::kTorqueJoints[i]);
    }
  }
  double now() const { return devices::sim_time(*sim); }

  /// One 1 ms physics step with the PD hold and the trainer.
  void step() {
    if (posture_at) posture_at(now(), posture);
    std::vector<double> tau(devices::kTorqueJoints.size());
    for (std::size_t i = 0; i < tau.size(); ++i) {
      const auto j = devices::kTorqueJoints[i];
      const double lim = devices::torque_limit(*sim, j);
      const double u = gains[i].kp * (posture[i] - devices::joint_angle(*sim, j)) - gains[i].kd * devices::joint_velocity(*sim, j);
      tau[i] = std::clamp(u, -lim, lim);
    }
    devices::set_torques(*sim, tau);
    devices::trainer_step(trainer, *sim, 1);
  }

  /// Steps until robot time t_end; calls on_frame(t) at each new 30 fps camera frame.
  void run_until(double t_end, const std::function<void(double)>& on_frame) {
    while (now() < t_end - 1e-9) {
      step();
      const long f = devices::frame_index(now());
      if (f != last_frame) {
        last_frame = f;
        on_frame(now());
      }
    }
  }

  cv::Mat render(std::string_view camera) {
    const devices::Image im = renderer->render(*sim, camera);
    return cv::Mat(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.rgb.data())).clone();
  }

  HeadPose head_pose() const {
    HeadPose q;
    for (std::size_t i = 0; i < kHeadJoints; ++i) q[i] = devices::encoder_angle(*sim, devices::kHeadJoints[i]);
    return q;
  }

  /// Holds the head at a pose (position targets, no rates).
  void set_head(const HeadPose& q) {
    for (std::size_t i = 0; i < kHeadJoints; ++i) devices::set_joint_angle(*sim, devices::kHeadJoints[i], q[i]);
  }

  void command_head(const HeadVelocities& v) {
    for (std::size_t i = 0; i < kHeadJoints; ++i) devices::set_head_velocity(*sim, devices::kHeadJoints[i], v[i]);
  }

  Eigen::Vector3d world(int body) const {
    const double* p = sim->data->xpos + 3 * body;
    return {p[0], p[1], p[2]};
  }
  Eigen::Matrix3d torso_rotation() const {
    const int torso = devices::require_id(*sim, mjOBJ_BODY, "torso");
    Eigen::Matrix3d r;
    for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = sim->data->xmat[9 * torso + i];
    return r;
  }
  /// The right wide camera's optical axis as shoulder-frame (torso) gaze angles.
  GazeAngles camera_gaze() const {
    const int cam = devices::require_id(*sim, mjOBJ_CAMERA, "right_wide");
    const double* m = sim->data->cam_xmat + 9 * cam;
    const Eigen::Vector3d axis(-m[2], -m[5], -m[8]);  // MuJoCo cameras look along their -z
    return to_gaze(torso_rotation().transpose() * axis);
  }
  /// Direction from the right wide camera to a world point as shoulder-frame gaze angles.
  GazeAngles true_gaze(const Eigen::Vector3d& p) const {
    const int cam = devices::require_id(*sim, mjOBJ_CAMERA, "right_wide");
    const double* c = sim->data->cam_xpos + 3 * cam;
    return to_gaze(torso_rotation().transpose() * (p - Eigen::Vector3d(c[0], c[1], c[2])));
  }
  static GazeAngles to_gaze(const Eigen::Vector3d& d) {
    return {std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y()))};
  }
  /// Pixel (right wide) of a world point and its apparent radius for a sphere of radius r_m.
  bool project(const Eigen::Vector3d& p, double r_m, cv::Point2d& px, double& r_px) const {
    const auto pr = devices::project_point(*sim, "right_wide", {p.x(), p.y(), p.z()});
    if (pr.depth <= 0) return false;
    px = {pr.x, pr.y};
    r_px = r_m * (0.5 * devices::kImageSize / std::tan(0.5 * 120.0 / kDeg)) / pr.depth;
    return true;
  }
  int body(std::string_view name) const { return devices::require_id(*sim, mjOBJ_BODY, name); }
};

/// World points sampled on a body's geoms (capsules along their axis), with their radii.
struct Probe {
  Eigen::Vector3d p;
  double r;
};
std::vector<Probe> geom_probes(const Rig& rig, int body) {
  std::vector<Probe> out;
  const mjModel* m = rig.sim->model.get();
  const mjData* d = rig.sim->data.get();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    const Eigen::Vector3d c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    const double r = m->geom_size[3 * g];
    if (m->geom_type[g] == mjGEOM_CAPSULE || m->geom_type[g] == mjGEOM_CYLINDER) {
      const double half = m->geom_size[3 * g + 1];
      const Eigen::Vector3d axis(d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5], d->geom_xmat[9 * g + 8]);
      for (int k = -3; k <= 3; ++k) out.push_back({c + axis * (half * k / 3.0), r});
    } else {
      out.push_back({c, m->geom_type[g] == mjGEOM_BOX ? std::max({r, m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]}) : r});
    }
  }
  return out;
}

/// Whether pixel q lies on (within slack_px of) any probe's image disc.
bool lands_on(const Rig& rig, const std::vector<Probe>& probes, cv::Point q, double slack_px) {
  for (const Probe& pr : probes) {
    cv::Point2d px;
    double r;
    if (!rig.project(pr.p, pr.r, px, r)) continue;
    if (std::hypot(q.x - px.x, q.y - px.y) <= r + slack_px) return true;
  }
  return false;
}

// ------------------------------------------------------------ figure output
std::string ensure_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  COG_REQUIRE(!ec, "cannot create " << dir << ": " << ec.message());
  return dir;
}

void write_png(const std::string& path, const cv::Mat& rgb_or_grey) {
  cv::Mat out;
  if (rgb_or_grey.channels() == 3) cv::cvtColor(rgb_or_grey, out, cv::COLOR_RGB2BGR);
  else out = rgb_or_grey;
  cv::Mat big;
  cv::resize(out, big, cv::Size(), 3, 3, cv::INTER_NEAREST);  // 384x384, easier to look at
  COG_REQUIRE(cv::imwrite(path, big), "cannot write " << path);
}

void draw_regions(cv::Mat& rgb, const std::vector<Region>& regions, const cv::Scalar& colour) {
  for (const Region& r : regions) {
    if (r.shape == Region::Shape::kDisc) cv::circle(rgb, cv::Point(cvRound(r.centre.x), cvRound(r.centre.y)), cvRound(r.radius), colour, 1);
    else cv::rectangle(rgb, r.box, colour, 1);
  }
}

/// One frame of Figure 4-7 / 4-8: the camera image, each filter's response with its
/// regions, and the attention map with its centre; as PNGs named <prefix>_<what>.png.
std::vector<std::string> write_filter_frames(const std::string& dir, const std::string& prefix, const cv::Mat& rgb,
                                             const VisionState& s, const VisionOutput& o) {
  std::vector<std::string> files;
  std::vector<cv::Mat> panels;
  auto save = [&](const std::string& what, const cv::Mat& m) {
    const std::string path = dir + "/" + prefix + "_" + what + ".png";
    write_png(path, m);
    files.push_back(path);
    panels.push_back(m.channels() == 3 ? m.clone() : cv::Mat());
  };
  save("camera", rgb);
  const cv::Scalar box(255, 255, 0);
  auto filter_view = [&](const cv::Mat& response, Filter f) {
    cv::Mat u8, rgb_view;
    response.convertTo(u8, CV_8U);
    cv::cvtColor(u8, rgb_view, cv::COLOR_GRAY2RGB);
    draw_regions(rgb_view, o.regions[static_cast<std::size_t>(f)], box);
    save(kFilterNames[static_cast<std::size_t>(f)], rgb_view);
  };
  filter_view(s.vividness.chroma, Filter::kVividness);
  filter_view(s.skin.skin, Filter::kSkin);
  filter_view(s.motion.moving, Filter::kMotion);
  cv::Mat att, att_rgb;
  double mx = 0;
  cv::minMaxLoc(s.attention.map, nullptr, &mx);
  s.attention.map.convertTo(att, CV_8U, mx > 0 ? 255.0 / mx : 0.0);
  cv::cvtColor(att, att_rgb, cv::COLOR_GRAY2RGB);
  if (o.attention.valid) cv::drawMarker(att_rgb, o.attention.centre, cv::Scalar(255, 0, 0), cv::MARKER_CROSS, 12, 2);
  save("attention", att_rgb);
  cv::Mat marked = rgb.clone();
  if (o.attention.valid) cv::drawMarker(marked, o.attention.centre, cv::Scalar(255, 0, 0), cv::MARKER_CROSS, 12, 2);
  if (o.target_valid) cv::circle(marked, o.tracker.position, 4, cv::Scalar(0, 255, 0), 1);
  save("centre", marked);
  // All six panels in one picture: camera, vividness, skin / motion, attention, centre.
  cv::Mat top, bottom, all;
  cv::hconcat(std::vector<cv::Mat>{panels[0], panels[1], panels[2]}, top);
  cv::hconcat(std::vector<cv::Mat>{panels[3], panels[4], panels[5]}, bottom);
  cv::vconcat(top, bottom, all);
  const std::string path = dir + "/" + prefix + "_panels.png";
  write_png(path, all);
  files.push_back(path);
  return files;
}

SvgSeries series(std::string label, std::string colour, bool scatter = false) {
  SvgSeries s;
  s.label = std::move(label);
  s.color = std::move(colour);
  s.scatter = scatter;
  return s;
}

HeadPose pose_of(double neck_tilt = 0, double neck_pan = 0) {
  HeadPose q;
  q.fill(0);
  q[static_cast<std::size_t>(HeadJoint::kNeckTilt)] = neck_tilt;
  q[static_cast<std::size_t>(HeadJoint::kNeckPan)] = neck_pan;
  return q;
}

// ------------------------------------------------------------- attention
struct SceneResult {
  long frames = 0, hits = 0;
  std::vector<std::string> files;
  double fraction() const { return frames ? static_cast<double>(hits) / frames : 0.0; }
};

/// Runs a still-head scene and counts frames whose centre of attention lands on `bodies`.
SceneResult attention_scene(Rig& rig, const std::string& dir, const std::string& prefix, double duration_s,
                            double figure_at_s, const std::vector<int>& bodies, double slack_px, SvgChart& chart,
                            const std::string& colour) {
  VisionParams vp = make_vision_params();
  VisionState vs;
  SceneResult res;
  const HeadPose pose = rig.head_pose();
  bool figure_done = false;
  auto hits = series(prefix + ": on target", colour, true);
  rig.run_until(rig.now() + duration_s, [&](double t) {
    const cv::Mat rgb = rig.render("right_wide");
    const VisionOutput o = vision_step(vp, vs, rgb, pose);
    if (t < 0.5) return;  // let the saliency map fill (δ = 0.8: 0.5 s is 15 frames)
    if (!o.attention.valid) {
      ++res.frames;
      return;
    }
    std::vector<Probe> probes;
    for (int b : bodies) {
      auto p = geom_probes(rig, b);
      probes.insert(probes.end(), p.begin(), p.end());
    }
    const bool hit = lands_on(rig, probes, o.attention.centre, slack_px);
    ++res.frames;
    if (hit) ++res.hits;
    hits.points.emplace_back(t, hit ? 1.0 : 0.0);
    if (!figure_done && t >= figure_at_s) {
      figure_done = true;
      res.files = write_filter_frames(dir, prefix, rgb, vs, o);
    }
  });
  chart.add(hits);
  return res;
}

// ------------------------------------------------------- the closed loop
/// Vision on the right wide camera driving the head through head_controller_step, once per
/// frame (dt = 1/30 s); optionally with the left wide camera for vergence.
/// Vision parameters of the closed-loop experiments: the defaults, except that a held target
/// is dropped once its saliency falls below half the attention maximum (default 0.1). In the
/// rendered room the wide camera sees the table and floor as large uniform areas; a patch of
/// them always matches itself, and with the default the tracker would sit on one for its
/// full 3 s while the trainer waves a toy in view.
VisionParams loop_vision_params() {
  VisionParams p = make_vision_params();
  p.switch_saliency_ratio = 0.8;
  p.tracker.min_patch_std = 6;
  p.tracker.max_relative_error = 0.8;
  p.acquire_still_frames = 2;
  p.attention.initial_weights[static_cast<std::size_t>(Filter::kVividness)] = 2.0;
  return p;
}

struct Looker {
  VisionParams vp = loop_vision_params();
  VisionState vs;
  HeadControllerParams hp;
  HeadControllerState hs;
  bool use_left = false;
  bool move_head = true;  ///< false: vision only, the head holds still
  cv::Mat last_rgb;

  VisionOutput frame(Rig& rig) {
    last_rgb = rig.render("right_wide");
    const cv::Mat left = use_left ? rig.render("left_wide") : cv::Mat();
    const HeadPose pose = rig.head_pose();
    const VisionOutput o = vision_step(vp, vs, last_rgb, pose, left);
    if (!move_head) return o;
    HeadControllerInput in;
    in.pose = pose;
    in.target_valid = o.target_valid;
    in.target_pixel = cv::Point2d(o.tracker.position.x, o.tracker.position.y);
    const auto g = devices::read_gyro(*rig.sim).angular_velocity;
    in.gyro = Eigen::Vector3d(g[0], g[1], g[2]);
    in.vergence_velocity = o.left_eye_vergence_velocity;
    in.dt = 1.0 / devices::kFramesPerSecond;
    rig.command_head(head_controller_step(hp, hs, vp.camera, in));
    return o;
  }
};

/// Parks the person behind the robot, out of every camera's view.
void park_person(Rig& rig) { devices::walk_person(rig.trainer, {{0.0, -2.5, 0.0}}); }

/// Tidies the table: every toy but `keep` is put on the floor behind the robot (scene set-up).
void tidy_toys(Rig& rig, std::string_view keep) {
  mjModel* m = rig.sim->model.get();
  mjData* d = rig.sim->data.get();
  double y = -0.6;
  for (std::string_view toy : devices::kToys) {
    if (toy == keep) continue;
    const int j = devices::require_id(*rig.sim, mjOBJ_JOINT, toy);
    double* q = d->qpos + m->jnt_qposadr[j];
    q[0] = -1.2;
    q[1] = y;
    q[2] = 0.05;
    y += 0.4;
    double* v = d->qvel + m->jnt_dofadr[j];
    std::fill(v, v + 6, 0.0);
  }
  mj_forward(m, d);
}

/// The head looking down at the table (neck and eyes tilted down).
HeadPose table_pose() {
  HeadPose q = pose_of(-0.45);
  q[static_cast<std::size_t>(HeadJoint::kEyeTilt)] = -0.25;
  return q;
}

nlohmann::json feature_json(const FeatureVector& f) { return nlohmann::json(std::vector<double>(f.begin(), f.end())); }

/// Mean eye/features of a toy held still in front of the still, level head: the feature
/// vector (target_features, over the filters' images of each frame) of the 16x16 window
/// centred on the toy's image. In this scene the attention system prefers the trainer's
/// skin-toned hand just below the toy (skin + the floor's vivid box), so the window is
/// placed on the toy from its known position rather than from the tracker; how often the
/// tracker itself was on the toy is reported beside it.
struct ToyFeatures {
  FeatureVector mean{};
  long frames = 0, tracker_on_toy = 0;
};
ToyFeatures toy_features(std::uint64_t seed, const std::string& toy, bool fast, const std::string& png) {
  Rig rig(seed);
  park_person(rig);
  tidy_toys(rig, toy);
  Looker look;
  look.move_head = false;
  const double move = fast ? 1.0 : 1.5, hold = fast ? 1.5 : 5.0;
  devices::present_object(rig.trainer, *rig.sim, toy, 0.1, 0.0, 0.1, toy == "red_ball" ? 0.15 : 0.12, move, hold);
  ToyFeatures r;
  const int body = rig.body(toy);
  const double t0 = 0.1 + move + 0.3, t1 = 0.1 + move + hold;
  rig.run_until(t1, [&](double t) {
    const VisionOutput o = look.frame(rig);
    if (t < t0) return;
    cv::Point2d px;
    double rad = 0;
    COG_CHECK(rig.project(rig.world(body), 0.03, px, rad), "features: the " << toy << " is behind the camera");
    const cv::Point c(cvRound(px.x), cvRound(px.y));
    COG_CHECK(c.inside(cv::Rect(0, 0, look.vp.width, look.vp.height)), "features: the " << toy << " is out of view");
    const FeatureVector f = target_features(look.vp.features, look.last_rgb, look.vs.vividness.chroma,
                                            look.vs.skin.skin, look.vs.motion.moving, c);
    for (std::size_t i = 0; i < kFeatureCount; ++i) r.mean[i] += f[i];
    if (o.target_valid && lands_on(rig, geom_probes(rig, body), o.tracker.position, 1.0)) ++r.tracker_on_toy;
    if (r.frames == 10) {
      write_filter_frames(std::filesystem::path(png).parent_path().string(), toy, look.last_rgb, look.vs, o);
      cv::Mat marked = look.last_rgb.clone();
      cv::rectangle(marked, feature_window(look.vp.features, marked.size(), c), cv::Scalar(255, 255, 0), 1);
      write_png(png, marked);
    }
    ++r.frames;
  });
  COG_CHECK(r.frames > 0, "features: no frames with the " << toy << " held");
  for (double& x : r.mean) x /= static_cast<double>(r.frames);
  return r;
}

}  // namespace

nlohmann::json attention_experiment(const ExperimentContext& ctx) {
  const std::string dir = ensure_dir(ctx.out_dir + "/attention");
  // Fast: the person's walk over 4 s (over 2 s it crossed the room at 3.7 m/s), the arm's swing over 2 s.
  const double walk = ctx.fast ? 4.0 : 12.0, swing = ctx.fast ? 2.0 : 12.0;
  nlohmann::json j;
  SvgChart chart("Centre of attention on the person (Fig. 4-7) and on the hand (Fig. 4-8)", "robot time (s)",
                 "1 = on target");
  {
    // Figure 4-7: the head still, a person walks across the room in front of the robot.
    Rig rig(ctx.seed);
    rig.set_head(pose_of(-0.05));
    devices::walk_person(rig.trainer, {{0.0, 2.3, 1.6}, {walk * 0.5, 2.0, -1.4}, {walk, 2.4, 1.2}});
    const SceneResult r = attention_scene(rig, dir, "person", walk, walk * 0.3, {rig.body("person")}, 3.0,
                                          chart, "#1f77b4");
    j["person"] = {{"frames", r.frames}, {"fraction_on_person", r.fraction()}, {"figures", r.files}};
    j["fraction_on_person"] = r.fraction();
  }
  {
    // Figure 4-8: the head tilted down, the right arm swings through the view; the person stands aside.
    Rig rig(ctx.seed + 1);
    rig.set_head(pose_of(-0.45, -0.2));
    const std::size_t sh_a = devices::torque_joint_index("r_sh_a"), elbow = devices::torque_joint_index("r_elbow"),
                      sh_c = devices::torque_joint_index("r_sh_c");
    rig.posture_at = [=](double t, auto& q) {
      const double ph = 2 * kPi * 0.4 * t;
      q[sh_a] = 0.9 + 0.35 * std::sin(ph);
      q[elbow] = 1.1 + 0.4 * std::sin(ph + 1.0);
      q[sh_c] = 0.3 * std::sin(0.5 * ph);
    };
    std::vector<int> hand = {rig.body("r_hand"), rig.body("r_thumb_digit"), rig.body("r_finger_digit"),
                             rig.body("r_paddle_digit")};
    const SceneResult r = attention_scene(rig, dir, "arm", swing, swing * 0.4, hand, 4.0, chart, "#d62728");
    j["arm"] = {{"frames", r.frames}, {"fraction_on_hand", r.fraction()}, {"figures", r.files}};
    j["fraction_on_hand"] = r.fraction();
  }
  chart.write(dir + "/attention_hits.svg");
  j["figure"] = dir + "/attention_hits.svg";
  return j;
}

namespace {
/// The trainer carries the red ball up from the table to places left and right of the head
/// (0.3-0.35 m away), holds it, and puts it back; each trip passes through the view. One
/// trip when fast, three otherwise. Returns the robot time (s) when the last one is over.
double schedule_ball_trips(Rig& rig, bool fast) {
  struct Trip {
    double pan, tilt, dist;  // rad, rad, m in the head's frame at the trip's start
  };
  const std::vector<Trip> trips = fast ? std::vector<Trip>{{0.3, 0.2, 0.3}}
                                       : std::vector<Trip>{{0.3, 0.2, 0.3}, {-0.35, 0.3, 0.35}, {0.1, 0.0, 0.3}};
  const double move = 1.5, hold = fast ? 0.5 : 1.5;
  double t = 0.5;
  for (const Trip& tr : trips) {
    devices::present_object(rig.trainer, *rig.sim, "red_ball", t, tr.pan, tr.tilt, tr.dist, move, hold);
    t += 2 * move + hold + 0.3;
  }
  return t;
}

/// trace.csv of the tracking run: per frame the ball's true pixel (projected from the sim)
/// beside what the tracker did, the gaze error and the head joints.
struct TrackingTrace {
  std::ofstream out;
  explicit TrackingTrace(const std::string& path) : out(path) {
    out << "t_s,carried,ball_x_px,ball_y_px,ball_r_px,target_valid,target_x_px,target_y_px,acquired,lost,switched,"
           "on_ball,on_hand,gaze_error_deg,neck_pan_rad,neck_tilt_rad,eye_r_pan_rad,eye_tilt_rad\n"
        << std::fixed << std::setprecision(3);
  }
  void row(const Rig& rig, const VisionOutput& o, const GazeSample& g, bool carried, bool on_ball, bool on_hand) {
    cv::Point2d px(-1, -1);
    double r = 0;
    rig.project(rig.world(rig.body("red_ball")), 0.035, px, r);
    out << g.time_s << ',' << carried << ',' << px.x << ',' << px.y << ',' << r << ',' << o.target_valid << ','
        << o.tracker.position.x << ',' << o.tracker.position.y << ',' << o.tracker.acquired << ',' << o.tracker.lost
        << ',' << o.switched << ',' << on_ball << ',' << on_hand << ',' << angle_between(g.gaze, g.target) * kDeg;
    const HeadPose q = rig.head_pose();
    for (HeadJoint j : {HeadJoint::kNeckPan, HeadJoint::kNeckTilt, HeadJoint::kEyeRightPan, HeadJoint::kEyeTilt})
      out << ',' << q[static_cast<std::size_t>(j)];
    out << '\n';
  }
};
}  // namespace

nlohmann::json tracking_experiment(const ExperimentContext& ctx) {
  const std::string dir = ensure_dir(ctx.out_dir + "/tracking");
  Rig rig(ctx.seed);
  park_person(rig);
  tidy_toys(rig, "red_ball");
  rig.set_head(table_pose());
  Looker look;
  look.use_left = true;
  const double t_end = schedule_ball_trips(rig, ctx.fast);
  const int ball = rig.body("red_ball"), hand = rig.body("trainer_present");
  const double table_top = 0.72;
  std::vector<GazeSample> trace;
  auto gaze = series("gaze pan", "#1f77b4"), truth = series("red ball pan", "#d62728", true);
  auto gaze_t = series("gaze tilt", "#2ca02c"), truth_t = series("red ball tilt", "#ff7f0e", true);
  long frames = 0, on_ball = 0, on_carried = 0;
  std::vector<double> distances;
  int saved = 0;
  TrackingTrace csv(dir + "/trace.csv");
  rig.run_until(t_end, [&](double now) {
    const VisionOutput o = look.frame(rig);
    const bool carried = rig.world(ball).z() > table_top + 0.1;  // off the table, in the trainer's hand
    // The ball's true image (projected from the sim) against the tracker's target pixel.
    const bool hit_ball = o.target_valid && lands_on(rig, geom_probes(rig, ball), o.tracker.position, 1.0);
    const bool hit_hand = o.target_valid && lands_on(rig, geom_probes(rig, hand), o.tracker.position, 1.0);
    GazeSample g;
    g.time_s = now;
    g.gaze = rig.camera_gaze();
    g.target = rig.true_gaze(rig.world(ball));
    csv.row(rig, o, g, carried, hit_ball, hit_hand);
    if (!carried) return;
    if (saved < 4 && frames % 30 == 0) {
      write_filter_frames(dir, "t" + std::to_string(saved), look.last_rgb, look.vs, o);
      ++saved;
    }
    ++frames;
    if (hit_ball) ++on_ball;
    if (hit_ball || hit_hand) ++on_carried;
    if (o.target_distance_m > 0 && std::isfinite(o.target_distance_m)) distances.push_back(o.target_distance_m);
    trace.push_back(g);
    gaze.points.emplace_back(now, g.gaze.pan * kDeg);
    truth.points.emplace_back(now, g.target.pan * kDeg);
    gaze_t.points.emplace_back(now, g.gaze.tilt * kDeg);
    truth_t.points.emplace_back(now, g.target.tilt * kDeg);
  });
  COG_CHECK(!trace.empty(), "tracking: the ball never left the table");
  // On target: within 8 degrees (the ball at 0.4-0.5 m is 8-10 degrees across, and the
  // camera axis is judged against the ball's centre seen from the camera).
  const double tol = 8.0 / kDeg;
  const GazeScore sc = score_gaze_trace(trace, tol);
  SvgChart chart("Tracking the red ball (closed loop, rendered)", "robot time (s)", "angle (deg)");
  chart.add(gaze).add(truth).add(gaze_t).add(truth_t);
  chart.write(dir + "/tracking.svg");
  nlohmann::json j;
  // time_on_target: fraction of the frames with the ball in the trainer's hand whose tracker
  // target lies on the ball's true image (projected from the sim, + 1 px), not on the hand.
  j["time_on_target"] = frames ? static_cast<double>(on_ball) / frames : 0.0;
  j["time_on_ball_or_hand"] = frames ? static_cast<double>(on_carried) / frames : 0.0;
  j["rms_error_deg"] = sc.rms_error_rad * kDeg;
  j["max_error_deg"] = sc.max_error_rad * kDeg;
  j["gaze_within_tolerance"] = sc.fraction_on_target;
  j["tolerance_deg"] = tol * kDeg;
  j["frames"] = frames;
  if (!distances.empty()) {
    std::sort(distances.begin(), distances.end());
    j["median_target_distance_m"] = distances[distances.size() / 2];
  }
  j["figure"] = dir + "/tracking.svg";
  j["trace"] = dir + "/trace.csv";
  return j;
}

nlohmann::json features_experiment(const ExperimentContext& ctx) {
  const std::string dir = ensure_dir(ctx.out_dir + "/features");
  const ToyFeatures red = toy_features(ctx.seed, "red_ball", ctx.fast, dir + "/red_ball.png");
  const ToyFeatures green = toy_features(ctx.seed, "green_tube", ctx.fast, dir + "/green_tube.png");
  // Background: the 16x16 window at the centre of the view straight ahead, nothing moving.
  Rig rig(ctx.seed);
  park_person(rig);
  rig.run_until(0.2, [](double) {});
  const cv::Mat rgb = rig.render("right_wide");
  FeatureParams fp;
  const cv::Point centre(devices::kImageSize / 2, devices::kImageSize / 2);
  const FeatureVector bg = compute_features(fp, rgb, rgb, centre);
  cv::Mat marked = rgb.clone();
  cv::rectangle(marked, feature_window(fp, marked.size(), centre), cv::Scalar(255, 255, 0), 1);
  write_png(dir + "/background.png", marked);
  nlohmann::json j;
  j["red_ball"] = feature_json(red.mean);
  j["green_tube"] = feature_json(green.mean);
  j["background"] = feature_json(bg);
  j["names"] = std::vector<std::string>(kFeatureNames.begin(), kFeatureNames.end());
  j["tracker_on_toy_fraction"] = {{"red_ball", static_cast<double>(red.tracker_on_toy) / red.frames},
                                   {"green_tube", static_cast<double>(green.tracker_on_toy) / green.frames}};
  j["frames_held"] = {{"red_ball", red.frames}, {"green_tube", green.frames}};
  j["red_minus_green"] = {{"red_ball", red.mean[0] - red.mean[1]}, {"green_tube", green.mean[0] - green.mean[1]}};
  j["figures"] = {dir + "/red_ball.png", dir + "/green_tube.png", dir + "/background.png"};
  return j;
}

nlohmann::json lesion_color_experiment(const ExperimentContext& ctx) {
  const std::string dir = ensure_dir(ctx.out_dir + "/lesion-color");
  const double duration = ctx.fast ? 4.0 : 30.0;
  SvgChart chart("Gaze tilt with and without the vividness filter (§8.4)", "robot time (s)", "gaze tilt (deg)");
  nlohmann::json j;
  for (const bool lesioned : {false, true}) {
    Rig rig(ctx.seed);
    // Activity in the room: the person wanders in front of the robot.
    std::vector<devices::PersonWaypoint> walk;
    for (int k = 0; k * 4.0 <= duration + 4.0; ++k)
      walk.push_back({k * 4.0, 2.0 + 0.5 * std::cos(1.3 * k), 1.4 * std::sin(0.9 * k + 0.5)});
    devices::walk_person(rig.trainer, walk);
    Looker look;
    if (lesioned) look.vp.attention.initial_weights[static_cast<std::size_t>(Filter::kVividness)] = 0.0;
    auto tilt = series(lesioned ? "vividness lesioned" : "intact", lesioned ? "#d62728" : "#1f77b4");
    double sum = 0;
    long n = 0;
    bool saved = false;
    rig.run_until(duration, [&](double t) {
      const VisionOutput o = look.frame(rig);
      if (t < 0.5) return;
      const double g = rig.camera_gaze().tilt * kDeg;
      sum += g;
      ++n;
      tilt.points.emplace_back(t, g);
      if (!saved && t >= 0.6 * duration) {
        saved = true;
        write_filter_frames(dir, lesioned ? "lesioned" : "intact", look.last_rgb, look.vs, o);
      }
    });
    chart.add(tilt);
    j[lesioned ? "mean_tilt_deg_lesioned" : "mean_tilt_deg_intact"] = n ? sum / n : 0.0;
  }
  chart.write(dir + "/gaze_tilt.svg");
  j["figure"] = dir + "/gaze_tilt.svg";
  j["duration_s"] = duration;
  return j;
}

void register_perception_experiments(ExperimentRegistry& reg) {
  reg.add(Experiment{"attention", "Figures 4-7 and 4-8: filters and attention on a walking person and the moving arm",
                     attention_experiment});
  reg.add(Experiment{"tracking", "§4.2.5: the head follows the red ball carried through the view", tracking_experiment});
  reg.add(Experiment{"features", "§4.2.6: eye/features of the red ball, the green tube and the background",
                     features_experiment});
  reg.add(Experiment{"lesion-color", "§8.4: where the gaze goes with the vividness filter lesioned",
                     lesion_color_experiment});
}

}  // namespace cog::perception
