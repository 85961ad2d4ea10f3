#pragma once
// A lesson as it is played: a scenario's phases one after another in robot time (each
// for its duration, or until its `until` holds), the trainer's rules within each, the
// model registry as sok space shows it over the lesson, and at the end the measurements
// and what was learned, as JSON. Pure (no CAF): the trainer module drives it
// (scenarios/trainer_module.hpp) with its 50 Hz steps and its readings of sok space.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pamet/modules/registry.hpp"
#include "scenarios/scenario.pb.h"
#include "scenarios/trainer.hpp"

namespace cog::pamet {

/// The transformers of a registry as a lesson's result lists them: pair, approximator,
/// π (the classifier's P(T)), σ per y axis, the EM's gain over the background (the fit),
/// version, the controller it drives; then modellers without a transformer.
nlohmann::json transformers_json(const ModelRegistry& reg);

class Lesson {
 public:
  /// `s` as taught on `body` (for_body is applied here); arm/hand name the body's state
  /// outports (for the measurements that compare with the registry's state refs).
  Lesson(const scenario::Scenario& s, const std::string& body, bool fast, std::uint64_t seed, std::string arm_port,
         std::string hand_port);
  /// The trainer acts through e (the simulated room) instead of emitting stand-in senses.
  void set_effector(std::shared_ptr<TrainerEffector> e) { trainer_.set_effector(std::move(e)); }

  /// One 50 Hz step at in.t: begins the first phase at the first step, moves on when a
  /// phase's time is up, then plays the trainer's rules. Nothing happens once done().
  TrainerOutput step(const TrainerInput& in);
  /// Folds a reading of sok space into the lesson's registry at robot time t; a phase
  /// whose `until` now holds ends here (counting only what came after the first reading).
  void observe(const ModelRegistry& now, double t);
  /// Actor `name`'s AOUT.active was heard at robot time t (an actor is active while heard
  /// within the last 30 ms).
  void heard(const std::string& name, double t) { heard_[name] = t; }

  bool started() const { return phase_ >= 0; }
  bool done() const { return done_; }
  int phase() const { return phase_; }
  /// Whether anything is shown to the robot from this phase on (a presentation in this
  /// phase or an earlier one): before that the cameras may stay closed.
  bool shows() const { return phase_ >= first_shown_; }
  const ModelRegistry& registry() const { return *reg_; }
  const scenario::Scenario& scenario() const { return s_; }
  /// {"phase", "phase_name", "phases", "done", "robot_time_s"}: where the lesson is.
  nlohmann::json progress(double t) const;
  /// The lesson's outcome once done (measurements, learned, actors, triggers, mover
  /// modellers, phases, trainer events, learning events, joint ranges and a ≤ 3000-point
  /// joint trace), at robot time t.
  nlohmann::json result(double t) const;

 private:
  void begin(int index, double t);
  scenario::Scenario s_;
  std::string body_;
  bool fast_;
  std::uint64_t seed_;
  std::string arm_port_, hand_port_;
  std::shared_ptr<ModelRegistry> reg_ = std::make_shared<ModelRegistry>();
  std::optional<ModelRegistry> before_;  // the first reading: what the robot had learned before this lesson
  ScenarioTrainer trainer_;
  std::map<std::string, double> heard_;
  int phase_ = -1;
  int first_shown_;
  double phase_start_ = 0;
  bool ended_early_ = false;
  bool done_ = false;
  std::vector<std::pair<double, double>> spans_;
  nlohmann::json phases_ = nlohmann::json::array();
};

}  // namespace cog::pamet
