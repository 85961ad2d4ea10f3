#pragma once
// The muscular model of one virtual muscle (thesis §3.4): a damped spring
// F = −K(l − l0) − B·l̇ + F0 whose set point l0 moves with the commanded velocity, and
// whose stiffness ramps to zero when its command stream falls silent (below 5 Hz) and
// back to the commanded value when commands return. Units: lengths in units (see
// skeletal_model.hpp), F in N·m-units, K in N·m-units per unit, B in N·m-units·s/unit.

namespace cog::meso {

/// Timing of activity and stiffness ramps, shared by all muscles.
struct MuscleTiming {
  double silence_s = 0.2;    // s; a muscle with no command for longer (stream < 5 Hz) goes limp
  double limp_tau_s = 0.5;   // s; time constant of the stiffness ramp down to zero
  double wake_tau_s = 0.25;  // s; time constant of the ramp back up to the commanded stiffness
};

/// Spring law F = −K(l − l0) − B·l̇ + F0.
inline double spring_force(double k, double l, double l0, double b, double l_dot, double f0) {
  return -k * (l - l0) - b * l_dot + f0;
}

/// Whether a muscle last commanded at last_cmd_t (s; negative = never) is active at t.
bool muscle_active(const MuscleTiming& timing, double last_cmd_t, double t);

/// One step of the first-order stiffness ramp toward target with time constant tau:
/// k + (target − k)(1 − e^(−dt/tau)).
double ramp_stiffness(double k, double target, double tau, double dt);

}  // namespace cog::meso
