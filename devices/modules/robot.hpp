#pragma once
// The simulated Cog's body as modules: sim/world (which makes the node's SimWorld
// service, the MuJoCo instance) and the glue, meso's motor/msprings and motor/jlimits,
// spawned and connected. body_plan() says what to build (a Runtime builds it, or a tool
// spawns it on a rack node); boot_body() builds it in a Runtime. The KindRegistry must
// hold the kinds of register_devices_kinds and cog::meso::register_meso_kinds.
//
//   glue/uei:STATE.theta ──> motor/msprings:STATE.theta, motor/jlimits:STATE.theta
//   glue/mei:STATE.encoders ──> motor/msprings:STATE.torso, motor/jlimits:STATE.torso
//   motor/msprings:STATE.torque ──> glue/mei:CTL.torque
//   sim/world:STATE.frame ──> glue/framegrabber/<camera>:CTL.sync   (render on)
//   glue/head, glue/gyro: spawned, for perception to connect
// Controllers send cog.msg.MaskedCommand to motor/msprings:VEL.muscles (meso muscle order).
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "actors/requests.hpp"
#include "actors/runtime.hpp"
#include "devices/modules/sim_world.hpp"

namespace cog::devices {

/// What boot_body builds.
struct RobotOptions {
  std::uint64_t seed = 0;         ///< sim noise seed; 0 = the Runtime's seed
  bool render = false;            ///< cameras at 30 fps + a glue/framegrabber module each (~0.4 ms per frame)
  std::vector<std::string> cameras = {"left_wide", "right_wide", "left_narrow", "right_narrow"};  ///< rendered (kCameras names)
  double frame_latency_s = 0;     ///< a frame's delivery after its moment (s, < 1/30): drawn meanwhile on another core
  bool complex_coupling = false;  ///< msprings on meso's complex skeletal model
  bool hold = true;               ///< msprings hold=1: silent muscles keep their set point (see meso_kinds.hpp)
  double hold_return_s = 0;       ///< msprings hold_return: held set points drift back to rest (s; 0 = stay)
  double p_avail_w = 0;           ///< msprings p_avail: arm/hand muscles' metabolic influx (W; 0 = meso's 0.72)
  double torso_p_avail_w = 0;     ///< msprings torso_p_avail (W; 0 = the module's 25)
  double torso_k = 100;           ///< tonic torso stiffness (N·m/rad); 0 = the torso falls on its stops
  bool jlimits = true;            ///< spawn motor/jlimits
  std::string model_path;         ///< MJCF; empty = the shipped model
  double table_x_m = std::nan("");  ///< where the table stands (m); NaN: the model's place
  bool person_aside = false;      ///< the walking person stands out of view
  bool real_time = false;         ///< real mode: sim/world on its own thread, slipping when behind
};

/// The body's modules and connections (sim/world's seed: opts.seed, else `run_seed`).
/// Throws cog::InputError for bad options (unknown cameras, non-finite stiffness, ...).
actors::Plan body_plan(const RobotOptions& opts, std::uint64_t run_seed);

/// Builds body_plan in rt (real_time from rt's mode) and returns the SimWorld that
/// sim/world made (sim time 0 = rt.now()). Throws cog::InputError naming the step that
/// failed (a body already there, unknown kinds, bad options, a model that fails to load).
std::shared_ptr<SimWorld> boot_body(actors::Runtime& rt, const RobotOptions& opts = {});

/// The runtime's SimWorld (for scenarios: trainer, sim state); throws cog::InputError if
/// boot_body has not run.
std::shared_ptr<SimWorld> sim_world(actors::Runtime& rt);

}  // namespace cog::devices
