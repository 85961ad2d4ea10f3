#pragma once
// The loose coordinate transform of thesis Appendix B.2 (the basis under
// `loose_approximator.hpp`): x = Σ_{i<3ⁿ} w_i Π_j z_{digit_j(i)}(θ_j), z₀=1, z₁=cos,
// z₂=sin, trained by Δw_i = −λ(x̂ − x)Z_i(θ). Its Jacobian and an SVD min-norm solve make
// a transform usable as a controller (`transform_controller.hpp`).
#include <cstddef>
#include <vector>

namespace cog::pamet {

/// Loose coordinate transform: 3ⁿ basis weights per output.
struct LooseTransform {
  std::size_t joints = 0;                   // n (≤ 10)
  std::size_t outputs = 0;                  // dimension of x
  std::vector<double> w;                    // w[i·outputs + o], i < 3ⁿ
};
/// A zero-weight transform with n joints and m outputs (throws InputError if n∉[1,10], m=0).
LooseTransform make_loose_transform(std::size_t joints, std::size_t outputs);
/// Throws InputError unless consistent.
void validate(const LooseTransform& t);
/// Basis vector Z(θ): Z_i = Π_j z_{digit_j(i)}(θ_j), digit_j = j-th base-3 digit of i.
std::vector<double> loose_basis(const std::vector<double>& theta);
/// Prediction x̂ = Σ w_i Z_i(θ).
std::vector<double> predict(const LooseTransform& t, const std::vector<double>& theta);
/// One gradient step toward x: Δw_i = −λ(x̂ − x)Z_i(θ) (λ > 0). Returns x̂ before the step.
std::vector<double> update(LooseTransform& t, const std::vector<double>& theta, const std::vector<double>& x,
                           double lambda);
/// Jacobian ∂x̂/∂θ (outputs × joints, row-major), from z₀'=0, z₁'=−sin, z₂'=cos.
std::vector<double> jacobian(const LooseTransform& t, const std::vector<double>& theta);

/// Minimum-norm solution θ̇ of J θ̇ = ẋ by SVD (J rows × cols, row-major); singular
/// values below rcond·σ_max are treated as zero.
std::vector<double> solve_min_norm(const std::vector<double>& j, std::size_t rows, std::size_t cols,
                                   const std::vector<double>& xdot, double rcond = 1e-9);

}  // namespace cog::pamet
