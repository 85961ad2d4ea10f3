#include "meso/forearm.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

using namespace cog::meso;

TEST(Forearm, GravityTorqueHandComputed) {
  ForearmParams p;
  // 1.6 · 9.81 · 0.17 = 2.66832 N·m at the horizontal.
  EXPECT_NEAR(forearm_gravity_torque(p, M_PI / 2), -2.66832, 1e-9);
  EXPECT_NEAR(forearm_gravity_torque(p, 0.0), 0.0, 1e-12);
}

TEST(Forearm, OneStepAcceleration) {
  ForearmParams p;
  ForearmState s{M_PI / 2, 0.0};
  forearm_step(p, s, 1.0, 0.01);
  const double acc = (1.0 - 2.66832) / 0.06;
  EXPECT_NEAR(s.theta_dot, acc * 0.01, 1e-9);
  EXPECT_NEAR(s.theta, M_PI / 2 + acc * 1e-4, 1e-9);
}

TEST(Forearm, BalancedTorqueHoldsAndStopsHold) {
  ForearmParams p;
  ForearmState s{M_PI / 2, 0.0};
  for (int i = 0; i < 1000; ++i) forearm_step(p, s, -forearm_gravity_torque(p, M_PI / 2), 0.002);
  EXPECT_NEAR(s.theta, M_PI / 2, 1e-9);
  ForearmState d{0.01, -1.0};
  forearm_step(p, d, -5.0, 0.01);
  EXPECT_DOUBLE_EQ(d.theta, 0.0);
  EXPECT_DOUBLE_EQ(d.theta_dot, 0.0);
}

TEST(Forearm, BadInputRefused) {
  ForearmParams p;
  ForearmState s{0.3, 0.1};
  EXPECT_THROW(forearm_step(p, s, NAN, 0.002), cog::InputError);
  EXPECT_THROW(forearm_step(p, s, 0.0, 0.0), cog::InputError);
  EXPECT_DOUBLE_EQ(s.theta, 0.3);
  EXPECT_DOUBLE_EQ(s.theta_dot, 0.1);
}
