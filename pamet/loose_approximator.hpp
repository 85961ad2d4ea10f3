#pragma once
// The loose coordinate transform of thesis Appendix B.2 as an approximator: y = W Z(x),
// Z the 3ⁿ sin/cos basis of `transform.hpp`. Fitted either by the thesis' gradient step
// Δw = −λ(ŷ − y)Z or, here, by weighted least squares in one batch:
//   min_W Σ w_i |y_i − W Z(x_i)|² + ridge·Σw·|W'|²,
// W' the weights on centred targets (the constant term carries the weighted mean of y).
#include <cstddef>
#include <vector>

#include "pamet/samples.hpp"
#include "pamet/transform.hpp"

namespace cog::pamet {

/// Constants of a loose approximator.
struct LooseParams {
  double ridge = 1e-6;  // Tikhonov weight per unit of total sample weight (dimensionless), ≥ 0
};
/// Throws cog::InputError unless usable.
void validate(const LooseParams& p);

/// A loose approximator: the transform and whether it has seen data.
struct LooseApprox {
  LooseParams params;
  LooseTransform t;     // shape (dx joints, dy outputs) fixed by the first data
  bool fitted = false;  // false until a fit or a gradient step
};

/// An unfitted approximator (throws InputError on bad params).
LooseApprox make_loose_approx(const LooseParams& p);
bool is_fitted(const LooseApprox& a);
/// Weighted ridge least squares over the samples (dx ≤ 10; weights ≥ 0, Σ > 0); replaces
/// the weights and fixes the shape. Bad input throws InputError, a unchanged.
void fit(LooseApprox& a, const SampleSet& s, const std::vector<double>& w);
/// One gradient step toward y at x (λ > 0, the thesis' rule); returns ŷ before the step.
/// The first step fixes the shape.
std::vector<double> step(LooseApprox& a, const std::vector<double>& x, const std::vector<double>& y, double lambda);
/// ŷ = W Z(x) (a fitted; x of its dimension, finite).
std::vector<double> predict(const LooseApprox& a, const std::vector<double>& x);
/// ∂ŷ/∂x (dy × dx, row-major).
std::vector<double> jacobian(const LooseApprox& a, const std::vector<double>& x);

}  // namespace cog::pamet
