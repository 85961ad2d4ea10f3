#pragma once
// meso's module kinds (thesis §3.3–3.5): motor/msprings and motor/jlimits.
//
// motor/msprings — the 500 Hz muscle loop (meso/body_muscles.hpp on meso's msprings)
//   in  STATE.theta     cog.msg.Vector[14]  arm/hand pots (rad), kTorqueJoints order (glue/uei)
//   in  STATE.torso     cog.msg.Vector[3]   torso encoders hip_a, hip_b, yoke (rad) (glue/mei)
//   in  VEL.muscles     cog.msg.MaskedCommand, masked_merge: mask + velocity (units/s) +
//                       stiffness (N·m/rad) per muscle, meso's muscle order (18)
//   in  CTL.damping     cog.msg.Vector[18]  B per muscle;  CTL.bias  cog.msg.Vector[18]  F0
//   out STATE.torque    cog.msg.Vector[17]  joint torques (N·m) every step, to glue/mei
//   out STATE.length / STATE.force / STATE.discomfort / STATE.efficiency  Vector[18] at 50 Hz
//   out STATE.joints    cog.msg.Vector[17]  the joint angles used (rad), at 50 Hz
//   out STATE.arm       cog.msg.Vector[6]   right arm r_sh_a … r_wr_b (rad), 50 Hz (pamet's STATE.arm)
//   out STATE.hand      cog.msg.Vector[2]   r_paddle, r_thumb (rad), 50 Hz (pamet's STATE.hand order)
//   params: rate=500 out_rate=50 complex=0|1 hold=0|1 torso_k=100 torso_p_avail=25
//           vel_tau=0.01 (s, low-pass of the differenced joint velocity)
//   Bad commands (NaN/inf, out of range, wrong sizes) are refused whole and counted in
//   the status line. Muscles go limp when their stream falls below 5 Hz, unless hold=1:
//   then a silent muscle keeps its last set point and stiffness. Torso muscles no one
//   commands hold the torso upright at torso_k (0 = limp torso, which falls on its stops).
//
// motor/jlimits — learned joint limits and joint pain (meso/jlimits.hpp)
//   in  STATE.theta Vector[14], STATE.torso Vector[3] (as msprings)
//   out STATE.pain   cog.msg.Vector[17]  pain δ in [0, 1] per joint, at `rate` (50 Hz)
//   out STATE.limits cog.msg.Vector[34]  learned low limits then high limits (rad), 1 Hz
//   params: rate=50 band=0.15 decay_tau=7200 (s). The limits live in parameter memory,
//   so they survive a kill or crash of the body.
#include "actors/module_kind.hpp"

namespace cog::meso {

/// Adds motor/msprings and motor/jlimits to a registry.
void register_meso_kinds(actors::KindRegistry& reg);

}  // namespace cog::meso
