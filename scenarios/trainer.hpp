#pragma once
// The scenario trainer: plays a phase's rules against the robot (touch, guiding hand,
// objects shown) and logs what it did and what the arm did, for the measurements.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/rng.hpp"
#include "pamet/modules/registry.hpp"
#include "scenarios/scenario.pb.h"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {

/// Whether joint j counts in posture p (it lists no axes, or lists j).
bool axis_counted(const scenario::Posture& p, int j);
/// Whether joints q of posture p's group are near it.
bool near_posture(const scenario::Posture& p, const std::vector<double>& q);
/// The posture's target moved a fraction f of the way to `end` (shaping).
/// Whether a Touch is a squeeze (its kind empty or "squeeze") rather than a tap.
bool is_squeeze(const scenario::Touch& tc);
/// How long a Touch lasts (s): its duration_s, else 0.5 for a squeeze and 1 for a tap.
double touch_duration(const scenario::Touch& tc);
scenario::Posture lerp_posture(const scenario::Posture& a, const scenario::Posture& b, double f);

/// What the trainer senses each 50 Hz step, and what it does.
struct TrainerInput {
  double t = 0;
  std::vector<double> arm, hand;  // joint angles (rad), empty until the body has spoken
};
struct TrainerOutput {
  std::vector<double> tactile = std::vector<double>(6, 0.0);  // stand-in: six tactile channels (>= 0)
  std::vector<double> visual;                                 // stand-in: feature vector of what is in view
  std::vector<double> guide_target;                           // stand-in: 8 joint targets (rad) while guiding
  std::vector<double> guide_weight;                           // 8 weights: 1 guided, 0 free
  double mover_rate_scale = -1;                               // in [0, 1]: sent to the movers; < 0: nothing
};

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

/// What the trainer's hands do on a body that senses for itself (the MuJoCo Cog): the
/// scenario trainer decides, an effector acts. Without one the trainer emits stand-in
/// senses (tactile levels, feature vectors) and a guiding-hand target instead.
class TrainerEffector {
 public:
  virtual ~TrainerEffector() = default;
  /// Touches tactile channels (0..5) at level (0..1] from robot time now for duration_s;
  /// false (nothing done) when the hands are busy.
  virtual bool touch(const std::vector<std::size_t>& channels, double level, double duration_s, double now) = 0;
  /// Shows object from robot time `from` (>= now) for duration_s; returns the robot time
  /// it is in view, or NaN when refused (another presentation running).
  virtual double present(const std::string& object, double from, double duration_s, double now) = 0;
  /// Takes the arm's joints to `target` (6, rad) over move_s and holds hold_s; false when
  /// refused.
  virtual bool guide(const std::vector<double>& target, double move_s, double hold_s, double now) = 0;
  /// present() with the toy held at `place` (scenario.proto's Place); a body without
  /// places (the default) shows it as present() does.
  virtual double present_at(const std::string& object, const scenario::Place& place, double from, double duration_s,
                            double now) {
    (void)place;
    return present(object, from, duration_s, now);
  }
  /// The right palm's centre to the toy's centre now (m, ground truth); NaN where the
  /// body cannot say (the default).
  virtual double hand_distance(const std::string& object) {
    (void)object;
    return std::nan("");
  }
};

/// Plays a phase's rules. It reads which actors exist and which are active from `reg` (the
/// registry its module keeps from sok space and the actors' AOUT.active streams).
class ScenarioTrainer {
 public:
  ScenarioTrainer(std::uint64_t seed, std::shared_ptr<const ModelRegistry> reg) : rng_(seed), reg_(std::move(reg)) {}
  /// Starts phase `index` at robot time t.
  void begin_phase(int index, const scenario::Phase& p, double t, double duration_s);
  /// One 50 Hz step.
  TrainerOutput step(const TrainerInput& in);
  /// Acts through e from now on (nullptr: the stand-in senses).
  void set_effector(std::shared_ptr<TrainerEffector> e) { effector_ = std::move(e); }

  std::vector<TrainerEvent> events;
  std::vector<TrainerSample> samples;  // 10 Hz log
  /// Per actor: its first goal (full state) and group, for GoalShift.
  struct Goal { std::string group; std::vector<double> first, last; double last_t = 0; std::uint64_t version = 0; };
  std::map<std::string, Goal> goals;
  /// Per showing held at a Place: the right palm's distance from the toy (m) at 10 Hz
  /// while it was in view, as the effector measured it (ground truth; none on the stand-in).
  struct ReachLog { std::string object; int phase = 0; double from = 0, until = 0;
                    std::vector<std::pair<double, double>> distance; };
  std::vector<ReachLog> reaches;

 private:
  struct Touching { std::vector<std::size_t> channels; double level, until; };
  bool touch(const scenario::Touch& t, bool reward, double now);
  void present(const scenario::PresentObject& p, double from, double now);
  /// Whether object came into view in (t − window_s, t] (window_s <= 0: 5 s).
  bool shown_within(const std::string& object, double t, double window_s) const;
  Rng rng_;
  std::shared_ptr<const ModelRegistry> reg_;
  scenario::Phase phase_;
  int index_ = -1;
  double start_ = 0, duration_ = 1;
  std::vector<Touching> touching_;
  struct Showing { std::string object; double from, until; bool logged; int reach = -1; double next_sample = 0; };
  std::vector<Showing> showing_;
  std::vector<double> next_periodic_;  // per rule
  double cooldown_until_ = 0;
  std::vector<scenario::Posture> guide_target_;  // per rule: the current cycle's posture
  std::vector<double> near_since_;  // per rule: when the group entered the rule's posture (NaN: not near)
  bool acting_prev_ = false;
  double last_acting_t_ = -1e9;
  // guide state per rule: cycle start
  std::vector<double> guide_next_;
  std::vector<bool> guide_sent_;  // per rule: the effector has the current cycle
  std::vector<bool> guide_ok_;    // per rule: the effector took the current cycle's guidance
  std::vector<bool> guide_squeezed_;  // per rule: the current cycle's squeeze is given
  std::shared_ptr<TrainerEffector> effector_;
  double next_log_ = 0;
  std::map<std::string, bool> actor_active_;
};

}  // namespace cog::pamet
