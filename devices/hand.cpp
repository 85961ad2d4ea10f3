#include "devices/hand.hpp"

#include <cmath>
#include <string>

#include "common/check.hpp"

namespace cog::devices {

std::string_view gesture_name(HandGesture g) {
  switch (g) {
    case HandGesture::reaching: return "reaching";
    case HandGesture::grasping: return "grasping";
    case HandGesture::pinching: return "pinching";
    case HandGesture::pointing: return "pointing";
  }
  COG_CHECK(false, "bad HandGesture value");
  return "";
}

HandGesture gesture_from_name(std::string_view name) {
  for (HandGesture g : {HandGesture::reaching, HandGesture::grasping, HandGesture::pinching, HandGesture::pointing})
    if (gesture_name(g) == name) return g;
  COG_REQUIRE(false, "unknown hand gesture '" << std::string(name) << "' (reaching, grasping, pinching, pointing)");
  return HandGesture::reaching;
}

std::array<double, 2> gesture_torques(HandGesture g, double torque_nm) {
  COG_REQUIRE(std::isfinite(torque_nm) && torque_nm > 0, "gesture torque must be > 0 N*m, got " << torque_nm);
  const bool pinch_closed = g == HandGesture::grasping || g == HandGesture::pinching;
  const bool paddle_closed = g == HandGesture::grasping || g == HandGesture::pointing;
  return {pinch_closed ? torque_nm : -torque_nm, paddle_closed ? torque_nm : -torque_nm};
}

}  // namespace cog::devices
