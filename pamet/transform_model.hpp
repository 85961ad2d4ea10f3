#pragma once
// The generic transform model of thesis §6.4: a binary classifier over pairs (x, y) of
// two state parameters. Tracking: p(x, y|T) = g(y; f(x), σ²)·p(x|T); background:
// p(x, y|F) = p(x|F)·p(y|F) (independent diagonal Gaussians). f is a loose coordinate
// transform. Λ = p(x,y|T)P(T) / (p(x,y|T)P(T) + p(x,y|F)P(F)). Trained and refined by EM:
// responsibilities γ_i, then weighted updates of f, σ², the Gaussians and P(T).
#include <vector>

#include "pamet/stats.hpp"
#include "pamet/transform.hpp"

namespace cog::pamet {

/// A transform model between x (e.g. arm joint angles, rad) and y (e.g. gaze angles).
struct TransformModel {
  LooseTransform f;       // y ≈ f(x); f.joints = dim x, f.outputs = dim y
  double noise_var = 1;   // σ²: variance of y about f(x) when tracking (units of y²)
  DiagGaussian x_t;       // p(x|T)
  DiagGaussian x_f;       // p(x|F)
  DiagGaussian y_f;       // p(y|F)
  double p_t = 0.5;       // P(T), in (0, 1)
};
/// Throws cog::InputError unless the model is consistent.
void validate(const TransformModel& m);

/// Λ: probability that y is tracking x under the model (x, y full dimension, finite).
double tracking_probability(const TransformModel& m, const std::vector<double>& x, const std::vector<double>& y);

/// Constants of the EM transform modeller.
struct TransformEmParams {
  double learning_rate = 0.1;  // λ of the loose-transform update (per sample, weighted by γ)
  int f_epochs = 5;            // passes of weighted gradient steps on f per M-step
  double var_floor = 1e-6;     // floor for all variances
};
/// Throws cog::InputError unless usable.
void validate(const TransformEmParams& p);

/// A starting model for EM from unlabelled samples: every γ = ½; f fitted to all samples.
TransformModel initial_transform_model(const TransformEmParams& p, const std::vector<std::vector<double>>& xs,
                                       const std::vector<std::vector<double>>& ys);

/// One EM iteration over the samples (the refinement step when a model exists): returns
/// the responsibilities γ_i computed with the model before the update. Throws
/// InputError on ragged/NaN input (model unchanged).
std::vector<double> em_step(const TransformEmParams& p, TransformModel& m, const std::vector<std::vector<double>>& xs,
                            const std::vector<std::vector<double>>& ys);

/// Fits a diagonal Gaussian with per-row weights w_i >= 0 (Σw > 0); variances floored.
DiagGaussian fit_weighted_gaussian(const std::vector<std::vector<double>>& rows, const std::vector<double>& w,
                                   double var_floor);

}  // namespace cog::pamet
