#include "scenarios/scenario_body.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "actors/module_kind.hpp"
#include "common/check.hpp"
#include "devices/modules/robot.hpp"
#include "devices/vocabulary.hpp"

namespace cog::pamet {
namespace {

void must(const msg::ControlReply& r, const std::string& what) { actors::require_ok(r, "scenario body: " + what); }

double number(const std::map<std::string, std::string>& p, const std::string& key, double fallback) {
  const auto it = p.find(key);
  if (it == p.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  COG_REQUIRE(end && *end == '\0' && std::isfinite(v), "scenario body: body." << key << " must be a number, got '" << it->second << "'");
  return v;
}

ScenarioBody boot_kinematic(actors::Runtime& rt, const std::map<std::string, std::string>& params) {
  must(rt.spawn("pamet/kinematic-body", "body", params), "body");
  must(rt.spawn("pamet/trainer", "trainer", {{"visual_dim", "4"}}), "trainer");
  must(rt.connect("trainer:CTL.guide", "body:CTL.guide"), "trainer -> body guide");
  ScenarioBody b;
  b.name = kKinematicBody;
  b.muscles = "body:CMD.muscles";
  b.arm = "body:STATE.arm";
  b.hand = "body:STATE.hand";
  b.tactile = "trainer:STATE.tactile";
  b.visual = "trainer:STATE.visual";
  b.visual_dim = 4;
  return b;
}

// eye/vision on the wide cameras, head/control turning the head and eyes to its target;
// w_skin is eye/vision's skin weight (attention to skin-toned things).
void boot_vision(actors::Runtime& rt, double w_skin) {
  COG_REQUIRE(w_skin >= 0, "scenario body: w_skin must be >= 0");
  // perception's closed-loop settings for the rendered room (rendered_experiments.cpp):
  // the floor and table are large uniform areas the tracker would otherwise sit on.
  // latency: the pipeline runs on eye/vision's own thread, its results 10 ms after the
  // frame arrives (the second core draws and sees while the first steps the physics).
  must(rt.spawn("eye/vision", "eye/vision",
                {{"switch_ratio", "0.8"}, {"min_patch_std", "6"}, {"max_relative_error", "0.8"},
                 {"acquire_still_frames", "2"}, {"w_vividness", "2"}, {"w_skin", std::to_string(w_skin)},
                 {"latency", "0.01"}}),
       "eye/vision");
  must(rt.spawn("head/control", "head/control"), "head/control");
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"glue/framegrabber/right_wide:STATE.image", "eye/vision:STATE.right_wide"},
           {"glue/framegrabber/left_wide:STATE.image", "eye/vision:STATE.left_wide"},
           {"glue/head:STATE.head", "eye/vision:STATE.head"},
           {"eye/vision:STATE.tracker", "head/control:STATE.target"},
           {"glue/head:STATE.head", "head/control:STATE.head"},
           {"glue/gyro:STATE.gyro", "head/control:STATE.gyro"},
           {"eye/vision:STATE.vergence", "head/control:STATE.vergence"},
           {"head/control:STATE.velocity", "glue/head:VEL.head"}})
    must(rt.connect(a, b), a + " -> " + b);
}

ScenarioBody boot_cog(actors::Runtime& rt, bool visual, const std::map<std::string, std::string>& params) {
  static const std::vector<std::string> known = {"complex", "torso_k", "hold_return", "p_avail", "torso_p_avail",
                                                 "squeeze_n", "distance_m", "tilt", "rise_threshold", "tap_s",
                                                 "table_x", "w_skin"};
  for (const auto& [k, v] : params)
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      COG_REQUIRE(false, "scenario body: unknown parameter body." << k << " for the cog body (" << list << ")");
    }
  devices::RobotOptions ro;
  ro.render = visual;
  ro.cameras = {"left_wide", "right_wide"};  // eye/vision's two; the narrow cameras would double the render time
  // A frame reaches eye/vision a video field (1/60 s) after the moment it shows, as a
  // framegrabber's would; the world's render thread draws it meanwhile on the second core.
  ro.frame_latency_s = 1.0 / 60.0;
  ro.complex_coupling = number(params, "complex", 0) != 0;
  ro.torso_k = number(params, "torso_k", ro.torso_k);
  ro.hold_return_s = number(params, "hold_return", 5.0);  // like the stand-in's relax 0.2/s
  // The curriculum babbles for hours of robot time without the rests a real session had;
  // with meso's 0.72 W the arm tires in minutes and the torso sinks. Scenarios raise the
  // influx so fatigue stays a modelled effect without running the show (body.p_avail).
  ro.p_avail_w = number(params, "p_avail", 6.0);
  ro.torso_p_avail_w = number(params, "torso_p_avail", 200.0);
  auto world = devices::boot_body(rt, ro);
  must(rt.spawn("touch", "touch"), "touch");
  must(rt.connect("glue/uei:STATE.tactile", "touch:STATE.raw"), "glue/uei -> touch");
  must(rt.spawn("pamet/trainer", "trainer", {{"visual_dim", "4"}}), "trainer");
  ScenarioBody b;
  b.name = kCogBody;
  b.muscles = "motor/msprings:VEL.muscles";
  b.arm = "motor/msprings:STATE.arm";
  b.hand = "motor/msprings:STATE.hand";
  b.tactile = "touch:STATE.tactile";
  b.streams["torso"] = "glue/mei:STATE.encoders";  // hip_a, hip_b, yoke: the torso's sway
  // Table 7.1's velocities are meso units/s per unit activation; on Cog's muscles (one
  // unit per radian) the full table would swing a joint over its range in a second, so
  // the movers run at 0.15 of it (the stand-in's gain is 0.1 for the same reason).
  b.mover_params = {{"velocity_scale", "0.15"}};
  // The modellers' reward conditioning is pamet's (rise 0.5/s) unless a scenario sets
  // body.rise_threshold: the trainer's two-finger squeeze raises emo/happy as the
  // stand-in's two-pad squeeze does.
  if (params.count("rise_threshold")) {
    const double rise = number(params, "rise_threshold", 0.5);
    COG_REQUIRE(rise > 0, "scenario body: rise_threshold must be > 0");
    b.reward_params = {{"rise_threshold", std::to_string(rise)}};
  }
  // msprings runs at 500 Hz against the sim's pots: advanced in 5 ms ticks it sees stale
  // angles for several steps, and the light paddle chatters (its mover R² fell from 0.96
  // to 0.01); 1 ms ticks keep every loop at its rate.
  b.tick_s = 0.001;
  {
    // The curriculum babbles for hours: the arm's sway leans the compliant torso forward
    // (hip_a up to 0.35 rad) and from cog.xml's 0.85 m the hand still bumps the table's
    // edge, each bump a reward in emo/happy. The scenarios' table stands out of reach.
    auto lock = world->lock();
    devices::move_table(world->trainer(), world->sim(), number(params, "table_x", 0.95));
  }
  if (visual) {
    boot_vision(rt, number(params, "w_skin", 1.0));
    auto lock = world->lock();  // the person stands aside, out of view, as in perception's experiments
    devices::walk_person(world->trainer(), {{0.0, -2.5, 0.0}});
    b.visual = "eye/vision:STATE.features";
    b.visual_dim = 6;
    b.streams["tracker"] = "eye/vision:STATE.tracker";
  }
  SimEffector::Params ep;
  ep.squeeze_force_n = number(params, "squeeze_n", ep.squeeze_force_n);
  ep.distance_m = number(params, "distance_m", ep.distance_m);
  ep.tilt = number(params, "tilt", ep.tilt);
  ep.tap_s = number(params, "tap_s", ep.tap_s);
  COG_REQUIRE(ep.squeeze_force_n > 0 && ep.distance_m > 0 && ep.tap_s > 0,
              "scenario body: squeeze_n, distance_m and tap_s must be > 0");
  b.effector = std::make_shared<SimEffector>(world, ep);
  b.world = world;
  return b;
}

}  // namespace

ScenarioBody boot_scenario_body(actors::Runtime& rt, const std::string& kind, bool visual,
                                const std::map<std::string, std::string>& params) {
  if (kind == kKinematicBody) return boot_kinematic(rt, params);
  COG_REQUIRE(kind == kCogBody, "scenario: unknown body '" << kind << "' (cog, kinematic)");
  return boot_cog(rt, visual, params);
}

SimEffector::SimEffector(std::shared_ptr<devices::SimWorld> world, Params p) : world_(std::move(world)), p_(p) {
  COG_REQUIRE(world_ != nullptr, "SimEffector needs a SimWorld");
}

double SimEffector::sim_start(double robot_t) const {
  return std::max(robot_t - world_->robot_t0(), devices::sim_time(world_->sim())) + 0.002;
}

bool SimEffector::touch(const std::vector<std::size_t>& channels, double level, double duration_s, double now) {
  if (channels.empty()) return false;
  // A tap (one channel) is the finger's, quick (tap_s); a squeeze (several channels)
  // presses the last with the finger and the one before with the thumb ({0, 2}: the
  // thumb's and the finger's inner pads, the palm side a hand closing on Cog's touches).
  const bool tap = channels.size() == 1;
  if (tap) duration_s = std::min(duration_s, p_.tap_s);
  const std::size_t finger = channels.back(), thumb = tap ? 0 : channels[channels.size() - 2];
  auto lock = world_->lock();
  try {
    COG_REQUIRE(finger < devices::kTactileChannels.size() && thumb < devices::kTactileChannels.size(),
                "tactile channel " << std::max(finger, thumb) << " out of range");
    auto& tr = world_->trainer();
    const double t0 = sim_start(now), force = std::clamp(level, 0.05, 1.0) * p_.squeeze_force_n;
    if (tap)
      devices::squeeze(tr, world_->sim(), devices::kTactileChannels[finger], t0, force, duration_s);
    else
      devices::squeeze(tr, world_->sim(), devices::kTactileChannels[finger], devices::kTactileChannels[thumb], t0, force,
                       duration_s);
    return true;
  } catch (const InputError&) {
    ++refused_;
    return false;
  }
}

double SimEffector::present(const std::string& object, double from, double duration_s, double now) {
  auto lock = world_->lock();
  try {
    const double t0 = sim_start(std::max(from, now));
    devices::present_object(world_->trainer(), world_->sim(), object, t0, p_.pan, p_.tilt, p_.distance_m, p_.move_s,
                            duration_s);
    return t0 + p_.move_s + world_->robot_t0();
  } catch (const InputError&) {
    ++refused_;
    return std::nan("");
  }
}

bool SimEffector::guide(const std::vector<double>& target, double move_s, double hold_s, double now) {
  if (target.size() != 6) return false;
  std::array<double, 6> q{};
  std::copy(target.begin(), target.end(), q.begin());
  auto lock = world_->lock();
  try {
    devices::grab_arm(world_->trainer(), world_->sim(), "right", sim_start(now), q, move_s, hold_s);
    return true;
  } catch (const InputError&) {
    ++refused_;
    return false;
  }
}

}  // namespace cog::pamet
