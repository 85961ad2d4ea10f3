#include "pamet/loose_approximator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>

#include "common/check.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

namespace {
void require_fitted(const LooseApprox& a) {
  COG_REQUIRE(a.fitted, "loose approximator: asked to predict before it has data");
}
}  // namespace

void validate(const LooseParams& p) {
  COG_REQUIRE(std::isfinite(p.ridge) && p.ridge >= 0, "loose approximator: ridge must be >= 0");
}

LooseApprox make_loose_approx(const LooseParams& p) {
  validate(p);
  LooseApprox a;
  a.params = p;
  return a;
}

bool is_fitted(const LooseApprox& a) { return a.fitted; }

void fit(LooseApprox& a, const SampleSet& s, const std::vector<double>& w) {
  validate(a.params);
  validate(s, "loose approximator samples");
  validate_weights(s, w, "loose approximator");
  LooseTransform t = make_loose_transform(s.dx, s.dy);  // checks dx ≤ 10
  const std::size_t nb = t.w.size() / s.dy, n = s.size();
  double sw = 0;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(s.dy));
  for (std::size_t i = 0; i < n; ++i) {
    sw += w[i];
    for (std::size_t j = 0; j < s.dy; ++j) mean(static_cast<Eigen::Index>(j)) += w[i] * s.y_row(i)[j];
  }
  mean /= sw;
  // Rows √w_i Z(x_i) and √w_i (y_i − ȳ); the normal equations through one matrix product.
  Eigen::MatrixXd z(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(nb));
  Eigen::MatrixXd y(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(s.dy));
  for (std::size_t i = 0; i < n; ++i) {
    const auto zi = loose_basis(s.x_at(i));
    const double r = std::sqrt(w[i]);
    const auto ii = static_cast<Eigen::Index>(i);
    for (std::size_t b = 0; b < nb; ++b) z(ii, static_cast<Eigen::Index>(b)) = r * zi[b];
    for (std::size_t j = 0; j < s.dy; ++j) y(ii, static_cast<Eigen::Index>(j)) = r * (s.y_row(i)[j] - mean(static_cast<Eigen::Index>(j)));
  }
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(z.cols(), z.cols());
  h.selfadjointView<Eigen::Lower>().rankUpdate(z.transpose());
  h = h.selfadjointView<Eigen::Lower>();
  // A floor under the ridge keeps the solve defined when the inputs do not span the basis.
  const double ridge = std::max(a.params.ridge, 1e-12) * sw;
  h.diagonal().array() += ridge;
  const Eigen::MatrixXd sol = h.ldlt().solve(z.transpose() * y);
  COG_CHECK(sol.allFinite(), "loose approximator: least squares gave non-finite weights");
  for (std::size_t b = 0; b < nb; ++b)
    for (std::size_t j = 0; j < s.dy; ++j) t.w[b * s.dy + j] = sol(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(j));
  for (std::size_t j = 0; j < s.dy; ++j) t.w[j] += mean(static_cast<Eigen::Index>(j));  // Z_0 = 1
  a.t = std::move(t);
  a.fitted = true;
}

std::vector<double> step(LooseApprox& a, const std::vector<double>& x, const std::vector<double>& y, double lambda) {
  LooseTransform t = a.fitted ? a.t : make_loose_transform(x.size(), y.size());
  COG_REQUIRE(x.size() == t.joints, "loose approximator: expected " << t.joints << " inputs, got " << x.size());
  const auto before = update(t, x, y, lambda);  // validates y, λ and x
  a.t = std::move(t);
  a.fitted = true;
  return before;
}

std::vector<double> predict(const LooseApprox& a, const std::vector<double>& x) {
  require_fitted(a);
  return cog::pamet::predict(a.t, x);
}

std::vector<double> jacobian(const LooseApprox& a, const std::vector<double>& x) {
  require_fitted(a);
  return cog::pamet::jacobian(a.t, x);
}

}  // namespace cog::pamet
