#pragma once
// The memory-based transform approximator of thesis Appendix B.1, weighted:
//   f(x) = Σ w_i y_i K_i / Σ w_i K_i,  K_i = exp(−|x − x_i|²/2σ²),
// over the stored samples within cutoff_sigmas·σ of x (a k-d tree, nanoflann, finds
// them; farther samples would add less than e^{−c²/2} each). With no weighted sample in
// reach, f(x) is the weighted mean of all stored y. w_i are the fit's weights (the EM's
// responsibilities; 1 for plain regression).
#include <cstddef>
#include <memory>
#include <vector>

#include "pamet/samples.hpp"

namespace cog::pamet {

/// Constants of a memory-based approximator.
struct MemoryParams {
  double sigma = 0.1;                    // kernel width σ (units of x), > 0
  double cutoff_sigmas = 4;              // neighbourhood radius in σ, in (0, 10]
  std::vector<double> sigma_candidates;  // if not empty, fit picks the σ among these with the
                                         // lowest weighted leave-one-out error (sigma unused)
  std::size_t leaf_size = 16;            // k-d tree leaf size (speed only), ≥ 1
};
/// Throws cog::InputError unless usable.
void validate(const MemoryParams& p);

struct MemoryData;  // the stored samples and their k-d tree (immutable once built)

/// A memory-based approximator: its params, the σ in use, the stored samples and weights.
/// Copies share the immutable sample store.
struct MemoryApprox {
  MemoryParams params;
  double sigma = 0;                         // σ in use (units of x); 0 until fitted
  std::shared_ptr<const MemoryData> data;   // null until fitted
  std::vector<double> w;                    // weight per stored sample (≥ 0, Σ > 0)
  std::vector<double> fallback;             // Σ w_i y_i / Σ w_i: f where no sample is in reach
};

/// An unfitted approximator (throws InputError on bad params).
MemoryApprox make_memory_approx(const MemoryParams& p);
/// True once fit has stored samples.
bool is_fitted(const MemoryApprox& a);
/// The stored samples (throws InputError before the first fit).
const SampleSet& stored_samples(const MemoryApprox& a);

/// Stores the samples with weights w (one per sample, ≥ 0, Σ > 0) and picks σ. Reuses the
/// k-d tree when the inputs are those already stored. Bad input throws InputError, a unchanged.
void fit(MemoryApprox& a, const SampleSet& s, const std::vector<double>& w);
/// Rebuilds a fitted approximator from what it stores (params, σ in use, samples, weights),
/// as a checkpoint holds it; σ is not chosen again. Bad parts throw InputError.
MemoryApprox memory_from_parts(const MemoryParams& p, double sigma, const SampleSet& s, const std::vector<double>& w);
/// f(x) through the k-d tree (x of the stored dimension, finite; a fitted).
std::vector<double> predict(const MemoryApprox& a, const std::vector<double>& x);
/// f(x) by scanning every stored sample: the same estimator, the reference for the tree.
std::vector<double> predict_linear(const MemoryApprox& a, const std::vector<double>& x);
/// ∂f/∂x at x (dy × dx, row-major): [Σ w_i K_i (y_i − f)(x_i − x)ᵀ] / (σ² Σ w_i K_i); 0 with no sample in reach.
std::vector<double> jacobian(const MemoryApprox& a, const std::vector<double>& x);
/// f at each stored sample with that sample left out (N·dy, row-major): the honest
/// residuals for the EM's E-step and for choosing σ.
std::vector<double> leave_one_out(const MemoryApprox& a);

}  // namespace cog::pamet
