#include "pamet/stats.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {

namespace {
constexpr double kLog2Pi = 1.8378770664093453;  // ln(2π)
}

void require_finite(const std::vector<double>& x, const char* what) {
  for (double v : x) COG_REQUIRE(std::isfinite(v), what << ": non-finite value");
}

double mean(const std::vector<double>& x) {
  COG_REQUIRE(!x.empty(), "mean: empty sample set");
  require_finite(x, "mean");
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double variance(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size());
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  COG_REQUIRE(a.size() == b.size() && a.size() >= 2, "correlation: needs two series of equal length >= 2");
  const double ma = mean(a), mb = mean(b);  // checks finiteness
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

void validate(const DiagGaussian& g, const char* what) {
  COG_REQUIRE(!g.mean.empty(), what << ": empty Gaussian");
  COG_REQUIRE(g.mean.size() == g.var.size(), what << ": mean and variance sizes differ");
  for (std::size_t k = 0; k < g.mean.size(); ++k) {
    COG_REQUIRE(std::isfinite(g.mean[k]), what << ": non-finite mean");
    COG_REQUIRE(std::isfinite(g.var[k]) && g.var[k] > 0, what << ": variance must be finite and > 0");
  }
}

DiagGaussian fit_gaussian(const std::vector<std::vector<double>>& rows, double var_floor) {
  COG_REQUIRE(!rows.empty(), "fit_gaussian: no samples");
  COG_REQUIRE(var_floor > 0 && std::isfinite(var_floor), "fit_gaussian: var_floor must be > 0");
  const std::size_t d = rows.front().size();
  COG_REQUIRE(d > 0, "fit_gaussian: zero-dimensional samples");
  for (const auto& r : rows) {
    COG_REQUIRE(r.size() == d, "fit_gaussian: ragged samples");
    require_finite(r, "fit_gaussian");
  }
  DiagGaussian g{std::vector<double>(d, 0.0), std::vector<double>(d, 0.0)};
  const double n = static_cast<double>(rows.size());
  for (const auto& r : rows)
    for (std::size_t k = 0; k < d; ++k) g.mean[k] += r[k];
  for (auto& m : g.mean) m /= n;
  for (const auto& r : rows)
    for (std::size_t k = 0; k < d; ++k) g.var[k] += (r[k] - g.mean[k]) * (r[k] - g.mean[k]);
  for (auto& v : g.var) v = std::max(v / n, var_floor);
  return g;
}

double log_pdf(const DiagGaussian& g, const std::vector<double>& x) {
  COG_REQUIRE(x.size() == g.mean.size(), "log_pdf: dimension " << x.size() << " != " << g.mean.size());
  require_finite(x, "log_pdf");
  double lp = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double d = x[k] - g.mean[k];
    lp += -0.5 * (kLog2Pi + std::log(g.var[k]) + d * d / g.var[k]);
  }
  return lp;
}

double pdf(const DiagGaussian& g, const std::vector<double>& x) { return std::exp(log_pdf(g, x)); }

double empirical_cdf(const std::vector<double>& xs, double v) {
  COG_REQUIRE(!xs.empty(), "empirical_cdf: empty sample set");
  std::size_t c = 0;
  for (double x : xs) c += (x <= v) ? 1 : 0;
  return static_cast<double>(c) / static_cast<double>(xs.size());
}

namespace {
// Walks the merged sorted samples; calls f(x_prev, x_next, Ft, Ff) for each gap where
// both CDFs are constant at (Ft, Ff) over [x_prev, x_next).
template <typename F>
void walk_cdfs(std::vector<double> t, std::vector<double> f, F&& fn) {
  COG_REQUIRE(!t.empty() && !f.empty(), "CDF comparison: both sample sets must be non-empty");
  require_finite(t, "CDF comparison (T)");
  require_finite(f, "CDF comparison (F)");
  std::sort(t.begin(), t.end());
  std::sort(f.begin(), f.end());
  const double nt = static_cast<double>(t.size()), nf = static_cast<double>(f.size());
  std::size_t i = 0, j = 0;
  double x = std::min(t[0], f[0]);
  while (i < t.size() || j < f.size()) {
    // Consume every sample equal to x.
    while (i < t.size() && t[i] <= x) ++i;
    while (j < f.size() && f[j] <= x) ++j;
    const double ft = static_cast<double>(i) / nt, ff = static_cast<double>(j) / nf;
    double next;
    if (i < t.size() && j < f.size()) next = std::min(t[i], f[j]);
    else if (i < t.size()) next = t[i];
    else if (j < f.size()) next = f[j];
    else { fn(x, x, ft, ff); break; }
    fn(x, next, ft, ff);
    x = next;
  }
}
}  // namespace

double cdf_area(const std::vector<double>& t_samples, const std::vector<double>& f_samples) {
  double lo = 0, hi = 0, area = 0;
  bool first = true;
  walk_cdfs(t_samples, f_samples, [&](double a, double b, double ft, double ff) {
    if (first) { lo = a; first = false; }
    hi = b;
    area += std::fabs(ft - ff) * (b - a);
  });
  const double range = hi - lo;
  return range > 0 ? area / range : 0.0;
}

double ks_statistic(const std::vector<double>& t_samples, const std::vector<double>& f_samples) {
  double d = 0;
  walk_cdfs(t_samples, f_samples, [&](double, double, double ft, double ff) { d = std::max(d, std::fabs(ft - ff)); });
  return d;
}

bool AxisRelevance::any() const { return std::find(relevant.begin(), relevant.end(), true) != relevant.end(); }

std::vector<double> column(const std::vector<std::vector<double>>& rows, std::size_t k) {
  std::vector<double> c;
  c.reserve(rows.size());
  for (const auto& r : rows) {
    COG_REQUIRE(k < r.size(), "column: index " << k << " out of range");
    c.push_back(r[k]);
  }
  return c;
}

AxisRelevance axis_relevance(const std::vector<std::vector<double>>& t_rows,
                             const std::vector<std::vector<double>>& f_rows, double threshold) {
  COG_REQUIRE(!t_rows.empty() && !f_rows.empty(), "axis_relevance: both classes need samples");
  COG_REQUIRE(std::isfinite(threshold) && threshold >= 0, "axis_relevance: bad threshold");
  const std::size_t d = t_rows.front().size();
  for (const auto& r : t_rows) COG_REQUIRE(r.size() == d, "axis_relevance: ragged T samples");
  for (const auto& r : f_rows) COG_REQUIRE(r.size() == d, "axis_relevance: ragged F samples");
  AxisRelevance out;
  for (std::size_t k = 0; k < d; ++k) {
    const double a = cdf_area(column(t_rows, k), column(f_rows, k));
    out.area.push_back(a);
    out.relevant.push_back(a > threshold);
  }
  return out;
}

std::vector<double> low_pass_valid(const std::vector<double>& x, std::size_t h) {
  require_finite(x, "low_pass_valid");
  std::vector<double> out;
  if (x.size() <= 2 * h) return out;
  const double w = static_cast<double>(2 * h + 1);
  double s = 0;
  for (std::size_t i = 0; i < 2 * h + 1; ++i) s += x[i];
  out.push_back(s / w);
  for (std::size_t i = 2 * h + 1; i < x.size(); ++i) {
    s += x[i] - x[i - 2 * h - 1];
    out.push_back(s / w);
  }
  return out;
}

std::vector<double> low_pass_same(const std::vector<double>& x, std::size_t h) {
  require_finite(x, "low_pass_same");
  const std::size_t n = x.size();
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i >= h ? i - h : 0, b = std::min(n, i + h + 1);
    out[i] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  return out;
}

std::vector<double> difference(const std::vector<double>& x, double dt) {
  COG_REQUIRE(std::isfinite(dt) && dt > 0, "difference: dt must be > 0");
  require_finite(x, "difference");
  std::vector<double> v;
  for (std::size_t i = 1; i < x.size(); ++i) v.push_back((x[i] - x[i - 1]) / dt);
  return v;
}

}  // namespace cog::pamet
