#pragma once
// Head control maths (thesis §4.2.1): the eye servo toward the tracked target, the
// centering reflex (the head turns toward where the eyes look while the eyes counter-
// rotate, so gaze stays on the target) and the VOR (gyro feedback keeps gaze fixed when
// the torso moves the head). Velocities are rad/s in the joint conventions of gaze.hpp
// (pan + left, tilt + up). The head is velocity-commanded; these return velocities.
#include "perception/gaze.hpp"

namespace cog::perception {

/// Velocities for the eyes (rad/s): conjugate pan (both eyes) and the shared tilt.
struct EyeVelocity {
  double pan = 0, tilt = 0;
};

/// Constant parameters of the eye servo.
struct EyeServoParams {
  double gain = 4.0;       ///< eye velocity per radian of retinal error (1/s); our choice
  double max_speed = 4.0;  ///< speed limit per axis (rad/s)
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const EyeServoParams& p);

/// Eye velocity that turns the camera toward the target `pixel` (pixels, in `camera`):
/// gain x the target's angle off the optical axis, clipped to max_speed per axis.
EyeVelocity eye_servo(const EyeServoParams& p, const CameraModel& camera, cv::Point2d pixel);

/// Constant parameters of the centering reflex.
struct CenteringParams {
  double delay_s = 0.3;       ///< eyes must stay off-centre this long before the head follows (s); thesis: "a short delay"
  double gain = 2.0;          ///< neck velocity per radian of eye offset (1/s)
  double deadband_rad = 0.02; ///< eye offsets below this are "centred" (rad)
  double max_speed = 2.0;     ///< neck speed limit per axis (rad/s)
  /// The neck's joint ranges, +-(rad) (devices/models/cog.xml: neck_pan 1.2, neck_tilt 0.6).
  /// The reflex never commands the neck past range - range_margin_rad within one period:
  /// at the stop the joint would not move while the eyes still counter-rotated, and the
  /// gaze would drift off the target.
  double neck_pan_range_rad = 1.2;
  double neck_tilt_range_rad = 0.6;
  double range_margin_rad = 0.02;
};

/// Time the eyes have been off-centre, per axis.
struct CenteringState {
  double off_centre_pan_s = 0, off_centre_tilt_s = 0;
};

/// Output of the centering reflex: neck velocities and the eyes' counter-rotation (rad/s).
struct CenteringCommand {
  double neck_pan = 0, neck_tilt = 0;  ///< neck joint velocities (rad/s)
  EyeVelocity eye_compensation;        ///< add to the eye command: -neck velocity, so gaze stays fixed
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const CenteringParams& p);

/// One control period of dt seconds at head pose `pose` (conjugate eye pan = mean of the
/// two eye pans). After delay_s off-centre the neck turns toward the eyes' direction at
/// gain x offset, clipped so the neck stays inside its range; the eyes counter-rotate by
/// the same amount. Bad input -> cog::InputError.
CenteringCommand centering_step(const CenteringParams& p, CenteringState& s, const HeadPose& pose, double dt);

/// Constant parameters of the vestibulo-ocular reflex.
struct VorParams {
  double gain = 1.0;  ///< fraction of the measured external rotation the eyes cancel (1 = full)
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const VorParams& p);

/// Eye velocity (rad/s) that cancels the part of the head's rotation not caused by its
/// own neck joints: gyro angular velocity `gyro` (rad/s, head frame: x forward, y left,
/// z up) gives gaze rates pan = w_z, tilt = -w_y; the commanded neck velocities
/// (feed-forward, already cancelled by the centering counter-rotation) are subtracted.
EyeVelocity vor_step(const VorParams& p, const Eigen::Vector3d& gyro, double neck_pan_velocity,
                     double neck_tilt_velocity);

}  // namespace cog::perception
