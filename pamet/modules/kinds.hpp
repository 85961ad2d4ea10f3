#pragma once
// pamet's module kinds (thesis §5.2-5.4): thin actor wrappers around the pure models.
//
//   pamet/movers                 a mutually-inhibiting group of movers (Table 7.1): inports
//                                ACT.<mover>, CTL.rate_scale (spontaneous-rate factor), outports
//                                AOUT.<mover> (its activation while active) and CMD.muscles
//                                (MaskedCommand in meso's muscle order)
//   pamet/proto-mover-modeller   spawns a _MvMOD/ per (state parameter × mover)
//   pamet/mover-modeller         §6.1 batch regression; registers the model, or exits
//   pamet/proto-controller       groups registered mover models, spawns _CTRL/ controllers
//   pamet/controller             VEL.in (grab, 60 ms) → ACT.<mover>
//   pamet/proto-action-modeller  spawns a _PCMod/ per controlled state (position_constant=1)
//                                and a _PPMod/ per (controlled state × goal state in
//                                goals=MODULE:PORT,...)
//   pamet/action-modeller        §6.2 position-constant models (spawns _PCA/ actors), or
//                                with goal= position-parameter models on e = s_c − s_g
//                                (STATE.goal; spawns _PPA/ actors)
//   pamet/actor                  §5.3.3; STATE.in, ACT.in (+ STATE.goal for _PPA/) → VEL.out,
//                                AOUT.active
//   pamet/proto-trigger-modeller spawns a _PTMod/ per (actor × stimulus)
//   pamet/trigger-modeller       §6.3; spawns _PTG/ triggers
//   pamet/trigger                §5.3.4; STATE.in → AOUT.out (P(T|s)) to its actor
//   pamet/proto-transform-modeller  samples xs=… × ys=… state parameters, spawns a _XFMMod/
//                                per pair that moves together (comotion.hpp)
//   pamet/transform-modeller     §6.4 unsupervised EM on (x, y) pairs; spawns a _XFM/
//   pamet/transformer            §5.3.5: STATE.x → STATE.yhat, AOUT.xy = P(T|x,y),
//                                VEL.in ẏ (or STATE.goal y*) → VEL.out ẋ to x's controller
//   emo/happy, emo/sad           §5.4.2, 40 Hz
//   pamet/kinematic-body         stand-in body (6 arm + 2 hand joints) for runs without MuJoCo
//   pamet/finger-body            the one-finger toy robot of §5.1 (finger_body.hpp)
// Run-time modules spawn, connect and exit through the node's control plane
// (BodyContext::control) and read the model registry from sok space (registry.hpp): what
// pamet makes is a module like any other, listed, killable, checkpointed and placed by
// the rack's placements. What each keeps in parameter memory is in pamet/records.hpp.
// Implemented by family in kinds_movers/controllers/actions/triggers/bodies.cpp.
// Proto-modules wake when the age module's STATE.age reaches their wake age (§5.4.1).
// Parameters starting with "child." on a proto-module or modeller are passed (without
// the prefix) to what it spawns.
#include "actors/module_kind.hpp"

namespace cog::pamet {

/// Registers every kind above.
void register_pamet_kinds(actors::KindRegistry& reg);

}  // namespace cog::pamet
