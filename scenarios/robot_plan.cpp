#include "scenarios/robot_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/check.hpp"
#include "devices/modules/robot.hpp"
#include "scenarios/learner.hpp"

namespace cog::pamet {
namespace {

using Params = std::map<std::string, std::string>;

double number(const Params& p, const std::string& key, double fallback) {
  const auto it = p.find(key);
  if (it == p.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  COG_REQUIRE(end && *end == '\0' && std::isfinite(v), "robot body: body." << key << " must be a number, got '" << it->second << "'");
  return v;
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The "<module>.<param>" settings of `module` over `base` ("movers.x" applies to every movers/ group).
Params module_params(const RobotConfig& c, const std::string& module, Params base = {}) {
  for (const auto& [k, v] : c.params) {
    const auto dot = k.find('.');
    const auto mod = k.substr(0, dot);
    if (mod == module || (mod == "movers" && module.rfind("movers/", 0) == 0)) base[k.substr(dot + 1)] = v;
  }
  return base;
}

BodyPorts plan_kinematic(actors::Plan& p, const Params& params) {
  p.spawn("pamet/kinematic-body", "body", params);
  BodyPorts b;
  b.name = kKinematicBody;
  b.muscles = "body:CMD.muscles";
  b.arm = "body:STATE.arm";
  b.hand = "body:STATE.hand";
  b.tactile = "body:STATE.tactile";
  b.visual = "body:STATE.visual";
  b.visual_dim = 4;
  return b;
}

// eye/vision on the wide cameras, head/control turning the head and eyes to its target;
// w_skin, w_vividness, w_motion are eye/vision's attention weights (skin-toned, vivid and
// moving things).
void plan_vision(actors::Plan& p, double w_skin, double w_vividness, double w_motion) {
  COG_REQUIRE(w_skin >= 0 && w_vividness >= 0 && w_motion >= 0, "robot body: w_skin, w_vividness and w_motion must be >= 0");
  // (w_motion's default 2 is perception's AttentionParams', the thesis favouring motion)
  // perception's closed-loop settings for the rendered room (rendered_experiments.cpp):
  // the floor and table are large uniform areas the tracker would otherwise sit on.
  // latency: the pipeline runs on eye/vision's own thread, its results 10 ms after the
  // frame arrives (the second core draws and sees while the first steps the physics).
  p.spawn("eye/vision", "eye/vision",
          {{"switch_ratio", "0.8"}, {"min_patch_std", "6"}, {"max_relative_error", "0.8"},
           {"acquire_still_frames", "2"}, {"w_vividness", num(w_vividness)}, {"w_skin", num(w_skin)},
           {"w_motion", num(w_motion)},
           {"latency", "0.01"}});
  p.spawn("head/control", "head/control");
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"glue/framegrabber/right_wide:STATE.image", "eye/vision:STATE.right_wide"},
           {"glue/framegrabber/left_wide:STATE.image", "eye/vision:STATE.left_wide"},
           {"glue/head:STATE.head", "eye/vision:STATE.head"},
           {"eye/vision:STATE.tracker", "head/control:STATE.target"},
           {"glue/head:STATE.head", "head/control:STATE.head"},
           {"glue/gyro:STATE.gyro", "head/control:STATE.gyro"},
           {"eye/vision:STATE.vergence", "head/control:STATE.vergence"},
           {"head/control:STATE.velocity", "glue/head:VEL.head"}})
    p.connect(a, b);
}

const std::vector<std::string>& cog_body_params() {
  static const std::vector<std::string> known = {"complex", "torso_k", "hold_return", "p_avail", "torso_p_avail",
                                                 "squeeze_n", "distance_m", "tilt", "rise_threshold", "tap_s",
                                                 "table_x", "w_skin", "w_vividness", "w_motion"};
  return known;
}

BodyPorts plan_cog(actors::Plan& p, const RobotConfig& c, const Params& params) {
  for (const auto& [k, v] : params)
    if (std::find(cog_body_params().begin(), cog_body_params().end(), k) == cog_body_params().end()) {
      std::string list;
      for (const auto& n : cog_body_params()) list += (list.empty() ? "" : ", ") + n;
      COG_REQUIRE(false, "robot body: unknown parameter body." << k << " for the cog body (" << list << ")");
    }
  devices::RobotOptions ro;
  ro.render = c.vision;
  ro.cameras = {"left_wide", "right_wide"};  // eye/vision's two; the narrow cameras would double the render time
  // A frame reaches eye/vision a video field (1/60 s) after the moment it shows, as a
  // framegrabber's would; the world's render thread draws it meanwhile on the second core.
  ro.frame_latency_s = 1.0 / 60.0;
  ro.complex_coupling = number(params, "complex", 0) != 0;
  ro.torso_k = number(params, "torso_k", ro.torso_k);
  ro.hold_return_s = number(params, "hold_return", 5.0);  // like the stand-in's relax 0.2/s
  // The curriculum babbles for hours of robot time without the rests a real session had;
  // with meso's 0.72 W the arm tires in minutes and the torso sinks. Robots raise the
  // influx so fatigue stays a modelled effect without running the show (body.p_avail).
  ro.p_avail_w = number(params, "p_avail", 6.0);
  ro.torso_p_avail_w = number(params, "torso_p_avail", 200.0);
  // The curriculum babbles for hours: the arm's sway leans the compliant torso forward
  // (hip_a up to 0.35 rad) and from cog.xml's 0.85 m the hand still bumps the table's
  // edge, each bump a reward in emo/happy. The robot's table stands out of reach.
  ro.table_x_m = number(params, "table_x", 0.95);
  ro.person_aside = c.vision;  // the person stands aside, out of view, as in perception's experiments
  ro.real_time = c.real_time;
  effector_params(params);  // validated here, used by the trainer
  p.append(devices::body_plan(ro, c.seed));
  p.spawn("touch", "touch");
  p.connect("glue/uei:STATE.tactile", "touch:STATE.raw");
  BodyPorts b;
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
  // The modellers' reward conditioning is pamet's (rise 0.5/s) unless body.rise_threshold
  // is set: the trainer's two-finger squeeze raises emo/happy as the stand-in's two-pad
  // squeeze does.
  if (params.count("rise_threshold")) {
    const double rise = number(params, "rise_threshold", 0.5);
    COG_REQUIRE(rise > 0, "robot body: rise_threshold must be > 0");
    b.reward_params = {{"rise_threshold", num(rise)}};
  }
  // msprings runs at 500 Hz against the sim's pots: advanced in 5 ms ticks it sees stale
  // angles for several steps, and the light paddle chatters (its mover R² fell from 0.96
  // to 0.01); 1 ms ticks keep every loop at its rate.
  b.tick_s = 0.001;
  if (c.vision) {
    plan_vision(p, number(params, "w_skin", 1.0), number(params, "w_vividness", 2.0), number(params, "w_motion", 2.0));
    b.visual = "eye/vision:STATE.features";
    b.visual_dim = 6;
    b.streams["tracker"] = "eye/vision:STATE.tracker";
    b.gaze = "eye/vision:STATE.tracker";
  }
  return b;
}

Params body_params(const RobotConfig& c) { return module_params(c, "body"); }

// The proto-transform-modeller of a robot with eyes: x the arm's joints, y the tracker's
// gaze and distance (eye/vision:STATE.tracker: pan, tilt in the shoulder frame, rad; the
// vergence distance, m); its modellers fit the tight kinematic chain whose body plan is
// the right arm's joint axes in cog.xml (each in its parent link's frame: r_sh_a, r_sh_b,
// r_sh_c, r_elbow, r_wr_a, r_wr_b), observed as gaze and distance.
Params transform_params(const BodyPorts& b) {
  return {{"xs", b.arm},
          {"ys", b.gaze},
          {"child.approximator", "kinematic"},
          {"child.axes", "0 -1 0;-1 0 0;0 0 1;0 -1 0;0 -1 0;0 0 1"},
          {"child.output", "gaze_distance"}};
}

}  // namespace

SimEffector::Params effector_params(const std::map<std::string, std::string>& params) {
  SimEffector::Params ep;
  ep.squeeze_force_n = number(params, "squeeze_n", ep.squeeze_force_n);
  ep.distance_m = number(params, "distance_m", ep.distance_m);
  ep.tilt = number(params, "tilt", ep.tilt);
  ep.tap_s = number(params, "tap_s", ep.tap_s);
  COG_REQUIRE(ep.squeeze_force_n > 0 && ep.distance_m > 0 && ep.tap_s > 0,
              "robot body: squeeze_n, distance_m and tap_s must be > 0");
  return ep;
}

RobotPlan plan_robot(const RobotConfig& c) {
  COG_REQUIRE(c.body == kCogBody || c.body == kKinematicBody, "robot: unknown body '" << c.body << "' (cog, kinematic)");
  COG_REQUIRE(!c.groups.empty(), "robot: needs at least one movers group (arm, hand)");
  for (const auto& g : c.groups) COG_REQUIRE(g == "arm" || g == "hand", "robot: unknown group '" << g << "' (arm, hand)");
  for (const auto& st : c.stimuli)
    COG_REQUIRE(st == "visual" || st == "tactile", "robot: unknown stimulus '" << st << "' (visual, tactile)");
  COG_REQUIRE(std::isfinite(c.age_rate) && c.age_rate > 0, "robot: age_rate must be > 0");
  RobotPlan r;
  auto& p = r.plan;
  p.spawn("age", "age", module_params(c, "age", {{"rate", num(c.age_rate)}}));
  const bool vision = c.vision || std::find(c.stimuli.begin(), c.stimuli.end(), "visual") != c.stimuli.end();
  auto cfg = c;
  cfg.vision = vision;
  r.ports = c.body == kKinematicBody ? plan_kinematic(p, body_params(c)) : plan_cog(p, cfg, body_params(c));
  const auto& body = r.ports;
  p.spawn("emo/happy", "emo/happy");
  std::string movers_csv, states_csv;
  for (const auto& g : c.groups) {
    const auto mod = "movers/" + g;
    auto mp = body.mover_params;
    mp["group"] = g == "arm" ? "right_arm" : "hand";
    p.spawn("pamet/movers", mod, module_params(c, mod, mp));
    p.connect(mod + ":CMD.muscles", body.muscles);
    movers_csv += (movers_csv.empty() ? "" : ",") + mod + ":" + (g == "arm" ? "right_arm" : "hand");
    states_csv += (states_csv.empty() ? "" : ",") + (g == "arm" ? body.arm : body.hand);
  }
  std::string stimuli;
  for (const auto& st : c.stimuli) stimuli += (stimuli.empty() ? "" : ",") + (st == "visual" ? body.visual : body.tactile);
  p.spawn("pamet/proto-mover-modeller", "proto-mover-modeller",
          module_params(c, "proto-mover-modeller", {{"movers", movers_csv}, {"states", states_csv}}));
  p.spawn("pamet/proto-controller", "proto-controller", module_params(c, "proto-controller"));
  Params reward;  // the body's reward conditioning, for the modellers they spawn
  for (const auto& [k, v] : body.reward_params) reward["child." + k] = v;
  auto action = reward;  // which state is which group, for the learner's on.<group>.* settings
  for (const auto& g : c.groups)
    action["groups"] += (action["groups"].empty() ? "" : ",") + (g == "arm" ? body.arm : body.hand) + "=" + g;
  p.spawn("pamet/proto-action-modeller", "proto-action-modeller", module_params(c, "proto-action-modeller", action));
  reward["stimuli"] = stimuli;
  std::string modalities;  // what each stimulus is, for the learner's on.<modality>.* settings
  for (const auto& st : c.stimuli) modalities += (modalities.empty() ? "" : ",") + st;
  reward["modalities"] = modalities;
  std::vector<std::string> protos = {"proto-mover-modeller", "proto-controller", "proto-action-modeller"};
  if (!stimuli.empty()) {
    p.spawn("pamet/proto-trigger-modeller", "proto-trigger-modeller", module_params(c, "proto-trigger-modeller", reward));
    protos.push_back("proto-trigger-modeller");
  }
  if (!body.gaze.empty()) {  // the transform pathway: the arm against where the eyes look (§5.3.5)
    p.spawn("pamet/proto-transform-modeller", "proto-transform-modeller",
            module_params(c, "proto-transform-modeller", transform_params(body)));
    protos.push_back("proto-transform-modeller");
  }
  p.connect(body.tactile, "emo/happy:STATE.tactile");
  for (const auto& m : protos) p.connect("age:STATE.age", m + ":STATE.age");
  return r;
}

actors::Plan trainer_plan(const RobotConfig& c, const BodyPorts& ports, const std::string& lesson_text, bool fast) {
  actors::Plan p;
  Params tp{{"lesson", lesson_text},
            {"seed", std::to_string(c.seed * 7919 + 17)},
            {"fast", fast ? "1" : "0"},
            {"body", ports.name},
            {"arm", ports.arm},
            {"hand", ports.hand}};
  if (ports.name == kCogBody)
    for (const char* k : {"squeeze_n", "distance_m", "tilt", "tap_s"}) {
      const auto it = c.params.find(std::string("body.") + k);
      if (it != c.params.end()) tp[k] = it->second;
    }
  p.spawn("trainer", "trainer", tp);
  p.connect(ports.arm, "trainer:STATE.arm");
  p.connect(ports.hand, "trainer:STATE.hand");
  for (const auto& g : c.groups) p.connect("trainer:CTL.rate_scale", "movers/" + g + ":CTL.rate_scale");
  if (ports.name == kKinematicBody) {
    p.connect("trainer:CTL.touch", "body:CTL.touch");
    p.connect("trainer:CTL.show", "body:CTL.show");
    p.connect("trainer:CTL.guide", "body:CTL.guide");
  } else if (!ports.visual.empty()) {
    p.connect("trainer:CTL.cameras", "sim/world:CTL.cameras");
  }
  return p;
}

RobotConfig robot_config(const scenario::Scenario& s, const std::string& body, bool fast, std::uint64_t seed) {
  RobotConfig c;
  c.body = body_kind(s, body);
  c.groups = groups_of(s);
  c.stimuli.assign(s.stimuli().begin(), s.stimuli().end());
  c.age_rate = s.age_rate() > 0 ? s.age_rate() : 1.0;
  c.seed = seed;
  c.params = learner_params(c.body, fast);  // the one learner, under what the lesson sets
  for (const auto& [k, v] : s.params()) c.params[k] = v;
  if (fast)
    for (const auto& [k, v] : s.fast_params()) c.params[k] = v;
  if (c.body == kCogBody)
    for (const auto& [k, v] : s.cog_params()) c.params[k] = v;
  return c;
}

BootedBody boot_scenario_body(actors::Runtime& rt, const std::string& kind, bool vision, const Params& params) {
  COG_REQUIRE(kind == kCogBody || kind == kKinematicBody, "robot: unknown body '" << kind << "' (cog, kinematic)");
  COG_REQUIRE(!rt.services().has(devices::kSimWorldService), "robot body: this node already has a body");
  RobotConfig c;
  c.body = kind;
  c.vision = vision;
  c.seed = rt.options().seed;
  c.real_time = !rt.options().deterministic;
  for (const auto& [k, v] : params) c.params["body." + k] = v;
  actors::Plan p;
  BootedBody b;
  b.ports = kind == kKinematicBody ? plan_kinematic(p, params) : plan_cog(p, c, params);
  rt.build(p);
  if (kind == kCogBody) {
    if (rt.options().deterministic) rt.run();
    b.world = devices::sim_world(rt);
    b.effector = std::make_shared<SimEffector>(b.world, effector_params(params));
  }
  return b;
}

}  // namespace cog::pamet
