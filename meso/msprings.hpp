#pragma once
// motor/msprings as a pure aggregate (thesis §3.3–3.5.2): every 1/500 s it evaluates
// the skeletal model l(θ), R = ∂l/∂θ, moves each set point l0 by its commanded
// velocity, computes the spring force F = −K(l − l0) − B·l̇ + F0, runs the fatigue model
// (F_out = φF) and returns the joint torques τ = Rᵀ F_out clamped to each motor's limit.
// Commands arrive as masked (velocity, stiffness) vectors; bit i addresses muscle i.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "meso/fatigue.hpp"
#include "meso/muscle.hpp"
#include "meso/skeletal_model.hpp"

namespace cog::meso {

/// Constants of msprings (the skeleton may be swapped at run time: msprings_set_skeleton).
struct MspringsParams {
  std::shared_ptr<const SkeletalModel> skeleton;
  std::vector<std::string> muscle_names;  // in mask order (bit i = muscle i)
  Eigen::VectorXd damping;        // per muscle B at start (N·m-units·s/unit)
  Eigen::VectorXd max_damping;    // per muscle, largest accepted B
  Eigen::VectorXd max_stiffness;  // per muscle, largest accepted K (N·m-units/unit)
  Eigen::VectorXd max_velocity;   // per muscle, largest accepted |v| (units/s)
  Eigen::VectorXd max_bias;       // per muscle, largest accepted |F0| (N·m-units)
  Eigen::VectorXd torque_limit;   // per joint, |τ| clamp (N·m)
  FatigueParams fatigue;          // shared by all muscles, as in the thesis
  MuscleTiming timing;            // silence (5 Hz) and stiffness ramp time constants
  double rate_hz = 500;           // Hz, the thesis' loop rate (for the module; step takes dt)
};

/// A masked velocity/stiffness command (messages/payloads.proto MaskedCommand).
struct MaskedCommand {
  double t = 0;                // s, robot time the command was sent
  std::uint64_t mask = 0;      // bit i set: entries i apply to muscle i
  Eigen::VectorXd velocity;    // units/s of set-point change, one per muscle
  Eigen::VectorXd stiffness;   // N·m-units/unit, one per muscle
};

/// Everything msprings changes; outputs of the last step are kept for the STATE ports.
struct MspringsState {
  double t = 0;                  // s, time of the last step
  bool stepped = false;
  Eigen::VectorXd l0;            // set points (units)
  Eigen::VectorXd v_cmd, k_cmd;  // last commanded velocity and stiffness per muscle
  Eigen::VectorXd k_eff;         // stiffness in effect after ramping
  Eigen::VectorXd damping, bias; // B and F0 inputs
  Eigen::VectorXd last_cmd_t;    // s, time of each muscle's last command (−1 = never)
  std::vector<FatigueState> stores;
  // Outputs of the last step.
  Eigen::VectorXd length, length_rate;  // l (units), l̇ (units/s)
  Eigen::MatrixXd moment_arms;          // R = ∂l/∂θ (muscles × joints)
  Eigen::VectorXd force_required;       // F before fatigue
  Eigen::VectorXd force;                // F_out = φF
  Eigen::VectorXd power, efficiency, discomfort;  // fatigue per muscle
  Eigen::VectorXd torque;               // N·m, after clamping
  std::uint64_t commands_accepted = 0, commands_rejected = 0;
  std::string last_rejection;           // why the last rejected command was refused
};

/// Throws cog::InputError unless every per-muscle/per-joint vector matches the skeleton
/// and all values are finite and non-negative.
void validate(const MspringsParams& p);

/// msprings for Cog's 18 muscles (cog_body.hpp) on the simple or the complex skeleton.
MspringsParams cog_msprings_params(bool complex_coupling = false);

/// A state at rest at posture θ: set points at the current lengths, every muscle limp
/// (never commanded), stores full. Throws cog::InputError on a bad θ.
MspringsState msprings_init(const MspringsParams& p, const Eigen::VectorXd& theta);

/// Throws cog::InputError (one clear line) if cmd is malformed: non-finite time, mask bits
/// beyond the muscle count, vectors of the wrong size, or a masked entry that is
/// non-finite, |v| > max_velocity, K < 0 or K > max_stiffness.
void validate_command(const MspringsParams& p, const MaskedCommand& cmd);

/// Applies a masked command: for each set bit, the muscle's velocity and stiffness are
/// replaced and its stream is marked alive at cmd.t (a limp muscle waking up restarts
/// its set point from its current length). Entries older than a muscle's last command
/// are skipped (out-of-order delivery). A bad command is ignored entirely, counted in
/// commands_rejected with its reason in last_rejection, and false is returned.
bool msprings_command(const MspringsParams& p, MspringsState& s, const MaskedCommand& cmd);

/// Sets the damping input B (one per muscle, 0 ≤ B ≤ max_damping); throws cog::InputError
/// and changes nothing on bad input.
void msprings_set_damping(const MspringsParams& p, MspringsState& s, const Eigen::VectorXd& b);
/// Sets the bias input F0 (one per muscle, |F0| ≤ max_bias); throws like set_damping.
void msprings_set_bias(const MspringsParams& p, MspringsState& s, const Eigen::VectorXd& f0);

/// Replaces the skeletal model at run time, keeping each muscle's deflection l − l0 at θ
/// (so torques do not jump for a model that agrees locally). Throws cog::InputError and
/// changes nothing if the new model's sizes differ or θ is bad.
void msprings_set_skeleton(MspringsParams& p, MspringsState& s, std::shared_ptr<const SkeletalModel> skeleton,
                           const Eigen::VectorXd& theta);

/// One control step at time t (s) of length dt (s, 0 < dt ≤ 0.1) with joint angles θ (rad)
/// and velocities θ̇ (rad/s); returns joint torques (N·m). Throws cog::InputError and
/// changes nothing on wrong sizes, non-finite values, bad dt or t earlier than the last step.
Eigen::VectorXd msprings_step(const MspringsParams& p, MspringsState& s, const Eigen::VectorXd& theta,
                              const Eigen::VectorXd& theta_dot, double t, double dt);

}  // namespace cog::meso
