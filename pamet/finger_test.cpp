#include "pamet/finger.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

// The model by hand: driven at 1 rad/s the set point moves 0.02 per step and θ follows at
// 8/s; limp, the finger stays; guided, θ moves 3/s towards the hand's target; bad input
// is refused and changes nothing.
TEST(Finger, StepsByHandAndRefusesBadInput) {
  FingerParams p;
  FingerState s;
  Rng rng(1);
  EXPECT_THROW(step_finger(p, s, true, NAN, NAN, {}, 0.02, rng), InputError);
  EXPECT_THROW(step_finger(p, s, false, 0, NAN, {1, 2}, 0.02, rng), InputError);
  EXPECT_EQ(s.theta, FingerState{}.theta);
  step_finger(p, s, true, 1.0, NAN, {}, 0.02, rng);
  EXPECT_DOUBLE_EQ(s.x, -0.58);
  EXPECT_NEAR(s.theta, -0.6 + 0.02 * 8 * 0.02, 1e-12);
  s.theta = s.x = 0.4;
  const auto tactile = step_finger(p, s, false, 0, NAN, std::vector<double>{0, 0, 0, 0.6, 0, 0}, 0.02, rng);
  EXPECT_EQ(s.theta, 0.4);
  EXPECT_EQ(s.x, s.theta);
  step_finger(p, s, true, 1.0, -0.6, {}, 0.02, rng);
  EXPECT_NEAR(s.theta, 0.4 - 0.02 * 3 * 1.0, 1e-12);
  EXPECT_GE(tactile[3], 0.6);
  EXPECT_LT(tactile[3], 0.61);
}

TEST(Finger, BadParamsAreRefused) {
  FingerParams p;
  EXPECT_NO_THROW(validate(p));
  p.rest = 2;
  EXPECT_THROW(validate(p), InputError);
  p = FingerParams{};
  p.noise = -1;
  EXPECT_THROW(validate(p), InputError);
}

}  // namespace
}  // namespace cog::pamet
