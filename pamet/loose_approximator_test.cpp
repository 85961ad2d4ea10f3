#include "pamet/loose_approximator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::pamet {
namespace {

std::vector<double> ones(const SampleSet& s) { return std::vector<double>(s.size(), 1.0); }

TEST(LooseApproximator, BatchFitByHand) {
  // y = 2 + 3 cos θ + 4 sin θ is the basis (1, cos, sin) with weights (2, 3, 4).
  SampleSet s;
  for (double th : {0.0, 1.0, 2.0, -1.5})
    add_sample(s, {th}, {2 + 3 * std::cos(th) + 4 * std::sin(th)});
  auto a = make_loose_approx(LooseParams{0.0});  // no ridge: the exact weights
  fit(a, s, ones(s));
  ASSERT_EQ(a.t.w.size(), 3u);
  EXPECT_NEAR(a.t.w[0], 2.0, 1e-9);
  EXPECT_NEAR(a.t.w[1], 3.0, 1e-9);
  EXPECT_NEAR(a.t.w[2], 4.0, 1e-9);
  // ∂y/∂θ = −3 sin θ + 4 cos θ.
  EXPECT_NEAR(jacobian(a, {0.3})[0], -3 * std::sin(0.3) + 4 * std::cos(0.3), 1e-9);
}

TEST(LooseApproximator, WeightsLeaveOutWhatTheyZero) {
  SampleSet s;
  std::vector<double> w;
  for (double th : {0.0, 0.7, 1.4, 2.1, 2.8}) {
    add_sample(s, {th}, {1 + std::cos(th)});
    w.push_back(1);
  }
  add_sample(s, {1.0}, {50.0});  // junk at weight 0
  w.push_back(0);
  auto a = make_loose_approx(LooseParams{});
  fit(a, s, w);
  EXPECT_NEAR(predict(a, {1.0})[0], 1 + std::cos(1.0), 1e-5);
  w.back() = 1;  // and with it counted, the fit moves toward it
  fit(a, s, w);
  EXPECT_GT(predict(a, {1.0})[0], 5.0);
}

// A planar two-link arm, exactly representable (each coordinate is multilinear in cos/sin).
std::vector<double> arm(double a, double b) {
  return {0.3 * std::cos(a) + 0.2 * std::cos(a + b), 0.3 * std::sin(a) + 0.2 * std::sin(a + b)};
}

TEST(LooseApproximator, BatchFitMatchesTwoLinkKinematics) {
  Rng rng(3);
  SampleSet s;
  for (int i = 0; i < 200; ++i) {
    const double a = rng.uniform(-1.5, 1.5), b = rng.uniform(0, 2);
    add_sample(s, {a, b}, arm(a, b));
  }
  auto f = make_loose_approx(LooseParams{});
  fit(f, s, ones(s));
  for (int i = 0; i < 50; ++i) {
    const double a = rng.uniform(-1.5, 1.5), b = rng.uniform(0, 2);
    const auto y = predict(f, {a, b});
    const auto t = arm(a, b);
    EXPECT_NEAR(y[0], t[0], 1e-4);
    EXPECT_NEAR(y[1], t[1], 1e-4);
  }
}

TEST(LooseApproximator, GradientStepAndRefusals) {
  auto a = make_loose_approx(LooseParams{});
  EXPECT_FALSE(is_fitted(a));
  EXPECT_THROW(predict(a, {0.0}), InputError);  // before data
  EXPECT_THROW(jacobian(a, {0.0}), InputError);
  // x̂ = 0, target 2 at θ = 0: Z = (1, 1, 0) → Δw = −0.5(0 − 2)Z = (1, 1, 0).
  EXPECT_EQ(step(a, {0.0}, {2.0}, 0.5), (std::vector<double>{0.0}));
  EXPECT_DOUBLE_EQ(predict(a, {0.0})[0], 2.0);
  const auto w = a.t.w;
  EXPECT_THROW(step(a, {0.0, 1.0}, {2.0}, 0.5), InputError);
  EXPECT_THROW(step(a, {0.0}, {NAN}, 0.5), InputError);
  EXPECT_THROW(step(a, {0.0}, {1.0}, -1), InputError);
  SampleSet s;
  add_sample(s, {0.0, 1.0}, {1.0});
  EXPECT_THROW(fit(a, s, {-1.0}), InputError);
  EXPECT_EQ(a.t.w, w);
  EXPECT_THROW(make_loose_approx(LooseParams{-1}), InputError);
}

}  // namespace
}  // namespace cog::pamet
