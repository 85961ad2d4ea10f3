#pragma once
// Action models and the action modeller (thesis §5.3.3, §6.2): which values of a
// controllable state are rewarded. Samples in a fixed window before each reward event
// are "T", the rest "F"; the per-axis CDF-area test picks the relevant axes; T and F
// are modelled as diagonal Gaussians over those axes. Similar models are merged.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pamet/reward.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

/// The two implemented kinds of action (§5.3.3).
enum class ActionKind : std::uint8_t {
  kPositionConstant = 0,   // drive s to a constant goal
  kPositionParameter = 1,  // drive s_c so that s_c − s_g equals a constant offset
};

/// A learned action model. Gaussians are over the claimed axes only, in axis order.
struct ActionModel {
  ActionKind kind = ActionKind::kPositionConstant;
  std::string state;            // controllable state parameter (s, or s_c)
  std::string goal_state;       // position-parameter only: the goal parameter s_g
  std::vector<bool> axes;       // claimed axes over the full state dimension
  std::vector<double> area;     // CDF area per full axis (dimensionless)
  DiagGaussian rewarded;        // p(s|T) (or p(e|T)), claimed axes only
  DiagGaussian unrewarded;      // p(s|F) (or p(e|F)), claimed axes only
  std::uint32_t merges = 0;     // how many later models were blended in
};
/// Throws cog::InputError unless the model is consistent.
void validate(const ActionModel& m);
/// Indices of the claimed axes.
std::vector<std::size_t> claimed_axes(const std::vector<bool>& axes);

/// Constants of an action modeller.
struct ActionModellerParams {
  RewardParams reward;              // reward conditioning (its dt is the sample period)
  double window_s = 1.0;            // T window before each reward event (s) (§7.2)
  double area_threshold = 0.1;      // per-axis CDF-area test threshold (§6.2)
  std::size_t min_t_samples = 25;   // fewer T samples: no model
  double var_floor = 1e-6;          // variance floor (state units²)
  double merge_sigma = 1.5;         // similar when means are within this many σ (§6.2)
  double batch_s = 120.0;           // analysis batch length (s): "two minute intervals"
  // The chance test (ours, not the thesis'): a model is made only when the mean area of the
  // axes it claims beats the same mean for as many windows at random times (chance_areas)
  // by chance_z standard deviations. A state the reward does not depend on (the arm while the
  // hand is squeezed, the resting hand while the arm is guided) passes the bare 0.1 area
  // test with a few events. So that a few events can beat chance, a batch closes only once
  // it holds min_events reward events, or once it spans max_batch_s.
  std::size_t min_events = 4;       // reward events a batch waits for (0: close at batch_s)
  double max_batch_s = 600.0;       // a batch closes at this span whatever it holds (s, >= batch_s)
  std::size_t chance_draws = 32;    // random placements of the windows (0: no chance test)
  double chance_z = 3.0;            // standard deviations above the chance areas' mean
  // A refinement of a model already made needs less: refine_z standard deviations above
  // the chance mean (shaping stretches a posture, so its windows spread). 0: any model
  // that did not fall below the mean may refine. The learner sets 1 for the hand: the
  // resting hand at an arm lesson's squeezes refined its pointing toward rest in a life.
  double refine_z = 0.0;
  double chance_sd_floor = 0.02;    // least standard deviation of the chance areas (area units)
};
/// Throws cog::InputError unless the params are usable.
void validate(const ActionModellerParams& p);

/// Everything an analysis of one batch found (for diagnostics and figures).
struct ActionAnalysis {
  std::vector<std::size_t> events;  // reward event sample indices
  std::vector<bool> rewarded;       // per sample: inside a window before an event
  AxisRelevance relevance;          // empty when there were no T or no F samples
  bool by_chance = false;           // the chance test failed: the model may refine one
                                    // already made (within merge_sigma), never make a new one
  bool below_refine = false;        // not even refine_z above chance: it refines nothing either
  double claimed_area = 0;          // mean area over the axes the area test claimed
  double chance_mean = 0;           // that mean for random windows (0: no chance test)
  double chance_sd = 0;             // its standard deviation over the draws
  std::optional<ActionModel> model; // the new model, if any axis is relevant
};

/// Analyses one batch of (s, R) samples for a position-constant model on `state`.
/// s rows and r must have equal length; throws InputError on ragged/NaN input.
ActionAnalysis analyse_position_constant(const ActionModellerParams& p, const std::vector<std::vector<double>>& s,
                                         const std::vector<double>& r, const std::string& state);
/// Analyses (s_c, s_g, R) for a position-parameter model on e = s_c − s_g.
ActionAnalysis analyse_position_parameter(const ActionModellerParams& p, const std::vector<std::vector<double>>& sc,
                                          const std::vector<std::vector<double>>& sg, const std::vector<double>& r,
                                          const std::string& state, const std::string& goal_state);

/// Per-axis areas (CDF area, dimensionless) of `draws` chance placements of as many windows
/// of w samples as there are reward events (n_events), each at an independent random time,
/// their samples outside the rewarded ones against the other samples outside them; row d is
/// draw d. Independent times, not the events' pattern shifted: a trainer who guides every
/// 12 s would bring a shifted pattern back onto the posture. Deterministic (a fixed seed).
/// Draws with fewer than min_t such samples are left out.
std::vector<std::vector<double>> chance_areas(const std::vector<std::vector<double>>& s,
                                              const std::vector<bool>& rewarded, std::size_t n_events,
                                              std::size_t w, std::size_t draws, std::size_t min_t);

/// Distance between two models' rewarded means in units of the averaged σ
/// (sqrt(Σ Δμ²/((σ_a²+σ_b²)/2))) over the axes both claim; +inf when kind or states
/// differ or they claim no axis in common (see merge_models.hpp).
double model_distance(const ActionModel& a, const ActionModel& b);
/// Blends b into a: averages the CDF areas and, on the axes both claim, the means and
/// variances of both Gaussians; an axis only one claims stays (with its values) when the
/// averaged area exceeds area_threshold. merges += 1. Throws InputError unless comparable.
void merge_into(ActionModel& a, const ActionModel& b, double area_threshold = 0.1);

/// What happened to a new model offered to a modeller.
struct MergeDecision {
  bool merged = false;     // true: refined an existing model (tell its actor); false: new
  std::size_t index = 0;   // index of the refined or registered model in the modeller's list
  std::uint32_t id = 0;    // that model's id (stable for the modeller's life)
};

/// The models one action modeller manages, with stable ids.
struct ActionModellerState {
  std::vector<ActionModel> models;
  std::vector<std::uint32_t> ids;
  std::uint32_t next_id = 1;
};
/// Whether m would merge into one of the modeller's models (within merge_sigma).
bool would_merge(const ActionModellerParams& p, const ActionModellerState& st, const ActionModel& m);
/// Offers a new model: merged into the closest existing model within merge_sigma,
/// otherwise registered as new (spawn an actor). Validates m first (state unchanged on error).
MergeDecision incorporate(const ActionModellerParams& p, ActionModellerState& st, const ActionModel& m);

/// One batch of (s, R) samples being collected (the modeller analyses and clears it).
struct ActionBatch {
  std::vector<std::vector<double>> s;  // state (or s_c) rows
  std::vector<std::vector<double>> g;  // goal rows s_g (position-parameter only)
  std::vector<double> r;               // raw reward R
};
/// Appends one sample (g empty for position-constant). Returns true when the batch is to be
/// analysed: it spans batch_s seconds and holds min_events reward events (counted once a
/// second), or it spans max_batch_s. Throws InputError (batch unchanged) on NaN or a dimension change.
bool record_action_sample(const ActionModellerParams& p, ActionBatch& b, const std::vector<double>& s,
                          const std::vector<double>& g, double r);

/// The goal of a model for the actor: a full-dimension vector with the T mean on the
/// claimed axes (position-constant: the goal; position-parameter: the offset e to add to
/// s_g) and 0 elsewhere.
std::vector<double> goal_offset(const ActionModel& m);

}  // namespace cog::pamet
