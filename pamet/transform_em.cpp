#include "pamet/transform_em.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

namespace {

constexpr double kLog2Pi = 1.8378770664093453;
constexpr double kMaxShare = 1 - 1e-9;

double width(const TransformEmState& s, std::size_t j) { return s.box_hi[j] - s.box_lo[j]; }

// σ² per axis for an E-step: the model's, but no more than the annealing ceiling.
std::vector<double> effective_var(const TransformEmState& s) {
  std::vector<double> v = s.noise_var;
  if (s.anneal_sd > 0)
    for (std::size_t j = 0; j < v.size(); ++j) v[j] = std::min(v[j], std::pow(s.anneal_sd * width(s, j), 2));
  return v;
}

// log π N(y; f, var) and log (1 − π) b for one sample.
std::pair<double, double> log_terms(const TransformEmState& s, const double* y, const double* f,
                                    const std::vector<double>& var) {
  double lt = std::log(s.share);
  for (std::size_t j = 0; j < var.size(); ++j) lt += -0.5 * (kLog2Pi + std::log(var[j]) + (y[j] - f[j]) * (y[j] - f[j]) / var[j]);
  return {lt, std::log(1 - s.share) + std::log(background_density(s))};
}

// E-step: γ_i (into gamma) with variances var; returns the mean log-likelihood.
double expect(const TransformEmState& s, const SampleSet& d, const std::vector<double>& pred,
              const std::vector<double>& var, std::vector<double>& gamma) {
  gamma.resize(d.size());
  double ll = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const auto [lt, lf] = log_terms(s, d.y_row(i), pred.data() + i * d.dy, var);
    const double m = std::max(lt, lf);
    ll += m + std::log(std::exp(lt - m) + std::exp(lf - m));
    gamma[i] = 1.0 / (1.0 + std::exp(lf - lt));
  }
  return ll / static_cast<double>(d.size());
}

// σ² per axis from γ-weighted residuals, floored.
std::vector<double> noise_from(const TransformEmParams& p, const TransformEmState& s, const SampleSet& d,
                               const std::vector<double>& pred, const std::vector<double>& gamma) {
  std::vector<double> v(d.dy, 0.0);
  double sg = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    sg += gamma[i];
    for (std::size_t j = 0; j < d.dy; ++j) v[j] += gamma[i] * std::pow(d.y_row(i)[j] - pred[i * d.dy + j], 2);
  }
  for (std::size_t j = 0; j < d.dy; ++j)
    v[j] = std::max(sg > 0 ? v[j] / sg : s.noise_var[j], std::pow(p.noise_floor * width(s, j), 2));
  return v;
}

void require_matching(const TransformEmState& s, const SampleSet& d) {
  validate(d, "transform EM samples");
  COG_REQUIRE(d.dx == input_dim(s.f) && d.dy == output_dim(s.f),
              "transform EM: samples are " << d.dx << "→" << d.dy << ", the model is " << input_dim(s.f) << "→"
                                           << output_dim(s.f));
}

double weighted_sse(const SampleSet& d, const std::vector<double>& pred, const std::vector<double>& w) {
  double e = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = 0; j < d.dy; ++j) e += w[i] * std::pow(d.y_row(i)[j] - pred[i * d.dy + j], 2);
  return e;
}

// Whether this iteration's E-step is the last under the ceiling.
bool lifting(const TransformEmParams& p, const TransformEmState& s) { return s.anneal_sd <= p.anneal_end * (1 + 1e-9); }

// Once annealed, the responsibilities have found the tracking samples: f fitted afresh on
// them (the kinematic model's random starts) replaces the warm-started f if it fits them
// better. The warm start was dragged through the junk and can sit in a nearby local
// optimum (4 px off in a test where the fresh fit is 0.2 px off).
void refit_from_scratch(Approximator& f, const SampleSet& d, const std::vector<double>& gamma,
                        std::vector<double>& pred) {
  Approximator fresh = blank(f);
  try {
    fit(fresh, d, gamma);
  } catch (const InputError&) {
    return;  // no fresh start could see every sample: keep the warm one
  }
  auto fresh_pred = predict_all(fresh, d);
  if (weighted_sse(d, fresh_pred, gamma) < weighted_sse(d, pred, gamma)) {
    f = std::move(fresh);
    pred = std::move(fresh_pred);
  }
}

// One iteration on predictions `pred` of the current f (updated to the new f's).
std::vector<double> iterate(const TransformEmParams& p, TransformEmState& s, const SampleSet& d,
                            std::vector<double>& pred) {
  std::vector<double> gamma;
  const bool annealed = s.anneal_sd > 0;
  const double ll = expect(s, d, pred, effective_var(s), gamma);
  TransformEmState next = s;
  double sg = 0;
  for (double g : gamma) sg += g;
  if (sg > 0) {
    fit(next.f, d, gamma);
    pred = predict_all(next.f, d);
  }
  next.noise_var = noise_from(p, next, d, pred, gamma);
  next.share = std::clamp(sg / static_cast<double>(d.size()), p.min_share, kMaxShare);
  if (!annealed) {
    if (ll > s.best_log_lik + p.tolerance) {
      next.best_log_lik = ll;
      next.stalled = 0;
    } else {
      next.stalled = s.stalled + 1;
    }
  }
  next.converged = !annealed && !s.lik_annealed && s.iterations > 0 &&
                   (std::abs(ll - s.log_lik) < p.tolerance || next.stalled >= p.patience);
  next.log_lik = ll;
  next.lik_annealed = annealed;
  next.iterations = s.iterations + 1;
  if (annealed) next.anneal_sd = lifting(p, s) ? 0 : std::max(s.anneal_sd * p.anneal_factor, p.anneal_end);
  s = std::move(next);
  return gamma;
}

// Mean log-likelihood without annealing and its gain over the background alone.
void score(TransformEmState& s, const SampleSet& d, const std::vector<double>& pred) {
  std::vector<double> gamma;
  s.log_lik = expect(s, d, pred, s.noise_var, gamma);
  s.lik_annealed = false;
  s.gain = s.log_lik - std::log(background_density(s));
}

void reseed(Approximator& f, std::uint64_t seed) {
  if (auto* k = std::get_if<KinematicApprox>(&f)) k->params.seed = seed;
}

}  // namespace

void validate(const TransformEmParams& p) {
  COG_REQUIRE(p.max_iterations >= 1 && p.restarts >= 1 && p.patience >= 1,
              "transform EM: max_iterations, restarts and patience must be >= 1");
  COG_REQUIRE(std::isfinite(p.tolerance) && p.tolerance > 0, "transform EM: tolerance must be > 0");
  COG_REQUIRE(std::isfinite(p.anneal_start) && p.anneal_start >= 0, "transform EM: anneal_start must be >= 0");
  COG_REQUIRE(p.anneal_start == 0 || (std::isfinite(p.anneal_end) && p.anneal_end > 0 && p.anneal_end <= p.anneal_start),
              "transform EM: anneal_end must be in (0, anneal_start]");
  COG_REQUIRE(std::isfinite(p.anneal_factor) && p.anneal_factor > 0 && p.anneal_factor < 1,
              "transform EM: anneal_factor must be in (0, 1)");
  COG_REQUIRE(std::isfinite(p.noise_floor) && p.noise_floor > 0, "transform EM: noise_floor must be > 0");
  COG_REQUIRE(std::isfinite(p.box_margin) && p.box_margin >= 0, "transform EM: box_margin must be >= 0");
  COG_REQUIRE(std::isfinite(p.min_share) && p.min_share > 0 && p.min_share < 0.5, "transform EM: min_share must be in (0, 0.5)");
  COG_REQUIRE(std::isfinite(p.good_share) && std::isfinite(p.good_noise) && std::isfinite(p.good_gain) &&
                  std::isfinite(p.good_samples) && std::isfinite(p.good_share_ratio),
              "transform EM: good-enough thresholds must be finite");
}

void validate(const TransformEmState& s) {
  COG_REQUIRE(is_fitted(s.f), "transform model: its approximator has no data");
  const std::size_t dy = output_dim(s.f);
  COG_REQUIRE(s.noise_var.size() == dy && s.box_lo.size() == dy && s.box_hi.size() == dy,
              "transform model: noise and box sizes do not match the output dimension " << dy);
  for (std::size_t j = 0; j < dy; ++j) {
    COG_REQUIRE(std::isfinite(s.noise_var[j]) && s.noise_var[j] > 0, "transform model: noise variance must be > 0");
    COG_REQUIRE(std::isfinite(s.box_lo[j]) && std::isfinite(s.box_hi[j]) && s.box_hi[j] > s.box_lo[j],
                "transform model: background box must have hi > lo");
  }
  COG_REQUIRE(std::isfinite(s.share) && s.share > 0 && s.share < 1, "transform model: share must be in (0, 1)");
  COG_REQUIRE(std::isfinite(s.anneal_sd) && s.anneal_sd >= 0, "transform model: bad annealing ceiling");
  COG_REQUIRE(std::isfinite(s.log_lik) && std::isfinite(s.gain) && s.iterations >= 0 && s.stalled >= 0 &&
                  !std::isnan(s.best_log_lik),
              "transform model: bad EM record");
}

double background_density(const TransformEmState& s) {
  double v = 1;
  for (std::size_t j = 0; j < s.box_lo.size(); ++j) v *= width(s, j);
  return 1.0 / v;
}

double tracking_probability(const TransformEmState& s, const std::vector<double>& x, const std::vector<double>& y) {
  validate(s);
  const auto f = predict(s.f, x);  // checks x
  COG_REQUIRE(y.size() == f.size(), "transform model: y has " << y.size() << " values, the model predicts " << f.size());
  require_finite(y, "transform model y");
  const auto [lt, lf] = log_terms(s, y.data(), f.data(), s.noise_var);
  return 1.0 / (1.0 + std::exp(lf - lt));
}

std::vector<double> responsibilities(const TransformEmState& s, const SampleSet& d) {
  validate(s);
  require_matching(s, d);
  std::vector<double> gamma;
  expect(s, d, predict_all(s.f, d), s.noise_var, gamma);
  return gamma;
}

TransformEmState start_em(const TransformEmParams& p, Approximator f, const SampleSet& d, const std::vector<double>& w0) {
  validate(p);
  validate(d, "transform EM samples");
  validate_weights(d, w0, "transform EM start");
  TransformEmState s;
  s.box_lo.assign(d.dy, std::numeric_limits<double>::infinity());
  s.box_hi.assign(d.dy, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = 0; j < d.dy; ++j) {
      s.box_lo[j] = std::min(s.box_lo[j], d.y_row(i)[j]);
      s.box_hi[j] = std::max(s.box_hi[j], d.y_row(i)[j]);
    }
  for (std::size_t j = 0; j < d.dy; ++j) {
    const double r = s.box_hi[j] - s.box_lo[j];
    COG_REQUIRE(r > 0, "transform EM: y is constant on axis " << j << ", nothing to learn");
    s.box_lo[j] -= p.box_margin * r;
    s.box_hi[j] += p.box_margin * r;
  }
  fit(f, d, w0);
  s.f = std::move(f);
  const auto pred = predict_all(s.f, d);
  s.noise_var.assign(d.dy, 1.0);
  s.noise_var = noise_from(p, s, d, pred, w0);
  s.share = 0.5;
  s.anneal_sd = p.anneal_start;
  score(s, d, pred);
  s.lik_annealed = true;
  return s;
}

std::vector<double> em_step(const TransformEmParams& p, TransformEmState& s, const SampleSet& d) {
  validate(p);
  validate(s);
  require_matching(s, d);
  auto pred = predict_all(s.f, d);
  return iterate(p, s, d, pred);
}

TransformEmState run_em(const TransformEmParams& p, const Approximator& f, const SampleSet& d) {
  validate(p);
  validate(d, "transform EM samples");
  const bool sub = p.bootstrap_samples > 0 && d.size() > p.bootstrap_samples;
  std::vector<std::size_t> spread;
  if (sub)
    for (std::size_t k = 0; k < p.bootstrap_samples; ++k) spread.push_back(k * d.size() / p.bootstrap_samples);
  const SampleSet boot = sub ? subset(d, spread) : d;
  // Restarts: each annealed to the last ceiling; the one of highest likelihood goes on.
  Rng rng(p.seed);
  TransformEmState best;
  std::vector<double> best_pred;
  double best_ll = -std::numeric_limits<double>::infinity();
  for (int r = 0; r < p.restarts; ++r) {
    std::vector<double> w0(boot.size(), 1.0);
    if (r > 0)
      for (auto& w : w0) w = rng.uniform(0.05, 1.0);
    Approximator g = f;
    reseed(g, p.seed + static_cast<std::uint64_t>(r) * 7919);
    TransformEmState s = start_em(p, std::move(g), boot, w0);
    require_matching(s, boot);
    auto pred = predict_all(s.f, boot);
    while (s.anneal_sd > 0 && s.iterations < p.max_iterations) iterate(p, s, boot, pred);
    score(s, boot, pred);
    if (s.log_lik > best_ll) {
      best_ll = s.log_lik;
      best = std::move(s);
      best_pred = std::move(pred);
    }
  }
  // Its f afresh on its responsibilities, then EM to convergence.
  std::vector<double> gamma;
  expect(best, boot, best_pred, best.noise_var, gamma);
  refit_from_scratch(best.f, boot, gamma, best_pred);
  best.lik_annealed = true;
  while (!best.converged && best.iterations < p.max_iterations) iterate(p, best, boot, best_pred);
  score(best, boot, best_pred);
  if (!sub) return best;
  // The best bootstrap goes on over every sample, its annealing done.
  best.anneal_sd = 0;
  best.lik_annealed = true;
  best.converged = false;
  best.best_log_lik = -1e300;  // a likelihood over other samples
  best.stalled = 0;
  auto pred = predict_all(best.f, d);
  for (int it = 0; !best.converged && it < p.max_iterations; ++it) iterate(p, best, d, pred);
  score(best, d, pred);
  return best;
}

double log_lik_gain(const TransformEmState& s, const SampleSet& d) {
  validate(s);
  require_matching(s, d);
  std::vector<double> gamma;
  return expect(s, d, predict_all(s.f, d), s.noise_var, gamma) - std::log(background_density(s));
}

bool good_enough(const TransformEmParams& p, const TransformEmState& s, const SampleSet& held_out) {
  validate(p);
  validate(s);
  require_matching(s, held_out);
  if (!s.converged || s.share < p.good_share) return false;
  for (std::size_t j = 0; j < s.noise_var.size(); ++j)
    if (std::sqrt(s.noise_var[j]) > p.good_noise * width(s, j)) return false;
  double sg = 0;
  for (double g : responsibilities(s, held_out)) sg += g;
  return sg >= p.good_samples && sg >= p.good_share_ratio * s.share * static_cast<double>(held_out.size()) &&
         log_lik_gain(s, held_out) >= p.good_gain;
}

}  // namespace cog::pamet
