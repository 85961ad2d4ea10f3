#include "pamet/transform_model.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {

namespace {
constexpr double kLog2Pi = 1.8378770664093453;

void check_pairs(const std::vector<std::vector<double>>& xs, const std::vector<std::vector<double>>& ys) {
  COG_REQUIRE(!xs.empty() && xs.size() == ys.size(), "transform samples: need equal, non-zero numbers of x and y");
  const std::size_t dx = xs.front().size(), dy = ys.front().size();
  COG_REQUIRE(dx > 0 && dy > 0, "transform samples: zero-dimensional");
  for (std::size_t i = 0; i < xs.size(); ++i) {
    COG_REQUIRE(xs[i].size() == dx && ys[i].size() == dy, "transform samples: ragged");
    require_finite(xs[i], "transform sample x");
    require_finite(ys[i], "transform sample y");
  }
}

// log p(y | f(x), σ²I) with the prediction already computed.
double log_noise(const std::vector<double>& y, const std::vector<double>& yhat, double var) {
  double lp = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double d = y[k] - yhat[k];
    lp += -0.5 * (kLog2Pi + std::log(var) + d * d / var);
  }
  return lp;
}

double responsibility(const TransformModel& m, const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& yhat) {
  const double lt = log_noise(y, yhat, m.noise_var) + log_pdf(m.x_t, x) + std::log(m.p_t);
  const double lf = log_pdf(m.x_f, x) + log_pdf(m.y_f, y) + std::log(1 - m.p_t);
  return 1.0 / (1.0 + std::exp(lf - lt));
}
}  // namespace

void validate(const TransformModel& m) {
  validate(m.f);
  COG_REQUIRE(std::isfinite(m.noise_var) && m.noise_var > 0, "transform model: noise variance must be > 0");
  validate(m.x_t, "transform model p(x|T)");
  validate(m.x_f, "transform model p(x|F)");
  validate(m.y_f, "transform model p(y|F)");
  COG_REQUIRE(m.x_t.mean.size() == m.f.joints && m.x_f.mean.size() == m.f.joints && m.y_f.mean.size() == m.f.outputs,
              "transform model: Gaussians do not match the transform's dimensions");
  COG_REQUIRE(std::isfinite(m.p_t) && m.p_t > 0 && m.p_t < 1, "transform model: P(T) must be in (0, 1)");
}

void validate(const TransformEmParams& p) {
  COG_REQUIRE(std::isfinite(p.learning_rate) && p.learning_rate > 0, "transform EM: learning_rate must be > 0");
  COG_REQUIRE(p.f_epochs >= 1, "transform EM: f_epochs must be >= 1");
  COG_REQUIRE(std::isfinite(p.var_floor) && p.var_floor > 0, "transform EM: var_floor must be > 0");
}

double tracking_probability(const TransformModel& m, const std::vector<double>& x, const std::vector<double>& y) {
  validate(m);
  COG_REQUIRE(x.size() == m.f.joints && y.size() == m.f.outputs, "transform model: x or y has the wrong dimension");
  require_finite(y, "transform model y");
  return responsibility(m, x, y, predict(m.f, x));
}

DiagGaussian fit_weighted_gaussian(const std::vector<std::vector<double>>& rows, const std::vector<double>& w,
                                   double var_floor) {
  COG_REQUIRE(!rows.empty() && rows.size() == w.size(), "weighted Gaussian: rows and weights differ");
  COG_REQUIRE(std::isfinite(var_floor) && var_floor > 0, "weighted Gaussian: var_floor must be > 0");
  const std::size_t d = rows.front().size();
  double sw = 0;
  for (double x : w) {
    COG_REQUIRE(std::isfinite(x) && x >= 0, "weighted Gaussian: weights must be finite and >= 0");
    sw += x;
  }
  COG_REQUIRE(sw > 0, "weighted Gaussian: weights sum to 0");
  DiagGaussian g{std::vector<double>(d, 0.0), std::vector<double>(d, 0.0)};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    COG_REQUIRE(rows[i].size() == d, "weighted Gaussian: ragged rows");
    require_finite(rows[i], "weighted Gaussian");
    for (std::size_t k = 0; k < d; ++k) g.mean[k] += w[i] * rows[i][k];
  }
  for (auto& m : g.mean) m /= sw;
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < d; ++k) g.var[k] += w[i] * (rows[i][k] - g.mean[k]) * (rows[i][k] - g.mean[k]);
  for (auto& v : g.var) v = std::max(v / sw, var_floor);
  return g;
}

namespace {
// The M-step given responsibilities; works on a copy and returns it.
TransformModel maximise(const TransformEmParams& p, TransformModel m, const std::vector<std::vector<double>>& xs,
                        const std::vector<std::vector<double>>& ys, const std::vector<double>& g) {
  const std::size_t n = xs.size();
  for (int e = 0; e < p.f_epochs; ++e)
    for (std::size_t i = 0; i < n; ++i)
      if (g[i] > 1e-6) update(m.f, xs[i], ys[i], p.learning_rate * g[i]);
  double se = 0, sg = 0;
  std::vector<double> ng(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto yhat = predict(m.f, xs[i]);
    for (std::size_t k = 0; k < yhat.size(); ++k) se += g[i] * (ys[i][k] - yhat[k]) * (ys[i][k] - yhat[k]);
    sg += g[i];
    ng[i] = 1.0 - g[i];
  }
  const double dy = static_cast<double>(m.f.outputs);
  m.noise_var = std::max(p.var_floor, sg > 0 ? se / (sg * dy) : m.noise_var);
  const double eps = 1e-9;
  std::vector<double> gt(g), gf(ng);
  for (auto& v : gt) v += eps;  // keep both classes defined
  for (auto& v : gf) v += eps;
  m.x_t = fit_weighted_gaussian(xs, gt, p.var_floor);
  m.x_f = fit_weighted_gaussian(xs, gf, p.var_floor);
  m.y_f = fit_weighted_gaussian(ys, gf, p.var_floor);
  m.p_t = std::min(1 - 1e-6, std::max(1e-6, sg / static_cast<double>(n)));
  return m;
}
}  // namespace

TransformModel initial_transform_model(const TransformEmParams& p, const std::vector<std::vector<double>>& xs,
                                       const std::vector<std::vector<double>>& ys) {
  validate(p);
  check_pairs(xs, ys);
  TransformModel m;
  m.f = make_loose_transform(xs.front().size(), ys.front().size());
  m.x_t = m.x_f = DiagGaussian{std::vector<double>(xs.front().size(), 0.0), std::vector<double>(xs.front().size(), 1.0)};
  m.y_f = DiagGaussian{std::vector<double>(ys.front().size(), 0.0), std::vector<double>(ys.front().size(), 1.0)};
  return maximise(p, m, xs, ys, std::vector<double>(xs.size(), 0.5));
}

std::vector<double> em_step(const TransformEmParams& p, TransformModel& m, const std::vector<std::vector<double>>& xs,
                            const std::vector<std::vector<double>>& ys) {
  validate(p);
  validate(m);
  check_pairs(xs, ys);
  COG_REQUIRE(xs.front().size() == m.f.joints && ys.front().size() == m.f.outputs,
              "transform EM: samples do not match the model's dimensions");
  std::vector<double> g(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) g[i] = responsibility(m, xs[i], ys[i], predict(m.f, xs[i]));
  m = maximise(p, m, xs, ys, g);
  return g;
}

}  // namespace cog::pamet
