#pragma once
// Position-trigger models, the trigger modeller and the trigger (thesis §5.3.4, §6.3,
// §7.2-7.3). The modeller finds state samples that occur with both an actor's action and
// a reward (stimulus "T") versus the rest (background "F"), picks the relevant axes by
// the per-axis CDF-area test, searches the action-window lag, and models both classes as
// diagonal Gaussians. The trigger fires while log[p(s|T)P(T) / p(s|F)P(F)] > λ.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pamet/action_model.hpp"
#include "pamet/reward.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

/// How stimulus windows are placed (§6.3 action-onset basis; §7.3 reward-coincident).
enum class TriggerBasis : std::uint8_t {
  kActionOnset = 0,       // window at a lag after each rewarded action's onset
  kRewardCoincident = 1,  // window at a lag around each reward associated with an action
};

/// A learned position-trigger model. Gaussians cover the claimed axes only.
struct TriggerModel {
  TriggerBasis basis = TriggerBasis::kActionOnset;
  std::string stimulus;       // stimulus state parameter name
  std::string actor;          // the actor it activates
  std::vector<bool> axes;     // claimed axes over the full stimulus dimension
  std::vector<double> area;   // CDF area per full axis at the chosen lag
  DiagGaussian stimulus_g;    // p(s|T)
  DiagGaussian background_g;  // p(s|F)
  double p_t = 0.5;           // prior P(T) = |S_T|/N, in (0, 1)
  double lag_s = 0;           // chosen window lag (s)
  std::uint32_t merges = 0;   // later models blended in
};
/// Throws cog::InputError unless the model is consistent.
void validate(const TriggerModel& m);

/// Constants of a trigger modeller.
struct TriggerModellerParams {
  RewardParams reward;                 // reward conditioning (its dt is the sample period)
  TriggerBasis basis = TriggerBasis::kActionOnset;
  std::size_t smooth_half = 2;         // low-pass of s (samples)
  double window_s = 1.0;               // action window length τ_a (s) (§6.3: one second)
  double lag_min_s = 0.0;              // lag search range for τ_a0 (s), step window_s/2
  double lag_max_s = 3.0;
  double assoc_offset_s = 0.0;         // reward association window (τ_r0, τ_r) (s): (0, 2)
  double assoc_length_s = 2.0;
  double area_threshold = 0.1;         // per-axis CDF-area threshold
  std::size_t min_t_samples = 10;      // fewer stimulus samples: no model
  double var_floor = 1e-6;             // variance floor (stimulus units²)
  double min_separation = 1.0;         // a claimed axis' stimulus mean is at least this many
                                       // background σ from the background's (ours: a few
                                       // windows of noise passed the area test, in a life
                                       // the toys' phases ended on noise triggers)
  double merge_sigma = 1.5;            // refine when means are within this many σ
  double batch_s = 200.0;              // batch length (s); Fig. 7-14's session is ~200 s
};
/// Defaults for a basis: action onset searches lags 0..3 s; reward-coincident −2..0.5 s.
TriggerModellerParams default_trigger_params(TriggerBasis basis);
/// Throws cog::InputError unless the params are usable.
void validate(const TriggerModellerParams& p);

/// One action interval in sample indices: [onset, end) .
struct ActionInterval {
  std::size_t onset = 0, end = 0;
};
/// The intervals during which `active` is true.
std::vector<ActionInterval> action_intervals(const std::vector<bool>& active);

/// Diagnostics of one trigger analysis.
struct TriggerAnalysis {
  std::vector<std::size_t> events;        // reward event sample indices
  std::vector<ActionInterval> actions;    // action intervals
  std::vector<int> reward_action;         // per event: associated action index, −1 spurious
  std::size_t rewarded_actions = 0;
  double t_avg_s = 0;                     // mean onset-to-reward delay of rewarded actions (s)
  std::vector<double> lag_scores;         // per lag tried: Σ above-threshold areas
  std::vector<bool> stimulus;             // per sample at the chosen lag: in S_R ∩ S_A
  std::optional<TriggerModel> model;
};

/// The stimulus mask S_R ∩ S_A for one lag (s), given events, intervals, the association.
std::vector<bool> stimulus_mask(const TriggerModellerParams& p, std::size_t n, const std::vector<std::size_t>& events,
                                const std::vector<ActionInterval>& actions, const std::vector<int>& reward_action,
                                double t_avg_s, double lag_s);

/// Analyses one batch of (s, A, R): s rows, A active flags, R raw reward, equal lengths.
/// Throws InputError on ragged/NaN input.
TriggerAnalysis analyse_trigger(const TriggerModellerParams& p, const std::vector<std::vector<double>>& s,
                                const std::vector<bool>& active, const std::vector<double>& r,
                                const std::string& stimulus, const std::string& actor);

/// One batch of (s, A, R) samples being collected.
struct TriggerBatch {
  std::vector<std::vector<double>> s;  // stimulus rows
  std::vector<bool> active;            // actor activation status
  std::vector<double> r;               // raw reward R
};
/// Appends one sample; true when the batch spans batch_s seconds. Throws InputError
/// (batch unchanged) on NaN or a dimension change.
bool record_trigger_sample(const TriggerModellerParams& p, TriggerBatch& b, const std::vector<double>& s, bool active,
                           double r);

/// Distance of stimulus means in units of σ from the mean of the variances; +inf when
/// basis, names or claimed axes differ (a trigger's own background covers its model's
/// axes, so refinements keep them; action models compare on shared axes instead).
double model_distance(const TriggerModel& a, const TriggerModel& b);
/// Blends b into a: averages means, variances, areas and priors; merges += 1.
void merge_into(TriggerModel& a, const TriggerModel& b);

/// The models one trigger modeller manages, with stable ids.
struct TriggerModellerState {
  std::vector<TriggerModel> models;
  std::vector<std::uint32_t> ids;
  std::uint32_t next_id = 1;
};
/// Offers a new model: refines the closest existing one within merge_sigma (notify its
/// trigger) or registers it (spawn a trigger). Validates first; state unchanged on error.
MergeDecision incorporate(const TriggerModellerParams& p, TriggerModellerState& st, const TriggerModel& m);

/// Constants of a trigger module.
struct TriggerParams {
  double lambda = 0.0;          // decision threshold on the log ratio
  double half_life_s = 300.0;   // background update half-life (s)
  double var_floor = 1e-6;      // background variance floor
  // Compare against a background at least as broad as the stimulus on every axis, so the
  // region where the trigger fires is bounded (Fig. 7-17's ellipsoid). Where p(s|T) is the
  // broader of the two, the thesis' raw ratio grows without bound in both tails of that
  // axis, and anything unusual enough fires: on Cog's vision, whatever the tracker roves
  // to (the floor, a purple cube, the trainer's hand). Off by default: a touch's background
  // is a spike at zero and its stimulus broad (the windows straddle the tap), and there
  // the unbounded tail is the stimulus (pointing's hit rate 1.0 → 0.05 bounded).
  bool bounded = false;
};
/// Throws cog::InputError unless usable.
void validate(const TriggerParams& p);

/// Changing state of a trigger: its own background distribution.
struct TriggerState {
  DiagGaussian background;
};
/// Seeds the background from the model.
TriggerState init_trigger(const TriggerModel& m);

/// The criterion for one stimulus sample (claimed axes only, in axis order).
struct TriggerEval {
  double log_ratio = 0;  // log[p(s|T)P(T) / p(s|F)P(F)]
  double p_t = 0;        // P(T|s) in [0, 1]
  bool fire = false;     // log_ratio > λ
};
/// The background a trigger compares against: bg, with each variance raised to at least
/// the stimulus Gaussian's when bounded (see TriggerParams::bounded). Sizes must match.
DiagGaussian effective_background(const TriggerModel& m, const DiagGaussian& bg, bool bounded);
/// log[p(x|T)P(T) / p(x|F)P(F)] for claimed-axis values x (in axis order) against bg.
double trigger_log_ratio(const TriggerModel& m, const DiagGaussian& bg, const std::vector<double>& x);

/// Evaluates the criterion for a full-dimension stimulus s using background bg.
TriggerEval evaluate_trigger(const TriggerParams& p, const TriggerModel& m, const DiagGaussian& bg,
                             const std::vector<double>& s);

/// One trigger step: evaluates s, then averages s into the background with weight
/// 1 − 2^(−dt/half_life). Send P(T|s) to the actor when fire. Throws InputError on bad input.
TriggerEval step_trigger(const TriggerParams& p, const TriggerModel& m, TriggerState& st, const std::vector<double>& s,
                         double dt);

}  // namespace cog::pamet
