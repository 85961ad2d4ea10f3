#pragma once
// Sensor transfer functions of the simulated hardware, kept apart from MuJoCo so they
// can be checked by hand.
#include <array>

namespace cog::devices {

/// The FSR pad with its interface circuit (thesis Fig. 4-3b): voltage rises from 0 with
/// force, most steeply at low force, and saturates toward v_max.
struct FsrParams {
  double v_max = 5.0;         ///< saturation voltage (V)
  double half_force_n = 1.5;  ///< force giving v_max/2 (N); ~150 g, the steep low-force region
};

/// Voltage (V) of an FSR channel for a total normal force (N, >= 0; negative counts as
/// 0): v_max * F / (F + half_force). NaN throws cog::InputError.
double fsr_voltage(const FsrParams& p, double force_n);

/// Inclination of a frame from its rotation matrix (row-major 3x3, columns are the
/// frame's x, y, z axes in world coordinates, world z up): {pitch, roll} in rad.
/// pitch = asin(x_axis.z) (+ nose up), roll = atan2(y_axis.z, z_axis.z) (+ left side up).
std::array<double, 2> inclination(const double* xmat9);

}  // namespace cog::devices
