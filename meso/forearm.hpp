#pragma once
// A one-joint forearm under gravity for the holding/fatigue experiment: the upper arm
// hangs vertically, θ is the elbow flexion (0 = forearm hanging straight down,
// π/2 = horizontal), I·θ̈ = τ − m·g·c·sin θ − b·θ̇, with hard stops at the joint limits.
// (The full body is MuJoCo's, in devices/; this is only meso's test bench.)

namespace cog::meso {

struct ForearmParams {
  double mass_kg = 1.6;       // forearm and hand
  double com_m = 0.17;        // elbow to centre of mass
  double inertia = 0.06;      // kg·m² about the elbow
  double damping = 0.2;       // N·m·s/rad, joint friction
  double gravity = 9.81;      // m/s²
  double theta_min = 0.0;     // rad, stop
  double theta_max = 2.6;     // rad, stop
};

struct ForearmState {
  double theta = 0;      // rad
  double theta_dot = 0;  // rad/s
};

/// Gravity torque on the elbow at θ (N·m): −m·g·c·sin θ.
double forearm_gravity_torque(const ForearmParams& p, double theta);

/// Semi-implicit Euler step of dt (s) under applied torque tau (N·m); a stop zeroes the
/// velocity into it. Throws cog::InputError on non-finite tau or dt ≤ 0 (state unchanged).
void forearm_step(const ForearmParams& p, ForearmState& s, double tau, double dt);

}  // namespace cog::meso
