#include "pamet/eye_arm_recording.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "devices/cog_sim.hpp"
#include "devices/renderer.hpp"
#include "devices/vocabulary.hpp"

namespace cog::pamet {

namespace {

/// PD gains holding a torque joint (N·m/rad, N·m·s/rad), on top of gravity compensation.
std::array<double, 2> gains(std::string_view joint) {
  if (joint == "hip_a" || joint == "hip_b") return {400, 40};
  if (joint == "yoke") return {100, 10};
  if (joint == "r_thumb" || joint == "r_paddle") return {0.5, 0.02};
  if (joint.find("wr_") != std::string_view::npos) return {6, 0.3};
  if (joint.find("elbow") != std::string_view::npos || joint.find("sh_c") != std::string_view::npos) return {20, 1.5};
  return {50, 4};
}

double min_jerk(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }

// The babble: smooth moves between random targets in the joints' ranges.
struct Babble {
  std::array<double, 4> from{}, to{};
  double t0 = 0, dur = 1;
  std::array<double, 4> at(double t) const {
    const double s = min_jerk(std::clamp((t - t0) / dur, 0.0, 1.0));
    std::array<double, 4> q{};
    for (std::size_t k = 0; k < 4; ++k) q[k] = from[k] + s * (to[k] - from[k]);
    return q;
  }
  void next(const EyeArmParams& p, double t, Rng& rng) {
    from = to;
    for (std::size_t k = 0; k < 4; ++k) to[k] = rng.uniform(p.lo[k], p.hi[k]);
    t0 = t;
    dur = rng.uniform(p.move_min_s, p.move_max_s);
  }
};

struct Rig {
  std::unique_ptr<devices::CogSim> sim;
  std::array<double, devices::kTorqueJoints.size()> target{};
  std::array<int, devices::kTorqueJoints.size()> dof{};
  std::array<std::size_t, 4> arm{};  // kTorqueJoints index of each babbling joint
  int palm = -1;

  explicit Rig(const EyeArmParams& p) {
    devices::CogSimParams sp;
    sp.seed = p.seed;
    sp.timestep_s = p.timestep_s;
    sim = devices::make_cog_sim(sp);
    for (std::size_t i = 0; i < target.size(); ++i) {
      target[i] = devices::joint_angle(*sim, devices::kTorqueJoints[i]);
      dof[i] = sim->model->jnt_dofadr[sim->torque_joint_id[i]];
    }
    for (std::size_t k = 0; k < 4; ++k) {
      arm[k] = devices::torque_joint_index(p.joints[k]);
      target[arm[k]] = std::clamp(0.5 * (p.lo[k] + p.hi[k]), p.lo[k], p.hi[k]);
    }
    palm = devices::require_id(*sim, mjOBJ_GEOM, "r_palm");
    devices::set_head_position(*sim, "neck_pan", p.neck_pan);
    devices::set_head_position(*sim, "neck_tilt", p.neck_tilt);
    devices::set_head_position(*sim, "eye_tilt", p.eye_tilt);
  }
  // One physics step with PD + gravity compensation toward the targets.
  void step() {
    std::vector<double> tau(target.size());
    for (std::size_t i = 0; i < tau.size(); ++i) {
      const auto j = devices::kTorqueJoints[i];
      const auto [kp, kd] = gains(j);
      tau[i] = kp * (target[i] - devices::joint_angle(*sim, j)) - kd * devices::joint_velocity(*sim, j) +
               sim->data->qfrc_bias[dof[i]];
      const double lim = devices::torque_limit(*sim, j);
      tau[i] = std::clamp(tau[i], -lim, lim);
    }
    devices::set_torques(*sim, tau);
    devices::step(*sim, 1);
  }
  // The palm's centre plus an offset in the hand's frame (world, m), at the current state.
  std::array<double, 3> spot(const std::array<double, 3>& off) {
    mj_kinematics(sim->model.get(), sim->data.get());
    mj_camlight(sim->model.get(), sim->data.get());
    const double* c = sim->data->geom_xpos + 3 * palm;
    const double* r = sim->data->geom_xmat + 9 * palm;
    std::array<double, 3> w{};
    for (int i = 0; i < 3; ++i) w[i] = c[i] + r[3 * i] * off[0] + r[3 * i + 1] * off[1] + r[3 * i + 2] * off[2];
    return w;
  }
};

}  // namespace

void validate(const EyeArmParams& p) {
  COG_REQUIRE(p.recordings >= 1 && p.samples >= 1, "eye-arm recording: needs >= 1 recording of >= 1 sample");
  COG_REQUIRE(p.frame_stride >= 1, "eye-arm recording: frame_stride must be >= 1");
  COG_REQUIRE(std::isfinite(p.timestep_s) && p.timestep_s > 0 && p.timestep_s <= 0.005,
              "eye-arm recording: timestep must be in (0, 0.005] s");
  for (std::size_t k = 0; k < 4; ++k)
    COG_REQUIRE(std::isfinite(p.lo[k]) && std::isfinite(p.hi[k]) && p.lo[k] <= p.hi[k],
                "eye-arm recording: babbling range of " << p.joints[k] << " must have lo <= hi");
  COG_REQUIRE(std::isfinite(p.move_min_s) && p.move_min_s > 0 && std::isfinite(p.move_max_s) && p.move_max_s >= p.move_min_s,
              "eye-arm recording: move durations must satisfy 0 < min <= max");
  COG_REQUIRE(std::isfinite(p.spot_sd_m) && p.spot_sd_m >= 0 && std::isfinite(p.spot_hold_s) && p.spot_hold_s > 0,
              "eye-arm recording: spot s.d. must be >= 0 and its hold > 0");
  COG_REQUIRE(std::isfinite(p.min_depth_m) && p.min_depth_m >= 0 && std::isfinite(p.settle_s) && p.settle_s >= 0,
              "eye-arm recording: min depth and settle time must be >= 0");
}

EyeArmRecording record_eye_arm(const EyeArmParams& p) {
  validate(p);
  Rig rig(p);
  Rng rng = Rng::for_module(p.seed, "pamet.eye_arm_recording");
  EyeArmRecording rec;
  rec.frame_hz = devices::kFramesPerSecond / static_cast<double>(p.frame_stride);
  for (std::size_t k = 0; k < 4; ++k) {
    const int jid = rig.sim->torque_joint_id[rig.arm[k]];
    const double* a = rig.sim->model->jnt_axis + 3 * jid;
    rec.axes.push_back({a[0], a[1], a[2]});
  }
  // Settle at the middle of the ranges, then babble.
  Babble babble;
  for (std::size_t k = 0; k < 4; ++k) babble.to[k] = rig.target[rig.arm[k]];
  while (devices::sim_time(*rig.sim) < p.settle_s) rig.step();
  babble.next(p, devices::sim_time(*rig.sim), rng);
  std::array<double, 3> off{};
  double spot_until = 0;
  long frame = devices::frame_index(devices::sim_time(*rig.sim));
  long frames = 0;
  const std::size_t want = p.recordings * p.samples;
  while (rec.pairs.size() < want) {
    const double t = devices::sim_time(*rig.sim);
    if (t >= babble.t0 + babble.dur) babble.next(p, t, rng);
    const auto q = babble.at(t);
    for (std::size_t k = 0; k < 4; ++k) rig.target[rig.arm[k]] = q[k];
    rig.step();
    const long f = devices::frame_index(devices::sim_time(*rig.sim));
    if (f == frame) continue;
    frame = f;
    if (f % static_cast<long>(p.frame_stride) != 0) continue;
    ++frames;
    const double now = devices::sim_time(*rig.sim);
    if (now >= spot_until) {
      for (double& o : off) o = p.spot_sd_m * rng.normal();
      spot_until = now + rng.exponential(1.0 / p.spot_hold_s);
    }
    std::vector<double> x(4);
    for (std::size_t k = 0; k < 4; ++k) x[k] = devices::pot_angle(*rig.sim, p.joints[k]);
    const auto px = devices::project_point(*rig.sim, p.camera, rig.spot(off));
    COG_REQUIRE(frames < 200 || rec.pairs.size() * 20 >= static_cast<std::size_t>(frames),
                "eye-arm recording: the hand is in view in fewer than 1 frame in 20");
    if (!px.in_view || px.depth < p.min_depth_m) continue;
    add_sample(rec.pairs, x, {px.x, px.y});
    rec.t.push_back(now);
  }
  for (std::size_t r = 0; r <= p.recordings; ++r) rec.start.push_back(r * p.samples);
  rec.robot_s = devices::sim_time(*rig.sim);
  return rec;
}

}  // namespace cog::pamet
