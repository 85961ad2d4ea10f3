#pragma once
// The one-finger toy robot of thesis §5.1 as a module: the shell of pamet/finger.hpp's model.
//
//   pamet/finger-body   CMD.muscles (MaskedCommand, muscle slot 0, masked_merge),
//                       CTL.touch (Vector[6], the trainer's touch levels 0..1),
//                       CTL.guide (Vector[2]: target θ (rad), weight > 0 while guiding)
//                       → STATE.finger (Vector[1], θ rad), STATE.tactile (Vector[6]); 50 Hz
#include "actors/module_kind.hpp"
#include "pamet/finger.hpp"

namespace cog::pamet {

/// Registers pamet/finger-body.
void register_finger_body(actors::KindRegistry& reg);

}  // namespace cog::pamet
