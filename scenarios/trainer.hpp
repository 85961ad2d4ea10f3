#pragma once
// The scenario trainer: plays a phase's rules against the robot (touch, guiding hand,
// objects shown) and logs what it did and what the arm did, for the measurements.
#include <memory>
#include <string>
#include <vector>

#include "common/rng.hpp"
#include "pamet/modules/kinds.hpp"
#include "pamet/modules/services.hpp"
#include "scenarios/scenario.pb.h"

namespace cog::pamet {

/// Stand-in visual features (redness, greenness, elongation, size) of a named object;
/// throws cog::InputError for an unknown one ("none" = nothing in view).
std::vector<double> object_features(const std::string& object);
/// Whether joints q of posture p's group are near it.
bool near_posture(const scenario::Posture& p, const std::vector<double>& q);
/// The posture's target moved a fraction f of the way to `end` (shaping).
scenario::Posture lerp_posture(const scenario::Posture& a, const scenario::Posture& b, double f);

struct TrainerEvent {
  double t = 0;
  std::string kind;  // "reward", "tap", "touch", "present:<object>", "guide"
  int phase = 0;
};
struct TrainerSample {
  double t = 0;
  std::vector<double> arm, hand;
  bool acting = false;
  int phase = 0;
};

class ScenarioTrainer : public TrainerHook {
 public:
  ScenarioTrainer(std::uint64_t seed, std::shared_ptr<ModelRegistry> reg) : rng_(seed), reg_(std::move(reg)) {}
  /// Starts phase `index` at robot time t.
  void begin_phase(int index, const scenario::Phase& p, double t, double duration_s);
  TrainerOutput step(const TrainerInput& in) override;
  std::size_t visual_dim() const override { return 4; }

  std::vector<TrainerEvent> events;
  std::vector<TrainerSample> samples;  // 10 Hz log
  /// Per actor: its first goal (full state) and group, for GoalShift.
  struct Goal { std::string group; std::vector<double> first, last; double last_t = 0; std::uint64_t version = 0; };
  std::map<std::string, Goal> goals;

 private:
  struct Touching { std::vector<std::size_t> channels; double level, until; };
  void touch(const scenario::Touch& t, bool reward, double now);
  void present(const std::string& object, double from, double duration);
  Rng rng_;
  std::shared_ptr<ModelRegistry> reg_;
  scenario::Phase phase_;
  int index_ = -1;
  double start_ = 0, duration_ = 1;
  std::vector<Touching> touching_;
  struct Showing { std::string object; double from, until; bool logged; };
  std::vector<Showing> showing_;
  std::vector<double> next_periodic_;  // per rule
  double cooldown_until_ = 0;
  bool acting_prev_ = false;
  double last_acting_t_ = -1e9;
  // guide state per rule: cycle start
  std::vector<double> guide_next_;
  double next_log_ = 0;
  std::map<std::string, bool> actor_active_;
};

}  // namespace cog::pamet
