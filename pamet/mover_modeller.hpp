#pragma once
// Mover modeller (thesis §6.1, §7.1): a linear model ṡ = m·A of a state's velocity as a
// function of one mover's activation, fitted per axis by regression through the origin
// on episodes of mover activity.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cog::pamet {

/// One episode of mover activity sampled at a fixed rate: state rows and activations.
struct MoverEpisode {
  std::vector<std::vector<double>> state;  // state[i] = s at sample i (state units)
  std::vector<double> activation;          // A at sample i (dimensionless)
};

/// A learned mover model: velocity of the claimed axes per unit activation.
struct MoverModel {
  std::string mover;              // mover id (e.g. "E+")
  std::string state;              // state parameter name (e.g. "STATE.right_arm")
  std::vector<double> m;          // per axis: state velocity per unit A (state units/s); 0 off-mask
  std::vector<double> r2;         // per axis: R² of the fit (dimensionless, [0, 1])
  std::vector<bool> axes;         // claimed axes (the mask)
};
/// Throws cog::InputError unless the model is consistent (sizes, finite, r2 in [0,1], ≥1 axis).
void validate(const MoverModel& m);

/// Constants of the mover modeller.
struct MoverModellerParams {
  double dt = 0.02;              // sample period (s); 50 Hz
  std::size_t smooth_half = 5;   // half-width of the centred low-pass (samples)
  std::size_t drop_tail = 5;     // extra samples dropped at each end after filtering
  /// Saturation margin (fraction of an axis' observed range in the batch): an axis' pairs
  /// whose state lies this close to the batch's minimum or maximum of that axis are left
  /// out of its regression — a joint on its stop has velocity 0 whatever the mover asks
  /// (thesis §7.1, "Problems", effect 1, and its proposed mitigation; the bounds are
  /// observed, so no knowledge of the motor system is needed). 0 keeps every pair.
  double saturation_margin = 0.02;
  double r2_threshold = 0.4;     // R²_thr: an axis needs R² above this (§7.1)
  double r2_relative = 0.2;      // and above this fraction of R²_max (§7.1)
  std::size_t min_pairs = 100;   // fewer (v, A) pairs than this: no analysis
  double batch_s = 200.0;        // active-mover time to collect before analysing (s)
  int max_batches = 5;           // batches without a model before the modeller gives up (§5.1)
};
/// Throws cog::InputError unless the params are usable.
void validate(const MoverModellerParams& p);

/// Per-axis regression results over a batch: pairs used, m_k, R²_k.
struct MoverRegression {
  std::size_t pairs = 0;
  std::vector<double> m;
  std::vector<double> r2;
};

/// Preprocesses episodes (low-pass, difference, drop tails) into (velocity row, A) pairs
/// appended to v_rows / a; when s_rows is given, the raw state row at each velocity sample
/// is appended to it. Short episodes contribute nothing. Throws on ragged/NaN data.
void episode_pairs(const MoverModellerParams& p, const MoverEpisode& e,
                   std::vector<std::vector<double>>& v_rows, std::vector<double>& a,
                   std::vector<std::vector<double>>* s_rows = nullptr);

/// Regression m_k = Σ v_k,i A_i / Σ A_i², R_k² = (Σ v_k,i A_i)² / (Σ v_k,i² · Σ A_i²)
/// over the preprocessed pairs of all episodes whose axis-k state is not saturated
/// (`saturation_margin`); R² = 0 where a sum is 0. `pairs` counts all pairs.
MoverRegression regress_mover(const MoverModellerParams& p, const std::vector<MoverEpisode>& episodes);

/// Full analysis: a model when some axis has R² > r2_threshold; claims axes with
/// R² > r2_threshold and R² > r2_relative·R²_max; m is zeroed off the mask.
/// nullopt when no axis qualifies or there are fewer than min_pairs pairs.
std::optional<MoverModel> analyse_mover(const MoverModellerParams& p, const std::vector<MoverEpisode>& episodes,
                                        const std::string& mover, const std::string& state);

/// Accumulating state of one mover modeller (one mover × one state parameter).
struct MoverModellerState {
  std::vector<MoverEpisode> episodes;
  std::vector<double> current_a;                  // episode being recorded
  std::vector<std::vector<double>> current_s;
  double collected_s = 0;                         // active time in finished episodes (s)
  std::size_t state_dim = 0;                      // fixed by the first sample
  int batches_tried = 0;                          // analysed batches that gave no model
};

/// Records one sample: `a` is the mover's activation (nullopt: mover silent, which closes
/// the current episode), `s` the state. Returns true when collected_s >= batch_s (ready).
/// Throws InputError (state unchanged) on NaN or a dimension change.
bool record_mover_sample(const MoverModellerParams& p, MoverModellerState& st, std::optional<double> a,
                         const std::vector<double>& s);

/// Outcome of analysing the collected batch.
struct MoverBatchResult {
  std::optional<MoverModel> model;  // register this model
  bool give_up = false;             // max_batches analysed without a model: exit gracefully
};
/// Analyses the finished episodes, then clears them (the episode being recorded is kept).
/// A batch without a model counts toward max_batches.
MoverBatchResult analyse_mover_batch(const MoverModellerParams& p, MoverModellerState& st, const std::string& mover,
                                     const std::string& state);

}  // namespace cog::pamet
