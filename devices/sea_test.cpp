#include "devices/sea.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::devices {

TEST(Sea, TimeConstantFromBandwidth) {
  // 1 / (2 pi 27.5 Hz) = 5.7874525 ms.
  EXPECT_NEAR(sea_time_constant(SeaParams{}), 0.0057874525, 1e-9);
  EXPECT_NEAR(sea_time_constant(SeaParams{25.0}), 0.0063661977, 1e-9);
}

TEST(Sea, OneMillisecondStepByHand) {
  // a = 1 - exp(-0.001 / 0.0057874525) = 0.1586837; from 0 toward 10 N*m -> 1.586837.
  EXPECT_NEAR(sea_step(SeaParams{}, 0.0, 10.0, 0.001), 1.5868370514, 1e-9);
  // From 4 toward -2: 4 + 0.1586837 * (-6) = 3.0478978.
  EXPECT_NEAR(sea_step(SeaParams{}, 4.0, -2.0, 0.001), 3.0478977691, 1e-9);
  EXPECT_DOUBLE_EQ(sea_step(SeaParams{}, 3.0, 7.0, 0.0), 3.0);
}

TEST(Sea, ReachesSixtyThreePercentAfterOneTimeConstant) {
  const SeaParams p;
  const double T = sea_time_constant(p);
  // Many small steps summing to T compose exactly to one step of T.
  double tau = 0;
  for (int i = 0; i < 100; ++i) tau = sea_step(p, tau, 1.0, T / 100);
  EXPECT_NEAR(tau, 1.0 - std::exp(-1.0), 1e-12);
}

TEST(Sea, BadInputRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sea_step(SeaParams{}, 0, nan, 0.001), InputError);
  EXPECT_THROW(sea_step(SeaParams{}, 0, 1, -0.001), InputError);
  EXPECT_THROW(sea_time_constant(SeaParams{0.0}), InputError);
  EXPECT_THROW(sea_time_constant(SeaParams{nan}), InputError);
}

}  // namespace cog::devices
