#pragma once
// Statistics used by every modeller of pamet (thesis ch. 6): sample moments, diagonal
// Gaussians, empirical CDFs and the per-axis CDF-area test of §6.2, and the batch
// filters (low-pass, differencing) applied to recorded episodes.
#include <cstddef>
#include <vector>

namespace cog::pamet {

/// Throws cog::InputError unless every element of x is finite; `what` names the input.
void require_finite(const std::vector<double>& x, const char* what);

/// Sample mean of x (x must be non-empty and finite).
double mean(const std::vector<double>& x);
/// Population variance (divide by n) of x (non-empty, finite).
double variance(const std::vector<double>& x);

/// Pearson correlation of two equally long, finite series (≥ 2 values); 0 when either is
/// constant (no linear relation to measure).
double correlation(const std::vector<double>& a, const std::vector<double>& b);

/// An axis-aligned (diagonal) Gaussian: per-axis mean and variance (units of the data²).
struct DiagGaussian {
  std::vector<double> mean;
  std::vector<double> var;  // every element > 0
};

/// Fits a diagonal Gaussian to row samples (each row one sample of equal dimension);
/// variances are floored at var_floor (> 0). Throws InputError on empty/ragged/NaN input.
DiagGaussian fit_gaussian(const std::vector<std::vector<double>>& rows, double var_floor);
/// Log density of x under g (natural log). x must match g's dimension and be finite.
double log_pdf(const DiagGaussian& g, const std::vector<double>& x);
/// Density of x under g.
double pdf(const DiagGaussian& g, const std::vector<double>& x);
/// Throws InputError unless g is well formed: equal sizes, finite means, variances > 0.
void validate(const DiagGaussian& g, const char* what);

/// Empirical CDF of sample set xs evaluated at v: fraction of xs that are <= v.
/// xs need not be sorted. Throws on an empty set.
double empirical_cdf(const std::vector<double>& xs, double v);

/// The §6.2 distribution difference: a = ∫|P(s|T) − P(s|F)| ds over [min, max] of the
/// pooled samples, divided by (max − min). 0 when the pooled range is empty (all equal).
/// Both sets must be non-empty and finite.
double cdf_area(const std::vector<double>& t_samples, const std::vector<double>& f_samples);

/// Kolmogorov-Smirnov statistic D = max|P(s|T) − P(s|F)| (for comparison only).
double ks_statistic(const std::vector<double>& t_samples, const std::vector<double>& f_samples);

/// Result of the per-axis CDF-area test over a set of T rows and F rows.
struct AxisRelevance {
  std::vector<double> area;    // per axis, dimensionless in [0, 1]
  std::vector<bool> relevant;  // area > threshold
  bool any() const;
};
/// Per-axis CDF-area test: axis k is relevant when cdf_area(T_k, F_k) > threshold
/// (0.1 in the thesis). Rows must be non-empty, same dimension, finite.
AxisRelevance axis_relevance(const std::vector<std::vector<double>>& t_rows,
                             const std::vector<std::vector<double>>& f_rows, double threshold);

/// Centred moving average with half-width h samples; returns only the fully covered part
/// (length n − 2h; empty when n <= 2h). Output index i corresponds to input index i + h.
std::vector<double> low_pass_valid(const std::vector<double>& x, std::size_t h);
/// Centred moving average of half-width h keeping the length (edges average what exists).
std::vector<double> low_pass_same(const std::vector<double>& x, std::size_t h);
/// Sample-to-sample differencing: v_i = (x_{i+1} − x_i)/dt, length n − 1 (dt > 0, s).
std::vector<double> difference(const std::vector<double>& x, double dt);

/// Extracts column k of row samples.
std::vector<double> column(const std::vector<std::vector<double>>& rows, std::size_t k);

}  // namespace cog::pamet
