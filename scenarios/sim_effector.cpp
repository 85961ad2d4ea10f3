#include "scenarios/sim_effector.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/check.hpp"
#include "devices/vocabulary.hpp"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {

SimEffector::SimEffector(std::shared_ptr<devices::SimWorld> world, Params p)
    : rng_(Rng::for_module(p.seed, "trainer.places")), world_(std::move(world)), p_(p) {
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

bool SimEffector::random_place(std::array<double, 3>& world) {
  const auto& sim = world_->sim();
  // Ahead of the head's centre along the torso's forward axis: the head may be turned
  // anywhere (after whatever the tracker holds), the shoulders face the workspace.
  const double* c = sim.data->site_xpos + 3 * sim.head_center_site_id;
  const double* R = sim.data->xmat + 9 * devices::require_id(sim, mjOBJ_BODY, "torso");
  for (int tries = 0; tries < 200; ++tries) {
    std::array<double, 6> q{};
    for (std::size_t j = 0; j < 6; ++j) {
      const auto r = devices::joint_range(sim, devices::kTorqueJoints[j]);
      const double mid = 0.5 * (r[0] + r[1]), half = 0.5 * (r[1] - r[0]);
      q[j] = j < 4 ? rng_.uniform(mid - 0.7 * half, mid + 0.7 * half) : mid;  // the wrist at its middle
    }
    world = devices::palm_at(world_->trainer(), sim, q);
    double local[3] = {0, 0, 0};  // from head_center, in the torso's frame (x forward)
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) local[k] += R[3 * r + k] * (world[r] - c[r]);
    const double n = std::sqrt(local[0] * local[0] + local[1] * local[1] + local[2] * local[2]);
    if (local[0] >= 0.15 && local[0] >= n * std::cos(50.0 * M_PI / 180.0)) return true;
  }
  return false;
}

double SimEffector::present_at(const std::string& object, const scenario::Place& place, double from, double duration_s,
                               double now) {
  if (!place.in_reach()) {
    auto lock = world_->lock();
    try {
      validate_place(place, "present_at");  // a fixed place out of the arm's reach is refused
      const double t0 = sim_start(std::max(from, now));
      devices::present_object(world_->trainer(), world_->sim(), object, t0, place.pan(), place.tilt(),
                              place.distance_m(), p_.move_s, duration_s);
      return t0 + p_.move_s + world_->robot_t0();
    } catch (const InputError&) {
      ++refused_;
      return std::nan("");
    }
  }
  auto lock = world_->lock();
  try {
    std::array<double, 3> at{};
    COG_REQUIRE(random_place(at), "no place in reach ahead of the shoulders");
    const double t0 = sim_start(std::max(from, now));
    devices::present_object_at(world_->trainer(), world_->sim(), object, t0, at, p_.move_s, duration_s);
    return t0 + p_.move_s + world_->robot_t0();
  } catch (const InputError&) {
    ++refused_;
    return std::nan("");
  }
}

double SimEffector::hand_distance(const std::string& object) {
  auto lock = world_->lock();
  return devices::palm_distance(world_->sim(), object);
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
