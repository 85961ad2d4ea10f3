#pragma once
// The head's default behaviour in one step (thesis §4.2.1): the eyes servo toward the
// tracked target, the centering reflex turns the neck while the eyes counter-rotate,
// the VOR cancels rotation imposed from outside (torso motion, from the gyroscope), and
// the left eye adds the vergence correction (Cog is right-eye dominant). Output: the
// seven head joint velocities (rad/s, HeadJoint order) for the velocity-commanded head.
#include <array>

#include <Eigen/Core>

#include "perception/head_control.hpp"

namespace cog::perception {

/// Velocities for the seven head joints (rad/s), indexed by HeadJoint.
using HeadVelocities = std::array<double, kHeadJoints>;

/// Constant parameters of the composed controller.
struct HeadControllerParams {
  EyeServoParams servo;
  CenteringParams centering;
  VorParams vor;
  /// Thesis §4.2.4: "the eyes and head are stationary for a few moments before a new
  /// target is acquired". When true, a period without a target pauses the centering
  /// reflex too (its timers restart), so the head holds still until the tracker has a new
  /// target; the VOR still runs. False: centering goes on without a target.
  bool still_without_target = true;
};

/// State of the composed controller (the centering reflex's timers).
struct HeadControllerState {
  CenteringState centering;
};

/// Inputs of one control period.
struct HeadControllerInput {
  HeadPose pose{};                 ///< current joint angles (rad)
  bool target_valid = false;       ///< the tracker holds a target
  cv::Point2d target_pixel;        ///< its pixel in the right wide camera
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();  ///< head angular velocity (rad/s, head frame x fwd, y left, z up)
  double vergence_velocity = 0;    ///< left-eye correction from vergence_velocity() (rad/s); 0 if none
  double dt = 0.02;                ///< control period (s)
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const HeadControllerParams& p);

/// One period: neck pan/tilt from centering; eye pans = servo + counter-rotation + VOR
/// (left eye + vergence); eye tilt likewise; neck roll and lean 0. Without a target (and
/// still_without_target) only the VOR moves the eyes. Bad input ->
/// cog::InputError, state unchanged.
HeadVelocities head_controller_step(const HeadControllerParams& p, HeadControllerState& s, const CameraModel& camera,
                                    const HeadControllerInput& in);

}  // namespace cog::perception
