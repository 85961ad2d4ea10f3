#pragma once
// Cog's 18 virtual muscles as motor/msprings runs them (pure code, no CAF): two meso
// msprings aggregates on one skeleton — the postural (torso) muscles HipA, HipB, Yoke
// with fatigue-resistant constants (a larger metabolic influx p_avail), the rest with
// the thesis' constants — plus two standing commands the module issues itself:
//  * tonic posture: a postural muscle no one commands keeps stiffness torso_k with its
//    set point driven back to the upright length (the torso falls onto its stops with
//    zero torque; the thesis never brought the torso on-line, so this is ours);
//  * hold (optional): a muscle whose command stream stops keeps its last set point and
//    stiffness instead of going limp (the thesis' 5 Hz rule applies when hold is off);
//    with hold_return_tau_s > 0 the held set point drifts back to the rest posture, so
//    spontaneous movement explores around rest instead of walking the arm onto its stops.
// Units as in meso: lengths in units, K in N·m-units/unit, forces N·m-units, torques N·m.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "meso/msprings.hpp"

namespace cog::meso {

/// Constants of the muscle set.
struct BodyMusclesParams {
  MspringsParams main;        // every muscle; thesis fatigue constants (postural ones unused)
  MspringsParams postural;    // the same muscles; postural fatigue constants (others unused)
  std::uint64_t postural_mask = 0;  // mask bits of HipA, HipB, Yoke
  double torso_k = 100;       // N·m-units/unit, tonic stiffness of postural muscles, capped at each
                              // muscle's max (Yoke 60); 0 = limp torso
  double tonic_tau_s = 0.2;   // s, time constant with which a tonic set point returns upright
  double tonic_max_v = 0.5;   // units/s, largest set-point speed of the tonic return
  bool hold = false;          // silent streams hold their last set point and stiffness
  double hold_after_s = 0.1;  // s of silence after which hold takes over (< silence_s)
  double hold_return_tau_s = 0;  // s; > 0: a held set point returns to its length at `rest`
                                 // with this time constant (postural tone; 0 = it stays put)
  Eigen::VectorXd rest;          // rad, the relaxed posture: arms half bent, hand half open,
                                 // every joint inside its range (0 is a stop for several)
  bool clamp_setpoints = true;   // set points stay within the lengths the joints' ranges reach
                                 // (± setpoint_margin), so a mover pushing a joint into its stop
                                 // does not wind the set point up far beyond it
  double setpoint_margin = 0.1;  // units
  Eigen::VectorXd l0_min, l0_max;  // units, per muscle (from the skeleton, cog_joint_ranges)
  Eigen::VectorXd l_rest;        // units, each muscle's length at `rest` (from the skeleton)
  Eigen::VectorXd upright;    // rad, the posture whose postural lengths tonic muscles keep
};

/// What the muscle set changes.
struct BodyMusclesState {
  MspringsState main, postural;
  Eigen::VectorXd ext_t;      // s, arrival time of each muscle's last external command (−1 never)
  Eigen::VectorXd ext_k;      // last externally commanded stiffness per muscle
  Eigen::VectorXd torque;     // N·m, last step's joint torques (sum of both, clamped)
  std::uint64_t accepted = 0, rejected = 0;
  std::string last_rejection;
};

/// Params for Cog (cog_body.hpp). torso_k in [0, 100] (the hip muscles' max stiffness),
/// postural_p_avail > 0 W; throws cog::InputError otherwise.
BodyMusclesParams body_muscles_params(bool complex_coupling, double torso_k, double postural_p_avail, bool hold);

/// A state at rest at posture θ (17 rad): all muscles limp, stores full.
BodyMusclesState body_muscles_init(const BodyMusclesParams& p, const Eigen::VectorXd& theta);

/// Applies an external masked command that arrived at robot time `now` (s). It is
/// validated against meso's limits (NaN/inf, |v|, K range, mask, sizes); a bad one is
/// refused whole, counted in `rejected` with its reason, and false is returned. Good
/// commands are stamped with `now` (so a hold refresh never makes a fresh command look old).
bool body_muscles_command(const BodyMusclesParams& p, BodyMusclesState& s, MaskedCommand cmd, double now);

/// Damping B / bias F0 inputs (18 values); throw cog::InputError and change nothing on
/// bad input (meso's limits).
void body_muscles_set_damping(const BodyMusclesParams& p, BodyMusclesState& s, const Eigen::VectorXd& b);
void body_muscles_set_bias(const BodyMusclesParams& p, BodyMusclesState& s, const Eigen::VectorXd& f0);

/// Swaps the skeletal model at run time (complex: Appendix A geometry; else pulleys),
/// keeping each muscle's deflection at θ (17 rad) so torques do not jump. All or
/// nothing: throws cog::InputError and changes nothing on a bad θ.
void body_muscles_set_coupling(BodyMusclesParams& p, BodyMusclesState& s, bool complex, const Eigen::VectorXd& theta);

/// One 500 Hz step at time t (s), length dt (s), angles θ (rad) and velocities θ̇ (rad/s):
/// issues the tonic and hold commands, steps both aggregates and returns the joint
/// torques (N·m) clamped to the motors' limits. Throws like msprings_step.
Eigen::VectorXd body_muscles_step(const BodyMusclesParams& p, BodyMusclesState& s, const Eigen::VectorXd& theta,
                                  const Eigen::VectorXd& theta_dot, double t, double dt);

/// Per-muscle outputs of the last step, each taken from the muscle's own aggregate.
Eigen::VectorXd body_muscles_length(const BodyMusclesParams& p, const BodyMusclesState& s);      // units
Eigen::VectorXd body_muscles_force(const BodyMusclesParams& p, const BodyMusclesState& s);       // N·m-units
Eigen::VectorXd body_muscles_discomfort(const BodyMusclesParams& p, const BodyMusclesState& s);  // [0, 1]
Eigen::VectorXd body_muscles_efficiency(const BodyMusclesParams& p, const BodyMusclesState& s);  // [0, 1]
Eigen::VectorXd body_muscles_stiffness(const BodyMusclesParams& p, const BodyMusclesState& s);   // K in effect

}  // namespace cog::meso
