#include "pamet/kinematic_approximator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "pamet/transform_fixtures.hpp"

namespace cog::pamet {
namespace {

// One joint about z, a unit link along x, the base 2 ahead of a camera of focal 10.
KinematicApprox one_link(KinematicOutput out) {
  KinematicParams p;
  p.axes = {{0, 0, 1}};
  p.output = out;
  p.cx = p.cy = 0;
  auto a = make_kinematic_approx(p);
  a.offset = {0};
  a.link = {{1, 0, 0}};
  const bool gaze = out == KinematicOutput::kGaze || out == KinematicOutput::kGazeDistance;
  a.base_pos = gaze ? std::array<double, 3>{2, 0, 0} : std::array<double, 3>{0, 0, 2};
  a.focal = 10;
  a.fitted = true;
  return a;
}

TEST(KinematicApproximator, ProjectionByHand) {
  auto a = one_link(KinematicOutput::kPixels);
  // x = 0: p = (1, 0, 2) → u = 10·1/2; x = π/2: p = (0, 1, 2) → v = 5.
  EXPECT_NEAR(predict(a, {0.0})[0], 5.0, 1e-12);
  EXPECT_NEAR(predict(a, {0.0})[1], 0.0, 1e-12);
  EXPECT_NEAR(predict(a, {M_PI / 2})[1], 5.0, 1e-12);
  // ∂p/∂θ = z × (1, 0, 0) = (0, 1, 0) → ∂u/∂θ = 0, ∂v/∂θ = f/z = 5.
  const auto j = jacobian(a, {0.0});
  EXPECT_NEAR(j[0], 0.0, 1e-12);
  EXPECT_NEAR(j[1], 5.0, 1e-12);
  a.offset = {M_PI / 2};  // a zero offset turns the joint
  EXPECT_NEAR(predict(a, {0.0})[1], 5.0, 1e-12);
  a.offset = {0};
  a.base_rot = {0, 0, M_PI / 2};  // so does turning the base about z
  EXPECT_NEAR(predict(a, {0.0})[1], 5.0, 1e-12);
}

TEST(KinematicApproximator, GazeAndPointByHand) {
  auto g = one_link(KinematicOutput::kGaze);
  g.link = {{0, 1, 0}};
  // p = (2, 1, 0): pan atan2(1, 2), tilt 0.
  EXPECT_NEAR(predict(g, {0.0})[0], std::atan2(1.0, 2.0), 1e-12);
  EXPECT_NEAR(predict(g, {0.0})[1], 0.0, 1e-12);
  auto gd = one_link(KinematicOutput::kGazeDistance);
  gd.link = {{0, 1, 0}};
  // the same with the distance |p| = √5 as a third output; ∂|p|/∂θ = p·(z × t)/|p| = (2, 1, 0)·(−1, 0, 0)/√5.
  const auto yd = predict(gd, {0.0});
  ASSERT_EQ(yd.size(), 3u);
  EXPECT_NEAR(yd[0], std::atan2(1.0, 2.0), 1e-12);
  EXPECT_NEAR(yd[2], std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(jacobian(gd, {0.0})[2], -2.0 / std::sqrt(5.0), 1e-12);
  auto p = one_link(KinematicOutput::kPoint);
  const auto y = predict(p, {M_PI});
  EXPECT_NEAR(y[0], -1.0, 1e-12);
  EXPECT_NEAR(y[2], 2.0, 1e-12);
}

using fixtures::cog_arm;
using fixtures::random_pose;

TEST(KinematicApproximator, JacobianMatchesFiniteDifferences) {
  Rng rng(2);
  for (auto out : {KinematicOutput::kPixels, KinematicOutput::kGaze, KinematicOutput::kPoint, KinematicOutput::kGazeDistance}) {
    auto a = cog_arm(out);
    if (out == KinematicOutput::kGaze || out == KinematicOutput::kGazeDistance) a.base_pos = {0.5, -0.2, 0.1};
    const auto x = random_pose(rng);
    const auto j = jacobian(a, x);
    const std::size_t dy = output_dim(out);
    for (std::size_t k = 0; k < 4; ++k) {
      auto hi = x, lo = x;
      hi[k] += 1e-6;
      lo[k] -= 1e-6;
      const auto yh = predict(a, hi), yl = predict(a, lo);
      for (std::size_t r = 0; r < dy; ++r) EXPECT_NEAR(j[r * 4 + k], (yh[r] - yl[r]) / 2e-6, 1e-5 * (1 + std::abs(j[r * 4 + k])));
    }
  }
}

SampleSet pixels_of(const KinematicApprox& truth, std::uint64_t seed, int n, double noise_px) {
  Rng rng(seed);
  SampleSet s;
  for (int i = 0; i < n; ++i) {
    const auto x = random_pose(rng);
    auto y = predict(truth, x);
    for (double& v : y) v += noise_px * rng.normal();
    add_sample(s, x, y);
  }
  return s;
}

TEST(KinematicApproximator, FitFindsTheArmFromRandomStarts) {
  const auto truth = cog_arm(KinematicOutput::kPixels);
  const auto train = pixels_of(truth, 11, 400, 0.5), test = pixels_of(truth, 12, 200, 0.0);
  KinematicParams p = truth.params;
  auto a = make_kinematic_approx(p);
  fit(a, train, std::vector<double>(train.size(), 1.0));
  EXPECT_LT(a.rms, 0.6);  // the noise
  double se = 0;
  for (std::size_t i = 0; i < test.size(); ++i) {
    const auto y = predict(a, test.x_at(i));
    se += std::pow(y[0] - test.y_row(i)[0], 2) + std::pow(y[1] - test.y_row(i)[1], 2);
  }
  EXPECT_LT(std::sqrt(se / (2.0 * test.size())), 0.3);
  EXPECT_NEAR(a.focal, 70, 5);
}

TEST(KinematicApproximator, BadInputChangesNothing) {
  KinematicParams p;
  EXPECT_THROW(make_kinematic_approx(p), InputError);  // no axes
  p.axes = {{0, 0, 2}};
  EXPECT_THROW(make_kinematic_approx(p), InputError);  // not unit
  auto a = cog_arm(KinematicOutput::kPixels);
  auto fresh = make_kinematic_approx(a.params);
  EXPECT_THROW(predict(fresh, {0, 0, 0, 0}), InputError);  // before data
  EXPECT_THROW(jacobian(fresh, {0, 0, 0, 0}), InputError);
  EXPECT_THROW(predict(a, {0, 0, 0}), InputError);
  EXPECT_THROW(predict(a, {0, 0, NAN, 0}), InputError);
  SampleSet wrong;
  add_sample(wrong, {0, 0, 0}, {1, 2});
  const auto before = a.link;
  EXPECT_THROW(fit(a, wrong, {1.0}), InputError);
  SampleSet nan;
  add_sample(nan, {0, 0, 0, 0}, {1, 2});
  nan.y[0] = NAN;
  EXPECT_THROW(fit(a, nan, {1.0}), InputError);
  EXPECT_EQ(a.link, before);
}

}  // namespace
}  // namespace cog::pamet
