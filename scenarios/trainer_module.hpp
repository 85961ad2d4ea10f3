#pragma once
// The `trainer` module: the person who teaches the robot, playing a lesson (a scenario
// file's text in its `lesson` parameter) against whatever robot its ports reach — in the
// deterministic runner, or on a live node (`cog scenario run FILE --node`).
//
//   in  STATE.arm     Vector[6]  the arm's joints (rad)        in STATE.hand  Vector[2]
//   in  ACT.actors    Activation every actor's AOUT.active (the trainer connects each new
//                                actor it sees; Activation.source tells them apart)
//   out CTL.touch     Vector[6]  stand-in body: the trainer's touch on the six channels
//   out CTL.show      Vector[4]  stand-in body: the features of what it shows
//   out CTL.guide     Vector[16] stand-in body: guiding hand (8 targets, 8 weights)
//   out CTL.rate_scale Vector[1] to the movers: a phase's spontaneous-rate factor
//   out CTL.cameras   Vector[1]  to sim/world: 0 while nothing has been shown yet
//   out STATE.report  Text       the lesson's result (JSON) when it is done
//   params: lesson=TEXT seed=N fast=0|1 body=cog|kinematic arm=MOD:PORT hand=MOD:PORT
//           and on Cog the hands' settings squeeze_n, distance_m, tilt, tap_s
// On the Cog body it acts in the simulated room through the node's SimWorld, so it runs
// only beside sim/world (ModuleKind::needs). It reads the model registry from sok space
// twice a second (FIND), as any tool would. Parameter memory: {"progress": ...} while the
// lesson plays, {"result": ...} once it is done (a restarted or restored trainer that is
// done stays done; one that was not begins its lesson again).
#include "actors/module_kind.hpp"

namespace cog::pamet {

inline constexpr const char* kTrainerKind = "trainer";

/// Adds the trainer kind.
void register_trainer_kind(actors::KindRegistry& reg);

}  // namespace cog::pamet
