#include "pamet/transform.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::pamet {
namespace {

TEST(Transform, LooseBasisDigits) {
  const double a = 0.3, b = -1.1;
  const auto z = loose_basis({a, b});
  ASSERT_EQ(z.size(), 9u);
  EXPECT_DOUBLE_EQ(z[0], 1.0);
  EXPECT_DOUBLE_EQ(z[1], std::cos(a));           // digit₀ = 1
  EXPECT_DOUBLE_EQ(z[2], std::sin(a));           // digit₀ = 2
  EXPECT_DOUBLE_EQ(z[3], std::cos(b));           // digit₁ = 1
  EXPECT_DOUBLE_EQ(z[5], std::sin(a) * std::cos(b));
  EXPECT_DOUBLE_EQ(z[7], std::cos(a) * std::sin(b));
  EXPECT_DOUBLE_EQ(z[8], std::sin(a) * std::sin(b));
}

TEST(Transform, UpdateRuleByHand) {
  auto t = make_loose_transform(1, 1);
  // x̂ = 0, target 2 at θ = 0: Z = (1, 1, 0) → Δw = −0.5(0 − 2)Z = (1, 1, 0).
  update(t, {0.0}, {2.0}, 0.5);
  EXPECT_DOUBLE_EQ(t.w[0], 1.0);
  EXPECT_DOUBLE_EQ(t.w[1], 1.0);
  EXPECT_DOUBLE_EQ(t.w[2], 0.0);
  EXPECT_DOUBLE_EQ(predict(t, {0.0})[0], 2.0);
}

// A planar two-link arm: exactly representable by the loose model.
std::vector<double> arm(double a, double b) {
  return {0.3 * std::cos(a) + 0.2 * std::cos(a + b), 0.3 * std::sin(a) + 0.2 * std::sin(a + b)};
}

TEST(Transform, LooseLearnsTwoLinkKinematics) {
  auto t = make_loose_transform(2, 2);
  Rng rng(31);
  for (int i = 0; i < 40000; ++i) {
    const double a = rng.uniform(-1.5, 1.5), b = rng.uniform(0, 2);
    update(t, {a, b}, arm(a, b), 0.2);
  }
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const double a = rng.uniform(-1.5, 1.5), b = rng.uniform(0, 2);
    const auto x = predict(t, {a, b});
    const auto y = arm(a, b);
    worst = std::max(worst, std::hypot(x[0] - y[0], x[1] - y[1]));
  }
  EXPECT_LT(worst, 0.01);
  // The Jacobian matches finite differences of the prediction.
  const std::vector<double> th{0.4, 0.9};
  const auto jac = jacobian(t, th);
  for (std::size_t q = 0; q < 2; ++q) {
    auto hi = th, lo = th;
    hi[q] += 1e-6;
    lo[q] -= 1e-6;
    const auto xh = predict(t, hi), xl = predict(t, lo);
    for (std::size_t o = 0; o < 2; ++o) EXPECT_NEAR(jac[o * 2 + q], (xh[o] - xl[o]) / 2e-6, 1e-6);
  }
  // As a controller: the min-norm joint velocity reproduces a commanded hand velocity.
  const auto qdot = solve_min_norm(jac, 2, 2, {0.01, -0.02});
  EXPECT_NEAR(jac[0] * qdot[0] + jac[1] * qdot[1], 0.01, 1e-9);
  EXPECT_NEAR(jac[2] * qdot[0] + jac[3] * qdot[1], -0.02, 1e-9);
}

TEST(Transform, MinNormSolveByHand) {
  auto x = solve_min_norm({1, 1}, 1, 2, {2.0});  // [1 1]·x = 2 → (1, 1)
  EXPECT_NEAR(x[0], 1.0, 1e-12);
  EXPECT_NEAR(x[1], 1.0, 1e-12);
  x = solve_min_norm({2, 0, 0, 0}, 2, 2, {4.0, 1.0});  // rank 1: (2, 0)
  EXPECT_NEAR(x[0], 2.0, 1e-12);
  EXPECT_NEAR(x[1], 0.0, 1e-12);
  EXPECT_THROW(solve_min_norm({1, 1}, 2, 2, {1, 1}), InputError);
  EXPECT_THROW(solve_min_norm({1, NAN}, 1, 2, {1}), InputError);
}

TEST(Transform, BadInputRefused) {
  EXPECT_THROW(make_loose_transform(0, 1), InputError);
  EXPECT_THROW(make_loose_transform(11, 1), InputError);
  EXPECT_THROW(make_loose_transform(2, 0), InputError);
  auto t = make_loose_transform(2, 1);
  const auto w = t.w;
  EXPECT_THROW(update(t, {0.0}, {1.0}, 0.1), InputError);
  EXPECT_THROW(update(t, {0.0, 0.0}, {NAN}, 0.1), InputError);
  EXPECT_THROW(update(t, {0.0, 0.0}, {1.0}, -0.1), InputError);
  EXPECT_THROW(predict(t, {0.0, NAN}), InputError);
  EXPECT_EQ(t.w, w);
}

}  // namespace
}  // namespace cog::pamet
