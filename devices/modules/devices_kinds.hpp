#pragma once
// The simulated body's module kinds: the world (physics + cameras) and the glue modules
// that expose Cog's boards as ports (thesis §3.2 mei-glue, uei-glue; §4.1 head, gyro,
// framegrabbers). Every glue module talks only to the device interfaces of
// devices/interfaces.hpp, which it gets from the node's SimWorld service ("cog.sim");
// a driver for real boards could stand in for the sim behind the same interfaces.
//
// sim/world          1 kHz: steps the sim (and the trainer) so sim time follows robot time;
//                    renders the cameras at 30 frames per robot-second if render=1, on a
//                    thread of its own while the physics steps on. The first sim/world of
//                    a node makes the SimWorld service ("cog.sim": the MuJoCo instance, at
//                    rest) from its params; a restarted one steps it on.
//   in  CTL.cameras  cog.msg.Vector[1]  0: render nothing (a lesson that shows nothing yet)
//   out STATE.frame  cog.msg.Vector[1]  number of the frame just delivered
//   params: render=0|1 fps=30 max_catchup=50 (steps per tick) detached=0|1 (real mode)
//           cameras=NAME,... (kCameras to render; default all four, ~0.4 ms a frame each)
//           frame_latency=0 (s, < 1/fps): a frame shows the sim at its moment and is
//           delivered this much robot time later (the time it has to be drawn in)
//           seed=1 (sensor noise) model=MJCF path table_x=M (m; default the model's)
//           person=walking|aside
// Placement rule: the glue modules (and the trainer on the Cog body) share the SimWorld of
// their node, so they run only on the node of sim/world (ModuleKind::needs: a spawn
// elsewhere is refused naming sim/world).
// glue/mei           the MEI torque boards (arms, hand, torso)
//   in  CTL.torque   cog.msg.Vector[17] joint torques (N·m), kTorqueJoints order; NaN/inf or
//                    wrong size refused and counted; no good command for `timeout` s → zero torque
//   out STATE.encoders cog.msg.Vector[3] torso encoders hip_a, hip_b, yoke (rad), at `rate`
//   params: rate=500 timeout=0.015 (s, at most 0.018: with the 2 ms tick, zero within 20 ms)
// glue/uei           the UEI A/D board
//   out STATE.theta  cog.msg.Vector[14] arm/hand pots (rad), kTorqueJoints order, at `rate`
//   out STATE.tactile cog.msg.Vector[6] raw FSR channels (V), kTactileChannels, at tactile_rate
//   params: rate=500 tactile_rate=50
// glue/head          the head's MEI board in position mode
//   in  CTL.position cog.msg.Vector[7]  targets (rad), kHeadJoints order
//   in  VEL.head     cog.msg.Vector[7]  target rates (rad/s); silence for `timeout` s stops them
//   out STATE.head   cog.msg.Vector[7]  encoders (rad);  STATE.head_velocity Vector[7] (rad/s)
//   params: rate=100 timeout=0.1
// glue/gyro          the head's gyroscope
//   out STATE.gyro   cog.msg.Vector[5]  pitch, roll (rad), angular velocity x, y, z (rad/s)
//   params: rate=100
// glue/framegrabber  one camera (camera=NAME of kCameras)
//   in  CTL.sync     cog.msg.Vector[1]  (sync=1) grab when the world reports a new frame
//   out STATE.image  cog.msg.Image      128x128 RGB, 30 Hz; t = the moment it shows
//   params: camera=NAME sync=0|1 (0: grab at 30 Hz on its own clock)
#include "actors/module_kind.hpp"

namespace cog::devices {

/// Adds sim/world and the glue/* kinds to a registry.
void register_devices_kinds(actors::KindRegistry& reg);

/// Everything boot_body spawns: register_devices_kinds + cog::meso::register_meso_kinds.
void register_body_kinds(actors::KindRegistry& reg);

}  // namespace cog::devices
