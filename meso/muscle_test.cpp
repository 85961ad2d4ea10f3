#include "meso/muscle.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cog::meso;

TEST(Muscle, SpringLawHandComputed) {
  // F = -10(0.3 - 0.1) - 0.5·2 + 0.25 = -2 - 1 + 0.25 = -2.75
  EXPECT_DOUBLE_EQ(spring_force(10.0, 0.3, 0.1, 0.5, 2.0, 0.25), -2.75);
  EXPECT_DOUBLE_EQ(spring_force(0.0, 5.0, 0.0, 0.0, 0.0, 1.5), 1.5);
}

TEST(Muscle, ActivityFollowsFiveHertz) {
  MuscleTiming t;
  EXPECT_FALSE(muscle_active(t, -1.0, 0.0));  // never commanded
  EXPECT_TRUE(muscle_active(t, 1.0, 1.0));
  EXPECT_TRUE(muscle_active(t, 1.0, 1.2));    // 5 Hz exactly
  EXPECT_FALSE(muscle_active(t, 1.0, 1.2001));
}

TEST(Muscle, RampTimeConstant) {
  // After one time constant, 1 - e^-1 of the way.
  EXPECT_NEAR(ramp_stiffness(0.0, 10.0, 0.25, 0.25), 10.0 * (1 - std::exp(-1.0)), 1e-12);
  double k = 10.0;
  for (int i = 0; i < 250; ++i) k = ramp_stiffness(k, 0.0, 0.5, 0.002);  // 0.5 s
  EXPECT_NEAR(k, 10.0 * std::exp(-1.0), 1e-9);
}
