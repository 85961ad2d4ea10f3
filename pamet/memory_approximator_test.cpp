#include "pamet/memory_approximator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::pamet {
namespace {

SampleSet line(std::initializer_list<std::pair<double, double>> xy) {
  SampleSet s;
  for (const auto& [x, y] : xy) add_sample(s, {x}, {y});
  return s;
}

MemoryApprox fitted(const SampleSet& s, double sigma, std::vector<double> w = {}) {
  MemoryParams p;
  p.sigma = sigma;
  auto a = make_memory_approx(p);
  if (w.empty()) w.assign(s.size(), 1.0);
  fit(a, s, w);
  return a;
}

TEST(MemoryApproximator, ByHand) {
  const auto s = line({{0.0, 0.0}, {1.0, 10.0}});
  auto a = fitted(s, 1.0);
  EXPECT_NEAR(predict(a, {0.5})[0], 5.0, 1e-12);
  // At 0: weights 1 and e^{−½}: 10·e^{−½}/(1 + e^{−½}).
  EXPECT_NEAR(predict(a, {0.0})[0], 3.7754066879814543, 1e-12);
  // Beyond the 4σ cutoff of both samples: the weighted mean of all y.
  EXPECT_DOUBLE_EQ(predict(a, {10.0})[0], 5.0);
  // Weights 1 and 3: at 0.5 both kernels are equal, (0·1 + 10·3)/4.
  a = fitted(s, 1.0, {1, 3});
  EXPECT_NEAR(predict(a, {0.5})[0], 7.5, 1e-12);
  EXPECT_DOUBLE_EQ(predict(a, {-20.0})[0], 7.5);
}

TEST(MemoryApproximator, JacobianByHand) {
  auto a = fitted(line({{0.0, 0.0}, {1.0, 10.0}}), 1.0);
  // At 0.5: equal kernels k, f = 5; ∂f/∂x = [k(0−5)(0−½) + k(10−5)(1−½)] / (σ²·2k) = 2.5.
  EXPECT_NEAR(jacobian(a, {0.5})[0], 2.5, 1e-12);
  const double h = 1e-6;
  EXPECT_NEAR(jacobian(a, {0.2})[0], (predict(a, {0.2 + h})[0] - predict(a, {0.2 - h})[0]) / (2 * h), 1e-6);
  EXPECT_DOUBLE_EQ(jacobian(a, {10.0})[0], 0.0);  // nothing in reach
}

TEST(MemoryApproximator, LeaveOneOutByHand) {
  auto a = fitted(line({{0.0, 0.0}, {1.0, 10.0}, {2.0, 20.0}}), 1.0);
  const auto loo = leave_one_out(a);
  ASSERT_EQ(loo.size(), 3u);
  EXPECT_NEAR(loo[1], 10.0, 1e-12);  // its two neighbours weigh the same
  const double w1 = std::exp(-0.5), w2 = std::exp(-2.0);
  EXPECT_NEAR(loo[0], (10 * w1 + 20 * w2) / (w1 + w2), 1e-12);
  EXPECT_NEAR(loo[2], (10 * w1 + 0 * w2) / (w1 + w2), 1e-12);
}

TEST(MemoryApproximator, PicksTheBandwidthOfLeastLeaveOneOutError) {
  // y = x² sampled densely: a narrow kernel follows it, a wide one flattens it.
  SampleSet s;
  for (int i = 0; i <= 100; ++i) add_sample(s, {i / 50.0 - 1}, {std::pow(i / 50.0 - 1, 2)});
  MemoryParams p;
  p.sigma_candidates = {0.5, 0.03, 0.2};
  auto a = make_memory_approx(p);
  fit(a, s, std::vector<double>(s.size(), 1.0));
  EXPECT_DOUBLE_EQ(a.sigma, 0.03);
}

TEST(MemoryApproximator, KdTreeMatchesTheLinearScan) {
  Rng rng(5);
  SampleSet s;
  std::vector<double> w;
  for (int i = 0; i < 2000; ++i) {
    const std::vector<double> x{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    add_sample(s, x, {std::sin(3 * x[0]) + x[1] * x[2], std::cos(2 * x[3])});
    w.push_back(rng.uniform(0, 1));
  }
  auto a = fitted(s, 0.15, w);
  double worst = 0;
  for (int q = 0; q < 300; ++q) {
    const std::vector<double> x{rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2)};
    const auto t = predict(a, x), l = predict_linear(a, x);
    for (std::size_t k = 0; k < 2; ++k) worst = std::max(worst, std::abs(t[k] - l[k]));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(MemoryApproximator, RefitReusesTheSampleStore) {
  const auto s = line({{0.0, 0.0}, {1.0, 10.0}});
  auto a = fitted(s, 1.0);
  const auto* store = &stored_samples(a);
  fit(a, s, {1, 3});
  EXPECT_EQ(&stored_samples(a), store);
  const auto copy = a;
  fit(a, line({{0.0, 1.0}, {1.0, 2.0}}), {1, 1});
  EXPECT_NE(&stored_samples(a), store);
  EXPECT_NEAR(predict(copy, {0.5})[0], 7.5, 1e-12);  // the copy kept its own
}

TEST(MemoryApproximator, BadInputChangesNothing) {
  MemoryParams bad;
  bad.sigma = 0;
  EXPECT_THROW(make_memory_approx(bad), InputError);
  bad = MemoryParams{};
  bad.cutoff_sigmas = 20;
  EXPECT_THROW(make_memory_approx(bad), InputError);
  auto a = make_memory_approx(MemoryParams{});
  EXPECT_THROW(predict(a, {0.0}), InputError);  // before data
  EXPECT_THROW(jacobian(a, {0.0}), InputError);
  EXPECT_THROW(leave_one_out(a), InputError);
  a = fitted(line({{0.0, 0.0}, {1.0, 10.0}}), 1.0);
  EXPECT_THROW(predict(a, {0.0, 1.0}), InputError);
  EXPECT_THROW(predict(a, {NAN}), InputError);
  auto s = line({{0.0, 5.0}, {1.0, 6.0}});
  EXPECT_THROW(fit(a, s, {1.0}), InputError);
  EXPECT_THROW(fit(a, s, {0.0, 0.0}), InputError);
  s.y[1] = NAN;
  EXPECT_THROW(fit(a, s, {1.0, 1.0}), InputError);
  EXPECT_NEAR(predict(a, {0.5})[0], 5.0, 1e-12);  // still the first fit
}

}  // namespace
}  // namespace cog::pamet
