#pragma once
// A trainer's schedule written as JSON, for scenarios. The format:
//   {"actions": [
//     {"type": "squeeze", "channel": "thumb_inner", "t": 1.0, "force": 2.0, "duration": 0.5},
//     {"type": "squeeze", "channel": "finger_inner", "thumb_channel": "thumb_inner", "t": 6.0,
//      "force": 2.0, "duration": 0.5},                 // both fingers: two pads at once
//     {"type": "tap", "channel": "paddle_outer", "t": 2.0, "force": 1.0},
//     {"type": "grab_arm", "arm": "right", "t": 3.0, "posture": [0.7, 0.3, 0.2, 1.0, 0.2, -0.3],
//      "move": 1.5, "hold": 0.5},
//     {"type": "present", "object": "red_ball", "t": 5.0, "pan": 0.2, "tilt": -0.1,
//      "distance": 0.6, "move": 1.0, "hold": 2.0},
//     {"type": "walk", "path": [[0.0, 2.0, 1.0], [4.0, 2.0, -1.0]]}   // [t s, x m, y m]
//   ]}
// Units: seconds, newtons, radians, metres (as in trainer.hpp).
#include <nlohmann/json.hpp>

#include "devices/trainer.hpp"

namespace cog::devices {

/// Schedule every action of a script on the trainer. All-or-nothing: a malformed script
/// (missing or mistyped field, unknown type, a value the trainer refuses) throws
/// cog::InputError naming the action, and the trainer's schedule is left as it was.
/// Returns the number of actions scheduled.
std::size_t apply_trainer_script(Trainer& tr, const CogSim& sim, const nlohmann::json& script);

}  // namespace cog::devices
