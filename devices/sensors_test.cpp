#include "devices/sensors.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::devices {

TEST(Fsr, VoltageCurveByHand) {
  const FsrParams p;  // 5 V, half force 1.5 N
  EXPECT_DOUBLE_EQ(fsr_voltage(p, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(fsr_voltage(p, 1.5), 2.5);
  EXPECT_NEAR(fsr_voltage(p, 2.0), 2.857142857, 1e-9);  // 5*2/3.5
  EXPECT_DOUBLE_EQ(fsr_voltage(p, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(fsr_voltage(p, std::numeric_limits<double>::infinity()), 5.0);
  // Steepest at low force: the first newton adds more than the second.
  EXPECT_GT(fsr_voltage(p, 1.0) - fsr_voltage(p, 0.0), fsr_voltage(p, 2.0) - fsr_voltage(p, 1.0));
}

TEST(Fsr, NanRefused) {
  EXPECT_THROW(fsr_voltage(FsrParams{}, std::numeric_limits<double>::quiet_NaN()), InputError);
  EXPECT_THROW(fsr_voltage(FsrParams{0.0, 1.5}, 1.0), InputError);
}

TEST(Inclination, IdentityIsLevel) {
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const auto inc = inclination(I);
  EXPECT_DOUBLE_EQ(inc[0], 0.0);
  EXPECT_DOUBLE_EQ(inc[1], 0.0);
}

TEST(Inclination, PitchAndRollByHand) {
  // Nose up by 30 degrees: rotation about -y by 0.5236; x axis = (cos, 0, sin).
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const double pitch_up[9] = {c, 0, -s, 0, 1, 0, s, 0, c};
  EXPECT_NEAR(inclination(pitch_up)[0], 0.5235987756, 1e-9);
  EXPECT_NEAR(inclination(pitch_up)[1], 0.0, 1e-12);
  // Roll about +x by 30 degrees: y axis = (0, cos, sin), z axis = (0, -sin, cos).
  const double roll[9] = {1, 0, 0, 0, c, -s, 0, s, c};
  EXPECT_NEAR(inclination(roll)[0], 0.0, 1e-12);
  EXPECT_NEAR(inclination(roll)[1], 0.5235987756, 1e-9);
}

}  // namespace cog::devices
