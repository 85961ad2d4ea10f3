#pragma once
// The series-elastic actuator (thesis §3.2; Williamson): the motor drives the joint
// through a torsion spring, and the torque loop (run by the MEI card at 1600 Hz) has an
// effective bandwidth of about 25-30 Hz. Modelled in code as a first-order low-pass
// between the commanded and the delivered torque, with cutoff at that bandwidth.

namespace cog::devices {

/// Constant parameters of the SEA model.
struct SeaParams {
  double bandwidth_hz = 27.5;  ///< effective torque bandwidth (Hz); thesis: 25-30 Hz
};

/// Time constant (s) of the first-order lag: 1 / (2 pi bandwidth).
double sea_time_constant(const SeaParams& p);

/// Delivered torque (N*m) after dt seconds with the command held at commanded_nm,
/// from delivered_nm: exact step of tau' = (commanded - tau)/T, i.e.
/// tau + (1 - exp(-dt/T)) (commanded - tau). dt must be >= 0.
double sea_step(const SeaParams& p, double delivered_nm, double commanded_nm, double dt);

}  // namespace cog::devices
