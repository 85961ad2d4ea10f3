#include "scenarios/sim_effector.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/check.hpp"
#include "devices/vocabulary.hpp"

namespace cog::pamet {

SimEffector::SimEffector(std::shared_ptr<devices::SimWorld> world, Params p) : world_(std::move(world)), p_(p) {
  COG_REQUIRE(world_ != nullptr, "SimEffector needs a SimWorld");
}

double SimEffector::sim_start(double robot_t) const {
  return std::max(robot_t - world_->robot_t0(), devices::sim_time(world_->sim())) + 0.002;
}

bool SimEffector::touch(const std::vector<std::size_t>& channels, double level, double duration_s, double now) {
  if (channels.empty()) return false;
  // A tap (one channel) is the finger's, quick (tap_s); a squeeze (several channels)
  // presses the last with the finger and the one before with the thumb ({0, 2}: the
  // thumb's and the finger's inner pads, the palm side a hand closing on Cog's touches).
  const bool tap = channels.size() == 1;
  if (tap) duration_s = std::min(duration_s, p_.tap_s);
  const std::size_t finger = channels.back(), thumb = tap ? 0 : channels[channels.size() - 2];
  auto lock = world_->lock();
  try {
    COG_REQUIRE(finger < devices::kTactileChannels.size() && thumb < devices::kTactileChannels.size(),
                "tactile channel " << std::max(finger, thumb) << " out of range");
    auto& tr = world_->trainer();
    const double t0 = sim_start(now), force = std::clamp(level, 0.05, 1.0) * p_.squeeze_force_n;
    if (tap)
      devices::squeeze(tr, world_->sim(), devices::kTactileChannels[finger], t0, force, duration_s);
    else
      devices::squeeze(tr, world_->sim(), devices::kTactileChannels[finger], devices::kTactileChannels[thumb], t0, force,
                       duration_s);
    return true;
  } catch (const InputError&) {
    ++refused_;
    return false;
  }
}

double SimEffector::present(const std::string& object, double from, double duration_s, double now) {
  auto lock = world_->lock();
  try {
    const double t0 = sim_start(std::max(from, now));
    devices::present_object(world_->trainer(), world_->sim(), object, t0, p_.pan, p_.tilt, p_.distance_m, p_.move_s,
                            duration_s);
    return t0 + p_.move_s + world_->robot_t0();
  } catch (const InputError&) {
    ++refused_;
    return std::nan("");
  }
}

bool SimEffector::guide(const std::vector<double>& target, double move_s, double hold_s, double now) {
  if (target.size() != 6) return false;
  std::array<double, 6> q{};
  std::copy(target.begin(), target.end(), q.begin());
  auto lock = world_->lock();
  try {
    devices::grab_arm(world_->trainer(), world_->sim(), "right", sim_start(now), q, move_s, hold_s);
    return true;
  } catch (const InputError&) {
    ++refused_;
    return false;
  }
}

}  // namespace cog::pamet
