#include "devices/modules/robot.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "common/check.hpp"

namespace cog::devices {
namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

actors::Plan body_plan(const RobotOptions& opts, std::uint64_t run_seed) {
  COG_REQUIRE(std::isfinite(opts.torso_k), "body: torso_k must be finite");
  COG_REQUIRE(std::isfinite(opts.hold_return_s) && opts.hold_return_s >= 0, "body: hold_return_s must be >= 0");
  std::string cameras;
  for (const auto& c : opts.cameras) cameras += (cameras.empty() ? "" : ",") + std::string(kCameras[camera_index(c)]);
  COG_REQUIRE(!opts.render || !opts.cameras.empty(), "body: render needs at least one camera");
  actors::Plan p;
  // Real mode: its own thread, and sim time slips when it falls behind; deterministic
  // mode: it always catches up (a caller may advance in ticks coarser than 1 ms).
  std::map<std::string, std::string> world{{"render", opts.render ? "1" : "0"},
                                           {"detached", opts.real_time ? "1" : "0"},
                                           {"max_catchup", opts.real_time ? "50" : "10000"},
                                           {"cameras", cameras},
                                           {"seed", std::to_string(opts.seed ? opts.seed : run_seed)},
                                           {"person", opts.person_aside ? "aside" : "walking"},
                                           {"frame_latency", num(opts.frame_latency_s)}};
  if (!opts.model_path.empty()) world["model"] = opts.model_path;
  if (std::isfinite(opts.table_x_m)) world["table_x"] = num(opts.table_x_m);
  p.spawn("sim/world", "sim/world", world);
  p.spawn("glue/mei", "glue/mei");
  p.spawn("glue/uei", "glue/uei");
  p.spawn("glue/head", "glue/head");
  p.spawn("glue/gyro", "glue/gyro");
  std::map<std::string, std::string> mp{{"complex", opts.complex_coupling ? "1" : "0"}, {"hold", opts.hold ? "1" : "0"},
                                        {"torso_k", num(opts.torso_k)}, {"hold_return", num(opts.hold_return_s)}};
  if (opts.p_avail_w > 0) mp["p_avail"] = num(opts.p_avail_w);
  if (opts.torso_p_avail_w > 0) mp["torso_p_avail"] = num(opts.torso_p_avail_w);
  p.spawn("motor/msprings", "motor/msprings", mp);
  p.connect("glue/uei:STATE.theta", "motor/msprings:STATE.theta");
  p.connect("glue/mei:STATE.encoders", "motor/msprings:STATE.torso");
  p.connect("motor/msprings:STATE.torque", "glue/mei:CTL.torque");
  if (opts.jlimits) {
    p.spawn("motor/jlimits", "motor/jlimits");
    p.connect("glue/uei:STATE.theta", "motor/jlimits:STATE.theta");
    p.connect("glue/mei:STATE.encoders", "motor/jlimits:STATE.torso");
  }
  if (opts.render)
    for (const auto& cam : opts.cameras) {
      const std::string name = "glue/framegrabber/" + cam;
      p.spawn("glue/framegrabber", name, {{"camera", std::string(cam)}, {"sync", "1"}});
      p.connect("sim/world:STATE.frame", name + ":CTL.sync");
    }
  return p;
}

std::shared_ptr<SimWorld> boot_body(actors::Runtime& rt, const RobotOptions& opts) {
  COG_REQUIRE(rt.services().find<SimWorld>(kSimWorldService) == nullptr, "boot_body: this node already has a body");
  auto o = opts;
  o.real_time = !rt.options().deterministic;
  const auto plan = body_plan(o, rt.options().seed);  // bad options: nothing spawned
  std::vector<std::string> spawned;
  try {
    for (const auto& m : plan.modules) {
      actors::require_ok(rt.control(actors::spawn_request(m)), "boot_body: spawn " + m.name());
      spawned.push_back(m.name());
    }
    for (const auto& c : plan.connections)
      actors::require_ok(rt.control(actors::connect_request(c)),
                         "boot_body: " + c.src_module() + ":" + c.src_port() + " -> " + c.dst_module() + ":" + c.dst_port());
    if (rt.options().deterministic) rt.run();  // sim/world's body starts and makes the world
    for (int i = 0; i < 500 && !rt.services().has(kSimWorldService); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // real mode: its thread starts
    return sim_world(rt);
  } catch (...) {  // leave nothing half-built
    for (const auto& name : spawned) rt.control(actors::module_request(msg::ControlRequest::EXIT, name));
    if (rt.options().deterministic) rt.run();
    rt.services().remove(kSimWorldService);
    throw;
  }
}

std::shared_ptr<SimWorld> sim_world(actors::Runtime& rt) {
  auto w = rt.services().find<SimWorld>(kSimWorldService);
  COG_REQUIRE(w != nullptr, "this node has no simulated body (sim/world has not made one)");
  return w;
}

}  // namespace cog::devices
