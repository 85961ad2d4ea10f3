#pragma once
// Abstract device interfaces: the boards and sensors of Cog. The simulation implements
// them (devices/sim_devices.hpp); a driver for the real hardware could too. Joint and
// channel names and orders are those of devices/vocabulary.hpp. None is thread-safe;
// each is used by the one module that owns it.
#include <array>
#include <string_view>
#include <vector>

#include "devices/image.hpp"

namespace cog::devices {

/// The MEI motion-control boards in torque mode (arms, hand, torso): a torque command
/// in per joint, optical-encoder position out (the encoders are on the torso joints).
class TorqueBoard {
 public:
  virtual ~TorqueBoard() = default;
  /// Command the torque (N*m) of one joint of kTorqueJoints. Finite values beyond the
  /// joint's limit saturate at the limit (as the amplifiers do); NaN/inf and unknown
  /// names throw cog::InputError and change nothing.
  virtual void command_torque(std::string_view joint, double torque_nm) = 0;
  /// Command all 17 torques at once, in kTorqueJoints order (N*m). All-or-nothing: if
  /// any is bad (wrong count, NaN/inf), throws cog::InputError and applies none.
  virtual void command_torques(const std::vector<double>& torques_nm) = 0;
  /// Torque limit (N*m, symmetric) of a joint.
  virtual double torque_limit(std::string_view joint) const = 0;
  /// Encoder angle (rad) of a torso joint (hip_a, hip_b, yoke); other names throw.
  virtual double encoder(std::string_view joint) const = 0;
};

/// The UEI A/D board: arm/hand potentiometers and the six tactile (FSR) channels.
class AdBoard {
 public:
  virtual ~AdBoard() = default;
  /// Potentiometer joint angle (rad, noisy) of an arm or hand joint (the first 14 of
  /// kTorqueJoints); other names throw cog::InputError.
  virtual double pot(std::string_view joint) = 0;
  /// All 14 potentiometer angles (rad) in kTorqueJoints order.
  virtual std::vector<double> pots() = 0;
  /// The six tactile signals (volts, 0..5 from the FSR interface circuit), in
  /// kTactileChannels order.
  virtual std::array<double, 6> tactile() = 0;
};

/// The head's MEI board in position mode: 7 joints under stiff position control.
class HeadBoard {
 public:
  virtual ~HeadBoard() = default;
  /// Set the position target (rad) of a head joint; clamped to the joint's range.
  virtual void command_position(std::string_view joint, double angle_rad) = 0;
  /// Set the velocity (rad/s) at which a head joint's target moves (the lowest level of
  /// head control in the thesis); the target stops at the range ends. 0 holds.
  virtual void command_velocity(std::string_view joint, double velocity_rad_s) = 0;
  /// Encoder angle (rad) of a head joint.
  virtual double encoder(std::string_view joint) const = 0;
  /// Joint velocity (rad/s) of a head joint, from the encoders.
  virtual double encoder_velocity(std::string_view joint) const = 0;
};

/// One reading of the head's InterSense gyroscope.
struct GyroReading {
  double pitch = 0;  ///< inclination of the head's forward axis above horizontal (rad, + up)
  double roll = 0;   ///< roll about the head's forward axis w.r.t. gravity (rad, + left side up)
  std::array<double, 3> angular_velocity{};  ///< rad/s about the head's x (fwd), y (left), z (up)
};

/// The head gyroscope: inclination (with respect to gravity) and angular velocity.
class Gyro {
 public:
  virtual ~Gyro() = default;
  /// The current reading.
  virtual GyroReading read() = 0;
};

/// One camera of the head (a framegrabber channel).
class Camera {
 public:
  virtual ~Camera() = default;
  /// Its name, one of kCameras.
  virtual std::string_view name() const = 0;
  /// Grab the current 128x128 RGB frame.
  virtual Image grab() = 0;
};

}  // namespace cog::devices
