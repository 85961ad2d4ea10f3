#include "pamet/figures.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/check.hpp"

namespace cog::pamet {

namespace {
const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::size_t claimed_index(const TriggerModel& m, std::size_t axis) {
  COG_REQUIRE(axis < m.axes.size() && m.axes[axis], "trigger figure: axis " << axis << " is not claimed by the model");
  std::size_t j = 0;
  for (std::size_t k = 0; k < axis; ++k) j += m.axes[k] ? 1 : 0;
  return j;
}

// Log ratio and P(T|s) at value v of claimed axis j (others at the stimulus mean).
// A trigger's criterion along claimed axis j, the others at the prototype, against the
// model's background (bounded as TriggerParams::bounded says, when asked).
double log_ratio_at(const TriggerModel& m, std::size_t j, double v, bool bounded) {
  std::vector<double> x = m.stimulus_g.mean;
  x[j] = v;
  return trigger_log_ratio(m, effective_background(m, m.background_g, bounded), x);
}
}  // namespace

SvgChart mover_fit_figure(const MoverModellerParams& p, const std::vector<MoverEpisode>& episodes,
                          const MoverModel& m, const std::vector<std::size_t>& axes,
                          const std::vector<std::string>& axis_names) {
  std::vector<std::vector<double>> v;
  std::vector<double> a;
  for (const auto& e : episodes) episode_pairs(p, e, v, a);
  return mover_fit_figure(a, v, m, axes, axis_names);
}

SvgChart mover_fit_figure(const std::vector<double>& a, const std::vector<std::vector<double>>& v, const MoverModel& m,
                          const std::vector<std::size_t>& axes, const std::vector<std::string>& axis_names) {
  validate(m);
  COG_REQUIRE(axes.size() == axis_names.size(), "mover figure: one name per axis");
  COG_REQUIRE(a.size() == v.size(), "mover figure: one velocity row per activation");
  SvgChart c("Mover model " + m.mover + " on " + m.state, "activation A (unitless)", "state velocity (rad/s)");
  double amin = 0, amax = 0;
  for (double x : a) { amin = std::min(amin, x); amax = std::max(amax, x); }
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::size_t k = axes[i];
    COG_REQUIRE(k < m.m.size(), "mover figure: axis out of range");
    for (const auto& row : v) COG_REQUIRE(k < row.size(), "mover figure: a velocity row is shorter than the model");
    SvgSeries pts{axis_names[i], kColors[i % 6], {}, true};
    const std::size_t stride = std::max<std::size_t>(1, a.size() / 600);  // keep the file small
    for (std::size_t n = 0; n < a.size(); n += stride) pts.points.emplace_back(a[n], v[n][k]);
    std::ostringstream label;
    label.precision(3);
    label << axis_names[i] << " fit, R²=" << m.r2[k];
    // The fit line uses the regression slope even off the mask (m is zero there).
    double sva = 0, saa = 0;
    for (std::size_t n = 0; n < a.size(); ++n) { sva += v[n][k] * a[n]; saa += a[n] * a[n]; }
    const double slope = saa > 0 ? sva / saa : 0;
    c.add(std::move(pts));
    c.add(SvgSeries{label.str(), kColors[(i + 3) % 6], {{amin, slope * amin}, {amax, slope * amax}}, false});
  }
  return c;
}

SvgChart cdf_figure(const std::string& title, const std::vector<double>& t_samples,
                    const std::vector<double>& f_samples) {
  const double area = cdf_area(t_samples, f_samples);  // validates both sets
  std::ostringstream t;
  t.precision(3);
  t << title << " (area " << area << ")";
  SvgChart c(t.str(), "s, the value on the axis (rad for a joint, 0-1 for a stimulus)", "P(value <= s)");
  auto curve = [](std::vector<double> xs, std::string label, std::string color) {
    std::sort(xs.begin(), xs.end());
    SvgSeries s{std::move(label), std::move(color), {}, false};
    const double n = static_cast<double>(xs.size());
    const std::size_t stride = std::max<std::size_t>(1, xs.size() / 300);  // ≤ ~600 points
    for (std::size_t i = 0; i < xs.size(); i += stride) {
      s.points.emplace_back(xs[i], static_cast<double>(i) / n);
      s.points.emplace_back(xs[i], static_cast<double>(std::min(i + stride, xs.size())) / n);
    }
    return s;
  };
  c.add(curve(t_samples, "T (rewarded / stimulus)", "#2ca02c"));
  c.add(curve(f_samples, "F (background)", "#d62728"));
  return c;
}

SvgChart action_models_figure(const std::vector<ActionModel>& models, std::size_t ax, std::size_t ay,
                              const std::string& x_label, const std::string& y_label) {
  SvgChart c("Action models", x_label, y_label);
  c.equal_aspect(true);
  for (std::size_t i = 0; i < models.size(); ++i) {
    const auto& m = models[i];
    validate(m);
    COG_REQUIRE(ax < m.axes.size() && ay < m.axes.size() && m.axes[ax] && m.axes[ay],
                "action figure: model " << i << " does not claim both axes");
    std::size_t jx = 0, jy = 0;
    for (std::size_t k = 0; k < ax; ++k) jx += m.axes[k] ? 1 : 0;
    for (std::size_t k = 0; k < ay; ++k) jy += m.axes[k] ? 1 : 0;
    const double mx = m.rewarded.mean[jx], my = m.rewarded.mean[jy];
    const std::string color = kColors[i % 6];
    c.add(SvgSeries{"model " + std::to_string(i + 1), color, {{mx, my}}, true});
    c.add(SvgEllipse{mx, my, std::sqrt(m.rewarded.var[jx]), std::sqrt(m.rewarded.var[jy]), 0.0, color, ""});
  }
  return c;
}

std::vector<double> trigger_boundaries(const TriggerModel& m, std::size_t axis, double lo, double hi, bool bounded) {
  validate(m);
  COG_REQUIRE(std::isfinite(lo) && std::isfinite(hi) && lo < hi, "trigger boundaries: need lo < hi");
  const std::size_t j = claimed_index(m, axis);
  std::vector<double> out;
  const int n = 2000;
  double x0 = lo, f0 = log_ratio_at(m, j, lo, bounded);
  for (int i = 1; i <= n; ++i) {
    const double x1 = lo + (hi - lo) * i / n, f1 = log_ratio_at(m, j, x1, bounded);
    if ((f0 < 0) != (f1 < 0)) {
      double a = x0, b = x1, fa = f0;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (a + b), fm = log_ratio_at(m, j, mid, bounded);
        if ((fa < 0) == (fm < 0)) { a = mid; fa = fm; } else b = mid;
      }
      out.push_back(0.5 * (a + b));
    }
    x0 = x1;
    f0 = f1;
  }
  return out;
}

SvgChart trigger_figure(const TriggerModel& m, std::size_t axis, double lo, double hi, const std::string& x_label,
                        bool bounded) {
  const auto bounds = trigger_boundaries(m, axis, lo, hi, bounded);  // validates
  const std::size_t j = claimed_index(m, axis);
  SvgChart c("Trigger model for " + m.actor, x_label, "density / probability");
  SvgSeries st{"p(s|T)", "#2ca02c", {}, false}, bg{"p(s|F)", "#d62728", {}, false}, pt{"P(T|s)", "#1f77b4", {}, false};
  auto dens = [](double v, double mu, double var) {
    return std::exp(-0.5 * (v - mu) * (v - mu) / var) / std::sqrt(2 * 3.14159265358979323846 * var);
  };
  for (int i = 0; i <= 400; ++i) {
    const double v = lo + (hi - lo) * i / 400;
    st.points.emplace_back(v, dens(v, m.stimulus_g.mean[j], m.stimulus_g.var[j]));
    bg.points.emplace_back(v, dens(v, m.background_g.mean[j], m.background_g.var[j]));
    pt.points.emplace_back(v, 1.0 / (1.0 + std::exp(-log_ratio_at(m, j, v, bounded))));
  }
  c.add(std::move(st)).add(std::move(bg)).add(std::move(pt));
  c.marker(m.stimulus_g.mean[j], "prototype");
  for (double b : bounds) c.marker(b, "boundary");
  return c;
}

}  // namespace cog::pamet
