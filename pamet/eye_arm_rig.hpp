#pragma once
// The simulated Cog set up for the eye-hand experiments (internal to pamet's experiments:
// eye_arm_recording.cpp, reach.cpp): a fresh CogSim with the head and eyes fixed, every
// torque joint held by PD + gravity compensation toward a target, the right palm.
#include <array>
#include <memory>

#include "devices/cog_sim.hpp"
#include "devices/vocabulary.hpp"
#include "pamet/eye_arm_recording.hpp"

namespace cog::pamet::eye_arm {

/// The minimum-jerk profile s³(10 − 15s + 6s²) for s in [0, 1].
double min_jerk(double s);

/// The rig: the sim, each torque joint's target (rad) and the babbling joints' indices.
struct Rig {
  std::unique_ptr<devices::CogSim> sim;
  std::array<double, devices::kTorqueJoints.size()> target{};
  std::array<int, devices::kTorqueJoints.size()> dof{};
  std::array<std::size_t, 4> arm{};  // kTorqueJoints index of each of p.joints
  int palm = -1;

  /// A fresh sim (p.seed, p.timestep_s), the arm at the middle of its ranges, the gaze fixed.
  explicit Rig(const EyeArmParams& p);
  /// One physics step with PD + gravity compensation toward the targets.
  void step();
  /// The palm's centre plus an offset in the hand's frame (world, m), at the current state.
  std::array<double, 3> spot(const std::array<double, 3>& off);
};

/// A world point (m) in a camera's frame at its current pose: (right, up, forward) in m,
/// what the eyes' vergence on the point reports.
std::array<double, 3> eye_frame_point(const devices::CogSim& sim, std::string_view camera, const std::array<double, 3>& world);

}  // namespace cog::pamet::eye_arm
