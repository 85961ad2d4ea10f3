#include "pamet/transform_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

// A planar two-link arm (links 1 and 1, both joints about z) seen as a 3-D point.
Approximator planar_arm() {
  KinematicParams p;
  p.axes = {{0, 0, 1}, {0, 0, 1}};
  p.output = KinematicOutput::kPoint;
  auto a = make_kinematic_approx(p);
  a.offset = {0, 0};
  a.link = {{1, 0, 0}, {1, 0, 0}};
  a.fitted = true;
  return a;
}

TEST(TransformController, MinNormJointVelocityByHand) {
  const auto f = planar_arm();
  TransformControlParams p;
  p.max_speed = 100;
  // At (0, π/2) the hand is at (1, 1, 0); J = [[−1, −1], [1, 0], [0, 0]].
  // ẏ = (0, 1, 0) needs θ̇₁ = 1, θ̇₂ = −1 (exactly, J has rank 2 in the plane).
  const auto v = joint_velocity(p, f, {0, M_PI / 2}, {0, 1, 0});
  EXPECT_NEAR(v[0], 1.0, 1e-9);
  EXPECT_NEAR(v[1], -1.0, 1e-9);
  // Out of the plane nothing can move: the least-norm answer is zero.
  const auto z = joint_velocity(p, f, {0, M_PI / 2}, {0, 0, 1});
  EXPECT_NEAR(z[0], 0.0, 1e-9);
  EXPECT_NEAR(z[1], 0.0, 1e-9);
  // Stretched out (0, 0): J = [[0, 0], [2, 1], [0, 0]], rank 1. ẏ = (0, 1, 0) → the least
  // norm of 2a + b = 1 is (a, b) = (2, 1)/5.
  const auto s = joint_velocity(p, f, {0, 0}, {0, 1, 0});
  EXPECT_NEAR(s[0], 0.4, 1e-9);
  EXPECT_NEAR(s[1], 0.2, 1e-9);
}

TEST(TransformController, SlewLimitAndGoal) {
  const auto f = planar_arm();
  TransformControlParams p;
  p.max_speed = 0.5;
  const auto v = joint_velocity(p, f, {0, M_PI / 2}, {0, 1, 0});  // (1, −1) scaled to (0.5, −0.5)
  EXPECT_NEAR(v[0], 0.5, 1e-9);
  EXPECT_NEAR(v[1], -0.5, 1e-9);
  // Closing the loop on f itself walks the hand to a reachable goal.
  p.max_speed = 1;
  std::vector<double> x{0.3, 1.2};
  const std::vector<double> goal{0.2, 1.5, 0.0};
  for (int i = 0; i < 400; ++i) {
    const auto xd = velocity_toward(p, f, x, goal);
    for (std::size_t k = 0; k < 2; ++k) x[k] += 0.02 * xd[k];
  }
  const auto y = predict(f, x);
  EXPECT_NEAR(y[0], 0.2, 1e-4);
  EXPECT_NEAR(y[1], 1.5, 1e-4);
}

TEST(TransformController, BadInputRefused) {
  const auto f = planar_arm();
  TransformControlParams p;
  EXPECT_THROW(joint_velocity(p, f, {0, 0}, {0, 1}), InputError);
  EXPECT_THROW(joint_velocity(p, f, {0, 0}, {0, NAN, 0}), InputError);
  EXPECT_THROW(joint_velocity(p, f, {0}, {0, 1, 0}), InputError);
  EXPECT_THROW(velocity_toward(p, f, {0, 0}, {1, 1}), InputError);
  Approximator empty = make_loose_approx(LooseParams{});
  EXPECT_THROW(joint_velocity(p, empty, {0, 0}, {0, 1, 0}), InputError);
  p.max_speed = 0;
  EXPECT_THROW(joint_velocity(p, f, {0, 0}, {0, 1, 0}), InputError);
}

}  // namespace
}  // namespace cog::pamet
