#pragma once
// Perception as sok modules (thesis §4.1, §4.2.6): thin actor wrappers of the pure models.
//
//   touch        STATE.raw (Vector[6], raw tactile channels, V, at 50 Hz) -> STATE.tactile
//                (Vector[6], 0..1 by touch_step: low-pass, adaptive minimum, habituation).
//   eye/vision   the vision front end (vision_step) on each right wide frame. Inports
//                STATE.right_wide, STATE.left_wide (cog.msg.Image, RGB 128x128),
//                STATE.head (Vector[7] head joint angles, rad, HeadJoint order) and
//                CTL.weights (Vector[3]: attention weights vividness, skin, motion; 0 lesions
//                a filter; kept in parameter memory). Outports, after the thesis' three
//                bridge modules (one module here, since they share one pipeline state):
//                  STATE.tracker   Vector[3] (pan, tilt rad, distance m; shoulder frame) —
//                                  sent only while a target is held; distance 0 = unknown
//                  STATE.saliency.vividness / .skin / .motion   cog.msg.Regions per filter, in
//                                  gaze angles (rad); Region.size = the larger angular side
//                  STATE.features  Vector[6] (red, green, blue, vividness, skin, motion; 0..1)
//                                  — sent only while a target is held
//                  STATE.vergence  Vector[1] left-eye vergence velocity (rad/s), with a left frame
//                Spawn parameters: w_vividness, w_skin, w_motion (initial weights, >= 0),
//                decay (attention delta), fov_deg (wide camera), left_max_age_s, latency
//                (s, default 0): a frame's outputs go out this much robot time after it
//                arrived, the pipeline running meanwhile on a thread of the module's own
//                (the same outputs, stamped with the frame's time; a frame that arrives
//                sooner sends the last one's out first). 0: at once, on the module's thread.
//   head/control the head's reflexes (head_controller_step) at 50 Hz: STATE.target
//                (Vector[3] from eye/tracker), STATE.head (Vector[7]), STATE.gyro (Vector,
//                its last three values = head angular velocity rad/s about x fwd, y left,
//                z up), STATE.vergence (Vector[1]) -> STATE.velocity (Vector[7] head joint
//                velocities, rad/s). A target older than target_timeout_s counts as none.
// Bad input on a port (wrong size, non-finite values) is refused: the body keeps its state
// and shows the error in its status line ("refused: ...").
#include "actors/module_kind.hpp"

namespace cog::perception {

/// Registers touch, eye/vision and head/control.
void register_perception_kinds(actors::KindRegistry& reg);

}  // namespace cog::perception
