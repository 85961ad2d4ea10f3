#include "devices/modules/robot.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::devices {
namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

std::shared_ptr<SimWorld> boot_body(actors::Runtime& rt, const RobotOptions& opts) {
  COG_REQUIRE(rt.services().find<SimWorld>(kSimWorldService) == nullptr, "boot_body: this node already has a body");
  COG_REQUIRE(std::isfinite(opts.torso_k), "boot_body: torso_k must be finite");
  COG_REQUIRE(std::isfinite(opts.hold_return_s) && opts.hold_return_s >= 0, "boot_body: hold_return_s must be >= 0");
  std::string cameras;
  for (const auto& c : opts.cameras) cameras += (cameras.empty() ? "" : ",") + std::string(kCameras[camera_index(c)]);
  COG_REQUIRE(!opts.render || !opts.cameras.empty(), "boot_body: render needs at least one camera");
  CogSimParams sp;
  sp.model_path = opts.model_path;
  sp.seed = opts.seed ? opts.seed : rt.options().seed;
  auto world = std::make_shared<SimWorld>(sp, rt.now());
  rt.services().put(kSimWorldService, world);
  const bool real = !rt.options().deterministic;
  std::vector<std::string> spawned;
  auto spawn = [&](const std::string& kind, const std::string& name, std::map<std::string, std::string> p = {}) {
    actors::require_ok(rt.spawn(kind, name, p), "boot_body: spawn " + name);
    spawned.push_back(name);
  };
  auto connect = [&](const std::string& a, const std::string& b) { actors::require_ok(rt.connect(a, b), "boot_body: " + a + " -> " + b); };
  try {
    // Real mode: its own thread, and sim time slips when it falls behind; deterministic
    // mode: it always catches up (a caller may advance in ticks coarser than 1 ms).
    spawn("sim/world", "sim/world",
          {{"render", opts.render ? "1" : "0"}, {"detached", real ? "1" : "0"}, {"max_catchup", real ? "50" : "10000"},
           {"cameras", cameras}, {"frame_latency", num(opts.frame_latency_s)}});
    spawn("glue/mei", "glue/mei");
    spawn("glue/uei", "glue/uei");
    spawn("glue/head", "glue/head");
    spawn("glue/gyro", "glue/gyro");
    std::map<std::string, std::string> mp{{"complex", opts.complex_coupling ? "1" : "0"}, {"hold", opts.hold ? "1" : "0"},
                                          {"torso_k", num(opts.torso_k)}, {"hold_return", num(opts.hold_return_s)}};
    if (opts.p_avail_w > 0) mp["p_avail"] = num(opts.p_avail_w);
    if (opts.torso_p_avail_w > 0) mp["torso_p_avail"] = num(opts.torso_p_avail_w);
    spawn("motor/msprings", "motor/msprings", mp);
    connect("glue/uei:STATE.theta", "motor/msprings:STATE.theta");
    connect("glue/mei:STATE.encoders", "motor/msprings:STATE.torso");
    connect("motor/msprings:STATE.torque", "glue/mei:CTL.torque");
    if (opts.jlimits) {
      spawn("motor/jlimits", "motor/jlimits");
      connect("glue/uei:STATE.theta", "motor/jlimits:STATE.theta");
      connect("glue/mei:STATE.encoders", "motor/jlimits:STATE.torso");
    }
    if (opts.render) {
      for (const auto& cam : opts.cameras) {
        const std::string name = "glue/framegrabber/" + cam;
        spawn("glue/framegrabber", name, {{"camera", std::string(cam)}, {"sync", "1"}});
        connect("sim/world:STATE.frame", name + ":CTL.sync");
      }
    }
  } catch (...) {  // leave nothing half-built
    for (const auto& name : spawned) {
      msg::ControlRequest r;
      r.set_op(msg::ControlRequest::EXIT);
      r.set_module(name);
      rt.control(r);
    }
    rt.services().remove(kSimWorldService);
    throw;
  }
  return world;
}

std::shared_ptr<SimWorld> sim_world(actors::Runtime& rt) { return rt.services().get<SimWorld>(kSimWorldService); }

}  // namespace cog::devices
