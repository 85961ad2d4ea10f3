#include "meso/fatigue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/check.hpp"

using namespace cog::meso;

namespace {
FatigueParams small() {
  FatigueParams p;
  p.alpha = 2.0;
  p.beta = 1.0;
  p.gamma = 0.5;
  p.p_avail = 1.0;
  p.s_s0 = 10.0;
  p.s_l0 = 1000.0;
  return p;
}
}  // namespace

TEST(Fatigue, ThesisRatio) {
  const auto p = thesis_fatigue_params();
  EXPECT_DOUBLE_EQ(p.s_l0, 100.0 * p.s_s0);
}

TEST(Fatigue, PowerFormula) {
  const auto p = small();
  // P = 2|3·(-0.5)| + 1|3| + 0.5·4 = 3 + 3 + 2 = 8
  EXPECT_DOUBLE_EQ(fatigue_power(p, 3.0, -0.5, 4.0), 8.0);
  EXPECT_DOUBLE_EQ(fatigue_power(p, -3.0, 0.5, 4.0), 8.0);
}

TEST(Fatigue, LightUseIsFreeAndRefillsShortStoreFirst) {
  const auto p = small();
  FatigueState s{4.0, 900.0};
  // P = 0.5 W < P_avail = 1 W; dt = 2 s: 1 J left over goes to S_S first.
  auto out = fatigue_step(p, s, 0.5, 0.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(out.power, 0.5);
  EXPECT_DOUBLE_EQ(s.s_s, 5.0);
  EXPECT_DOUBLE_EQ(s.s_l, 900.0);
  // With S_S nearly full, the rest spills to S_L: S_S 9.5 -> 10, S_L gets 0.5 J.
  s.s_s = 9.5;
  fatigue_step(p, s, 0.0, 0.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(s.s_s, 10.0);
  EXPECT_DOUBLE_EQ(s.s_l, 900.5);
}

TEST(Fatigue, ShortStoreDrainsBeforeLongStore) {
  const auto p = small();
  FatigueState s = fatigue_full(p);
  // P = 1·6 = 6 W, influx 1 W -> 5 W from stores; 1 s: S_S 10 -> 5, S_L untouched.
  auto out = fatigue_step(p, s, 6.0, 0.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(s.s_s, 5.0);
  EXPECT_DOUBLE_EQ(s.s_l, 1000.0);
  EXPECT_DOUBLE_EQ(out.efficiency, 1.0);
  EXPECT_DOUBLE_EQ(out.discomfort, 0.0);
  // Next 2 s: 10 J needed, 5 from S_S, 5 from S_L.
  out = fatigue_step(p, s, 6.0, 0.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(s.s_s, 0.0);
  EXPECT_DOUBLE_EQ(s.s_l, 995.0);
  EXPECT_NEAR(out.discomfort, 0.005, 1e-12);
  EXPECT_NEAR(out.efficiency, std::sqrt(0.995), 1e-12);
}

TEST(Fatigue, StoresNeverNegativeAndExhaustionGivesZeroEfficiency) {
  const auto p = small();
  FatigueState s{0.0, 3.0};
  auto out = fatigue_step(p, s, 100.0, 0.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(s.s_s, 0.0);
  EXPECT_DOUBLE_EQ(s.s_l, 0.0);
  EXPECT_DOUBLE_EQ(out.efficiency, 0.0);
  EXPECT_DOUBLE_EQ(out.discomfort, 1.0);
}

TEST(Fatigue, RecoveryTimeProportionalToCapacity) {
  const auto p = small();
  FatigueState s{0.0, 0.0};
  int steps = 0;
  while (s.s_l < p.s_l0 && steps < 100000) {
    fatigue_step(p, s, 0.0, 0.0, 0.0, 0.5);
    ++steps;
  }
  // 1010 J at 1 W = 1010 s = 2020 steps of 0.5 s.
  EXPECT_EQ(steps, 2020);
}

TEST(Fatigue, BadInputRefusedStateUnchanged) {
  const auto p = small();
  FatigueState s{3.0, 400.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fatigue_step(p, s, nan, 0, 0, 0.01), cog::InputError);
  EXPECT_THROW(fatigue_step(p, s, 1, INFINITY, 0, 0.01), cog::InputError);
  EXPECT_THROW(fatigue_step(p, s, 1, 0, 0, 0.0), cog::InputError);
  EXPECT_THROW(fatigue_step(p, s, 1, 0, 0, -1.0), cog::InputError);
  EXPECT_DOUBLE_EQ(s.s_s, 3.0);
  EXPECT_DOUBLE_EQ(s.s_l, 400.0);
  FatigueParams bad = p;
  bad.s_s0 = 0;
  EXPECT_THROW(validate(bad), cog::InputError);
  bad = p;
  bad.gamma = -1;
  EXPECT_THROW(validate(bad), cog::InputError);
  EXPECT_NO_THROW(validate(p));
}
