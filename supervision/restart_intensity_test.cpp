#include "supervision/restart_intensity.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::supervision {
namespace {

TEST(RestartIntensity, AllowsUpToRWithinWindow) {
  RestartIntensity ri(3, 5.0);
  EXPECT_TRUE(ri.record(0.0));
  EXPECT_TRUE(ri.record(1.0));
  EXPECT_TRUE(ri.record(2.0));
  EXPECT_FALSE(ri.record(3.0));  // fourth within 5 s
}

TEST(RestartIntensity, OldRestartsLeaveTheWindow) {
  RestartIntensity ri(2, 5.0);
  EXPECT_TRUE(ri.record(0.0));
  EXPECT_TRUE(ri.record(1.0));
  // At 6.5 the restart at 0.0 is 6.5 s old (> 5) and leaves; 1.0 is 5.5 s old and leaves too.
  EXPECT_TRUE(ri.record(6.5));
  EXPECT_EQ(ri.in_window(), 1u);
  EXPECT_TRUE(ri.record(7.0));
  EXPECT_FALSE(ri.record(8.0));  // 6.5, 7.0, 8.0: three within 5 s
}

TEST(RestartIntensity, WindowBoundaryIsInclusive) {
  RestartIntensity ri(1, 5.0);
  EXPECT_TRUE(ri.record(10.0));
  EXPECT_FALSE(ri.record(15.0));  // exactly T later still counts (OTP: R >= now - T)
  RestartIntensity ri2(1, 5.0);
  EXPECT_TRUE(ri2.record(10.0));
  EXPECT_TRUE(ri2.record(15.25));  // just over T: the old one dropped
}

TEST(RestartIntensity, ZeroMeansNoRestart) {
  RestartIntensity ri(0, 1.0);
  EXPECT_FALSE(ri.record(0.0));
}

TEST(RestartIntensity, InvalidParametersAreRefused) {
  EXPECT_THROW(RestartIntensity(-1, 5.0), InputError);
  EXPECT_THROW(RestartIntensity(3, 0.0), InputError);
  EXPECT_THROW(RestartIntensity(3, -2.0), InputError);
  EXPECT_THROW(RestartIntensity(3, std::nan("")), InputError);
  EXPECT_THROW(RestartIntensity(3, std::numeric_limits<double>::infinity()), InputError);
  try {
    validate_intensity(-4, 1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_restarts"), std::string::npos);
  }
}

TEST(RestartIntensity, TimeGoingBackwardsIsABug) {
  RestartIntensity ri(5, 5.0);
  ri.record(2.0);
  EXPECT_THROW(ri.record(1.0), InvariantError);
  EXPECT_EQ(ri.in_window(), 1u);
}

}  // namespace
}  // namespace cog::supervision
