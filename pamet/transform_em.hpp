#pragma once
// The transform modeller's maths (thesis §6.4): learns y = f(x) without labels from
// pairs of which only a share are "both parameters are views of one process" (T, the
// eyes on the hand) and the rest background (F, the tracker on something else):
//   p(y | x) = π·N(y; f(x), diag σ²) + (1 − π)·b,   b = 1 / volume of the background box,
// the box the samples' y range widened by a margin (a broad density over the y range).
// EM: E-step γ_i = P(T | x_i, y_i); M-step f ← weighted fit (γ), σ² ← Σγ r² / Σγ,
// π ← mean γ. Annealing makes it converge where the thesis' did not: left alone, a broad
// tracking Gaussian swallows the background (σ of a third of the image explains junk
// about as well as the box does, and π → 1). So the E-steps of a bootstrap use σ no larger
// than a ceiling that starts at a share of the box and shrinks each iteration to an end
// share: samples far from f are background from the start, f is refitted to the ones near
// it and, as the ceiling closes, locks on to the samples that share one function. Of
// several such annealed restarts the one of highest likelihood goes on: f is fitted afresh
// on its responsibilities (a warm start dragged through the junk can sit in a nearby local
// optimum), the ceiling is lifted and EM runs to convergence.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pamet/approximator.hpp"
#include "pamet/samples.hpp"

namespace cog::pamet {

/// Constants of the transform EM.
struct TransformEmParams {
  int max_iterations = 80;        // EM iterations per run, ≥ 1
  double tolerance = 1e-5;        // converged: mean log-likelihood change < this (nats/sample), annealing over,
  int patience = 8;               // or no gain of more than tolerance on its best for this many iterations
                                  // (a memory model's leave-one-out E-steps can cycle), ≥ 1
  double anneal_start = 0.15;     // σ ceiling at the first E-step, share of the box width per axis; 0: none
  double anneal_end = 0.01;       // the last ceiling (share of the box width), in (0, anneal_start]
  double anneal_factor = 0.85;    // the ceiling's factor per iteration, in (0, 1)
  double noise_floor = 1e-6;      // least σ per axis, share of the box width, > 0
  double box_margin = 0.05;       // background box = y range widened by this share each side, ≥ 0
  double min_share = 1e-3;        // π is kept in [min_share, 1 − 1e-9], min_share in (0, 0.5)
  int restarts = 6;               // annealed runs from different starts (the first from equal weights), ≥ 1
  std::size_t bootstrap_samples = 1500;  // restarts run on this many evenly spread samples, the best
                                         // then goes on (no annealing) on all; 0: all samples
  std::uint64_t seed = 1;         // the restarts' generator
  // The modeller's "good enough" to spawn a transformer, judged on samples held out of the fit:
  double good_share = 0.05;       // π ≥ this
  double good_samples = 20;       // Σγ over the held-out samples ≥ this
  double good_share_ratio = 0.5;  // and their mean γ ≥ this × π (an f fitted to junk explains less of new data)
  double good_noise = 0.06;       // σ ≤ this share of the box width, each axis
  double good_gain = 0.1;         // held-out mean log-likelihood above the background alone ≥ this (nats/sample)
};
/// Throws cog::InputError unless usable.
void validate(const TransformEmParams& p);

/// A transform model and where its EM stands.
struct TransformEmState {
  Approximator f;                  // y ≈ f(x) when tracking
  double share = 0.5;              // π = P(T)
  std::vector<double> noise_var;   // σ² per output axis (units of y²)
  std::vector<double> box_lo, box_hi;  // the background box (units of y)
  double anneal_sd = 0;            // σ ceiling of the next E-step (share of the box width); 0: none
  int iterations = 0;              // EM iterations so far
  bool converged = false;
  double log_lik = 0;              // mean log p(y|x) per sample at the last E-step (nats)
  bool lik_annealed = true;        // whether that E-step used the σ ceiling
  double best_log_lik = -1e300;    // the best un-annealed log_lik so far
  int stalled = 0;                 // un-annealed iterations since log_lik last beat it by > tolerance
  double gain = 0;                 // log_lik minus the background alone's (nats/sample)
};
/// Throws InputError unless consistent (a fitted f, matching sizes, π in (0, 1), σ² > 0, a box).
void validate(const TransformEmState& s);

/// The background density b = 1/∏(hi − lo) (1/units of y^dy).
double background_density(const TransformEmState& s);
/// P(T | x, y), the classifier output: "x and y now track one process".
double tracking_probability(const TransformEmState& s, const std::vector<double>& x, const std::vector<double>& y);
/// γ_i for each sample under the model as it is (no annealing).
std::vector<double> responsibilities(const TransformEmState& s, const SampleSet& samples);

/// A run's start: the box from the samples, f fitted with weights w0 (one per sample),
/// σ² from its residuals, π = ½, annealing at its start. `f` is an unfitted prototype.
TransformEmState start_em(const TransformEmParams& p, Approximator f, const SampleSet& samples,
                          const std::vector<double>& w0);
/// One EM iteration (E-step under the current σ ceiling, M-step, ceiling shrinks); returns the
/// γ_i it used. The refinement step for a model that exists (§6.4); a bootstrap is run_em.
/// Bad input throws InputError and leaves s unchanged.
std::vector<double> em_step(const TransformEmParams& p, TransformEmState& s, const SampleSet& samples);
/// Bootstraps a model from unlabelled samples: params.restarts annealed runs on at most
/// bootstrap_samples of them; the one of highest likelihood is refitted afresh on its
/// responsibilities and goes on to convergence, then over all samples. `f` is an unfitted
/// prototype.
TransformEmState run_em(const TransformEmParams& p, const Approximator& f, const SampleSet& samples);
/// Mean log-likelihood of samples under the model minus the background alone's (nats per
/// sample): how much better than "unrelated" the model explains them.
double log_lik_gain(const TransformEmState& s, const SampleSet& samples);
/// The modeller's criterion to spawn a transformer (see the params), on samples the EM did
/// not see: a flexible f can fit part of pure junk, and only held-out data tells.
bool good_enough(const TransformEmParams& p, const TransformEmState& s, const SampleSet& held_out);

}  // namespace cog::pamet
