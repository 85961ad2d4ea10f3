#pragma once
// One interface over the three transform approximators (thesis §6.4, App. B, §7.4), so
// the transform EM and the transformer module need not know which one they hold:
// predict ŷ = f(x), the Jacobian ∂ŷ/∂x, and a fit from weighted samples.
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "pamet/kinematic_approximator.hpp"
#include "pamet/loose_approximator.hpp"
#include "pamet/memory_approximator.hpp"
#include "pamet/samples.hpp"

namespace cog::pamet {

/// Any transform approximator (a value: copies are independent).
using Approximator = std::variant<MemoryApprox, LooseApprox, KinematicApprox>;

/// An unfitted approximator of the same kind and params (a fit of it starts from scratch).
Approximator blank(const Approximator& a);
/// "memory", "loose" or "kinematic".
std::string kind_name(const Approximator& a);
bool is_fitted(const Approximator& a);
/// Input and output dimensions (throws InputError before the first fit for memory and
/// loose approximators, whose dimensions come from their data).
std::size_t input_dim(const Approximator& a);
std::size_t output_dim(const Approximator& a);
/// Fits to samples with weights w (one per sample, ≥ 0, Σ > 0). Bad input throws
/// cog::InputError and leaves a unchanged.
void fit(Approximator& a, const SampleSet& s, const std::vector<double>& w);
/// ŷ = f(x) (throws InputError before data, on a wrong-sized or non-finite x).
std::vector<double> predict(const Approximator& a, const std::vector<double>& x);
/// ∂ŷ/∂x at x (output_dim × input_dim, row-major).
std::vector<double> jacobian(const Approximator& a, const std::vector<double>& x);
/// ŷ at each sample of s (N·dy, row-major). When s is the set a memory approximator was
/// last fitted on, each sample is left out of its own estimate (leave-one-out).
std::vector<double> predict_all(const Approximator& a, const SampleSet& s);

}  // namespace cog::pamet
