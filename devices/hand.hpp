#pragma once
// Cog's right hand (thesis §4.1): three digits on two torque motors. The thumb and
// finger are linked (r_thumb) and pinch together; the paddle has its own motor
// (r_paddle). Driving both motors to combinations of their position limits gives the
// four primary gestures.
#include <array>
#include <string_view>

namespace cog::devices {

/// The four primary gestures of the hand (thesis Fig. 4-2).
enum class HandGesture {
  reaching,  ///< all digits open
  grasping,  ///< all digits closed
  pinching,  ///< thumb and finger closed, paddle open
  pointing,  ///< thumb and finger open (finger extended), paddle closed
};

/// Name of a gesture ("reaching", "grasping", "pinching", "pointing").
std::string_view gesture_name(HandGesture g);
/// Gesture from its name; unknown names throw cog::InputError.
HandGesture gesture_from_name(std::string_view name);

/// Torques {r_thumb, r_paddle} (N*m) driving the hand to a gesture: +/- torque_nm
/// toward the closing (+) or opening (-) stop of each motor. torque_nm must be > 0.
std::array<double, 2> gesture_torques(HandGesture g, double torque_nm);

}  // namespace cog::devices
