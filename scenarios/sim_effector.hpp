#pragma once
// The trainer's hands in the simulated room: what a scenario trainer decides to do, done
// to the MuJoCo Cog through devices::Trainer (the node's SimWorld, under its lock).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "common/rng.hpp"
#include "devices/modules/sim_world.hpp"
#include "scenarios/trainer.hpp"

namespace cog::pamet {

/// The trainer's hands in the simulated room (devices::Trainer): a tap presses one pad
/// channel with the trainer's finger, a squeeze two at once with its finger and thumb
/// (the last two channels named), a presentation carries the toy in front of the eyes,
/// a guide grabs the right arm.
/// Robot time t is sim time t − world.robot_t0(). Refusals (the finger or the gripping
/// hand busy, a posture out of range) return false/NaN and are counted.
class SimEffector final : public TrainerEffector {
 public:
  struct Params {
    double squeeze_force_n = 10.0;  ///< force of a touch at level 1, per finger (N)
    double tap_s = 0.1;             ///< a tap (one channel) lasts at most this (s): touch normalises each pad to
                                    ///< 1, so only its brevity keeps a cue tap from feeling like the squeeze
    double move_s = 0.4;            ///< a toy's carry time into view (s)
    double pan = 0.0, tilt = 0.1;   ///< where toys are shown, relative to the head (rad)
    double distance_m = 0.15;       ///< how far in front of the head (m; perception's features experiment's:
                                    ///< at 0.3 m the 7 cm ball covers a fifth of eye/features' window)
    std::uint64_t seed = 1;         ///< the random places in reach
  };
  SimEffector(std::shared_ptr<devices::SimWorld> world, Params p);
  bool touch(const std::vector<std::size_t>& channels, double level, double duration_s, double now) override;
  double present(const std::string& object, double from, double duration_s, double now) override;
  bool guide(const std::vector<double>& target, double move_s, double hold_s, double now) override;
  /// Place.in_reach: a new random place in the right arm's reach (scenario.proto's Place);
  /// a fixed place relative to the head as present() takes it.
  double present_at(const std::string& object, const scenario::Place& place, double from, double duration_s,
                    double now) override;
  double hand_distance(const std::string& object) override;
  /// Actions the sim's trainer refused so far.
  std::size_t refused() const { return refused_; }

 private:
  double sim_start(double robot_t) const;  // a sim time not in the sim's past
  bool random_place(std::array<double, 3>& world);  // a place in reach ahead of the shoulders (under the lock)
  Rng rng_;
  std::shared_ptr<devices::SimWorld> world_;
  Params p_;
  std::size_t refused_ = 0;
};

}  // namespace cog::pamet
