#include "devices/vocabulary.hpp"

#include <string>

#include "common/check.hpp"

namespace cog::devices {
namespace {
template <std::size_t N>
std::size_t find_name(const std::array<std::string_view, N>& names, std::string_view name,
                      const char* what) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return i;
  COG_REQUIRE(false, "unknown " << what << " '" << std::string(name) << "'");
  return 0;  // not reached
}
}  // namespace

std::size_t torque_joint_index(std::string_view name) {
  return find_name(kTorqueJoints, name, "torque joint");
}
std::size_t head_joint_index(std::string_view name) {
  return find_name(kHeadJoints, name, "head joint");
}
std::size_t tactile_channel_index(std::string_view name) {
  return find_name(kTactileChannels, name, "tactile channel");
}
std::size_t camera_index(std::string_view name) { return find_name(kCameras, name, "camera"); }

}  // namespace cog::devices
