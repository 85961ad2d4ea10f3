#include "pamet/transform.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "common/check.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

namespace {
std::size_t pow3(std::size_t n) {
  std::size_t r = 1;
  for (std::size_t i = 0; i < n; ++i) r *= 3;
  return r;
}
}  // namespace

LooseTransform make_loose_transform(std::size_t joints, std::size_t outputs) {
  COG_REQUIRE(joints >= 1 && joints <= 10, "loose transform: joints must be 1..10");
  COG_REQUIRE(outputs >= 1, "loose transform: needs at least one output");
  LooseTransform t;
  t.joints = joints;
  t.outputs = outputs;
  t.w.assign(pow3(joints) * outputs, 0.0);
  return t;
}

void validate(const LooseTransform& t) {
  COG_REQUIRE(t.joints >= 1 && t.joints <= 10 && t.outputs >= 1, "loose transform: bad shape");
  COG_REQUIRE(t.w.size() == pow3(t.joints) * t.outputs, "loose transform: weight count does not match the shape");
  require_finite(t.w, "loose transform weights");
}

namespace {
// z_d(θ_j) for each joint j and digit d (1, cos θ_j, sin θ_j), 3 per joint.
std::vector<double> digit_values(const std::vector<double>& theta) {
  std::vector<double> z(3 * theta.size());
  for (std::size_t j = 0; j < theta.size(); ++j) {
    z[3 * j] = 1.0;
    z[3 * j + 1] = std::cos(theta[j]);
    z[3 * j + 2] = std::sin(theta[j]);
  }
  return z;
}
}  // namespace

std::vector<double> loose_basis(const std::vector<double>& theta) {
  COG_REQUIRE(!theta.empty() && theta.size() <= 10, "loose transform: 1..10 joint angles");
  require_finite(theta, "loose transform angles");
  const auto zd = digit_values(theta);
  const std::size_t n = pow3(theta.size());
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) {
    double p = 1;
    std::size_t code = i;
    for (std::size_t j = 0; j < theta.size(); ++j, code /= 3) p *= zd[3 * j + code % 3];
    z[i] = p;
  }
  return z;
}

std::vector<double> predict(const LooseTransform& t, const std::vector<double>& theta) {
  validate(t);
  COG_REQUIRE(theta.size() == t.joints, "loose transform: expected " << t.joints << " angles");
  const auto z = loose_basis(theta);
  std::vector<double> x(t.outputs, 0.0);
  for (std::size_t i = 0; i < z.size(); ++i)
    for (std::size_t o = 0; o < t.outputs; ++o) x[o] += t.w[i * t.outputs + o] * z[i];
  return x;
}

std::vector<double> update(LooseTransform& t, const std::vector<double>& theta, const std::vector<double>& x,
                           double lambda) {
  COG_REQUIRE(std::isfinite(lambda) && lambda > 0, "loose transform: learning rate must be > 0");
  COG_REQUIRE(x.size() == t.outputs, "loose transform: target has wrong dimension");
  require_finite(x, "loose transform target");
  const auto xhat = predict(t, theta);
  const auto z = loose_basis(theta);
  for (std::size_t i = 0; i < z.size(); ++i)
    for (std::size_t o = 0; o < t.outputs; ++o) t.w[i * t.outputs + o] -= lambda * (xhat[o] - x[o]) * z[i];
  return xhat;
}

std::vector<double> jacobian(const LooseTransform& t, const std::vector<double>& theta) {
  validate(t);
  COG_REQUIRE(theta.size() == t.joints, "loose transform: expected " << t.joints << " angles");
  require_finite(theta, "loose transform angles");
  const std::size_t n = pow3(t.joints);
  const auto zd = digit_values(theta);
  std::vector<double> jac(t.outputs * t.joints, 0.0);
  for (std::size_t q = 0; q < t.joints; ++q) {
    // d z_d(θ_q)/dθ_q: 0, −sin, cos.
    const double dz[3] = {0.0, -zd[3 * q + 2], zd[3 * q + 1]};
    for (std::size_t i = 0; i < n; ++i) {
      double p = 1;
      std::size_t code = i;
      for (std::size_t j = 0; j < t.joints; ++j, code /= 3) p *= j == q ? dz[code % 3] : zd[3 * j + code % 3];
      if (p == 0.0) continue;
      for (std::size_t o = 0; o < t.outputs; ++o) jac[o * t.joints + q] += t.w[i * t.outputs + o] * p;
    }
  }
  return jac;
}

std::vector<double> solve_min_norm(const std::vector<double>& j, std::size_t rows, std::size_t cols,
                                   const std::vector<double>& xdot, double rcond) {
  COG_REQUIRE(rows > 0 && cols > 0 && j.size() == rows * cols, "solve_min_norm: matrix size mismatch");
  COG_REQUIRE(xdot.size() == rows, "solve_min_norm: right-hand side has wrong size");
  require_finite(j, "solve_min_norm matrix");
  require_finite(xdot, "solve_min_norm right-hand side");
  COG_REQUIRE(std::isfinite(rcond) && rcond >= 0, "solve_min_norm: bad rcond");
  Eigen::MatrixXd m(rows, cols);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = j[r * cols + c];
  Eigen::VectorXd b(rows);
  for (std::size_t r = 0; r < rows; ++r) b(static_cast<Eigen::Index>(r)) = xdot[r];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  const double cut = sv.size() > 0 ? rcond * sv(0) : 0.0;
  Eigen::VectorXd utb = svd.matrixU().transpose() * b;
  for (Eigen::Index i = 0; i < sv.size(); ++i) utb(i) = sv(i) > cut && sv(i) > 0 ? utb(i) / sv(i) : 0.0;
  const Eigen::VectorXd x = svd.matrixV() * utb;
  return std::vector<double>(x.data(), x.data() + x.size());
}

}  // namespace cog::pamet
