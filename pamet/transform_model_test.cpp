#include "pamet/transform_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::pamet {
namespace {

std::vector<double> arm(double a, double b) {
  return {0.3 * std::cos(a) + 0.2 * std::cos(a + b), 0.3 * std::sin(a) + 0.2 * std::sin(a + b)};
}

struct Data {
  std::vector<std::vector<double>> xs, ys;
  std::vector<bool> tracking;
};
// Joint angles and "gaze" positions: a fraction `frac` tracks the hand (small noise),
// the rest looks at random places in the same box.
Data eye_arm(std::uint64_t seed, int n, double frac) {
  Rng rng(seed);
  Data d;
  for (int i = 0; i < n; ++i) {
    const double a = rng.uniform(-1.0, 1.0), b = rng.uniform(0.2, 1.8);
    const bool tr = rng.uniform() < frac;
    auto y = arm(a, b);
    if (tr) { y[0] += 0.005 * rng.normal(); y[1] += 0.005 * rng.normal(); }
    else y = {rng.uniform(-0.1, 0.5), rng.uniform(-0.5, 0.5)};
    d.xs.push_back({a, b});
    d.ys.push_back(y);
    d.tracking.push_back(tr);
  }
  return d;
}

TEST(TransformModel, ClassifierByHand) {
  TransformModel m;
  m.f = make_loose_transform(1, 1);
  m.f.w = {0.0, 1.0, 0.0};  // f(x) = cos x
  m.noise_var = 0.01;
  m.x_t = {{0.0}, {1.0}};
  m.x_f = {{0.0}, {1.0}};
  m.y_f = {{0.0}, {1.0}};
  m.p_t = 0.5;
  // x = 0: f = 1. At y = 1: log g(1; 1, 0.01) = −½(ln2π + ln 0.01); background
  // log p(y=1|F) = −½(ln2π + 1); p(x|·) cancels. Ratio = exp(½ ln 100 + ½) = 10·e^{½}.
  const double r = 10 * std::exp(0.5);
  EXPECT_NEAR(tracking_probability(m, {0.0}, {1.0}), r / (1 + r), 1e-12);
  EXPECT_LT(tracking_probability(m, {0.0}, {0.0}), 1e-6);  // 10 σ away from f(x)
  EXPECT_THROW(tracking_probability(m, {0.0, 1.0}, {1.0}), InputError);
  EXPECT_THROW(tracking_probability(m, {0.0}, {NAN}), InputError);
}

TEST(TransformModel, EmSeparatesTrackingFromBackground) {
  const auto d = eye_arm(41, 3000, 0.6);
  TransformEmParams p;
  auto m = initial_transform_model(p, d.xs, d.ys);
  std::vector<double> g;
  for (int it = 0; it < 30; ++it) g = em_step(p, m, d.xs, d.ys);
  double gt = 0, gf = 0;
  int nt = 0, nf = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (d.tracking[i]) { gt += g[i]; ++nt; } else { gf += g[i]; ++nf; }
  }
  EXPECT_GT(gt / nt, 0.9);
  EXPECT_LT(gf / nf, 0.1);
  EXPECT_NEAR(m.p_t, 0.6, 0.05);
  EXPECT_LT(std::sqrt(m.noise_var), 0.02);
  // As a predictor on fresh tracking data.
  const auto y = predict(m.f, {0.3, 1.0});
  const auto truth = arm(0.3, 1.0);
  EXPECT_NEAR(y[0], truth[0], 0.02);
  EXPECT_NEAR(y[1], truth[1], 0.02);
}

TEST(TransformModel, BadInputLeavesModelUnchanged) {
  const auto d = eye_arm(42, 200, 0.6);
  TransformEmParams p;
  auto m = initial_transform_model(p, d.xs, d.ys);
  const auto w = m.f.w;
  auto xs = d.xs;
  xs[5][0] = NAN;
  EXPECT_THROW(em_step(p, m, xs, d.ys), InputError);
  auto ys = d.ys;
  ys.pop_back();
  EXPECT_THROW(em_step(p, m, d.xs, ys), InputError);
  EXPECT_EQ(m.f.w, w);
  EXPECT_THROW(fit_weighted_gaussian({{1.0}}, {0.0}, 1e-6), InputError);
  EXPECT_THROW(fit_weighted_gaussian({{1.0}}, {-1.0}, 1e-6), InputError);
  const auto wg = fit_weighted_gaussian({{0.0}, {4.0}}, {3.0, 1.0}, 1e-6);
  EXPECT_DOUBLE_EQ(wg.mean[0], 1.0);   // (0·3 + 4·1)/4
  EXPECT_DOUBLE_EQ(wg.var[0], 3.0);    // (3·1 + 1·9)/4
}

}  // namespace
}  // namespace cog::pamet
