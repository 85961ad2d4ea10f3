#include "perception/touch.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::perception {
namespace {

TouchSample all(double v) {
  TouchSample s;
  s.fill(v);
  return s;
}

TEST(Touch, FirstTouchSampleMatchesHandComputation) {
  TouchParams p;  // 50 Hz, tau_filter 0.04 s, tau_min 1 s
  TouchState s;
  touch_step(p, s, all(0.0));
  EXPECT_EQ(s.output[0], 0.0);  // nothing seen yet
  TouchSample raw = all(0.0);
  raw[2] = 1.0;  // finger_inner pressed
  touch_step(p, s, raw);
  const double af = 1.0 - std::exp(-0.02 / 0.04);  // 0.393469
  const double am = 1.0 - std::exp(-0.02 / 1.0);   // 0.019801
  EXPECT_NEAR(s.filtered[2], 0.393469, 1e-6);
  EXPECT_NEAR(s.minimum[2], am * af, 1e-12);
  EXPECT_NEAR(s.max_excursion[2], af * (1 - am), 1e-12);
  EXPECT_DOUBLE_EQ(s.output[2], 1.0);
  EXPECT_EQ(s.output[0], 0.0);  // other channels untouched
}

TEST(Touch, SteadyTouchHabituatesWithOneSecondTimeConstant) {
  TouchParams p;
  TouchState s;
  touch_step(p, s, all(0.2));  // zero offset of 0.2 is compensated
  for (int i = 0; i < 50; ++i) touch_step(p, s, all(0.2));
  EXPECT_EQ(s.output[0], 0.0);
  // Press and hold: output peaks near 1 then decays roughly as exp(-t / 1 s).
  double peak = 0;
  for (int i = 0; i < 10; ++i) peak = std::max(peak, touch_step(p, s, all(1.2))[0]);
  EXPECT_DOUBLE_EQ(peak, 1.0);
  const double at_02s = s.output[0];
  for (int i = 0; i < 50; ++i) touch_step(p, s, all(1.2));  // one more second
  // Excursion (f - min) shrinks by exp(-1) per second once the filter has settled.
  EXPECT_NEAR(s.output[0] / at_02s, std::exp(-1.0), 0.01);
  for (int i = 0; i < 200; ++i) touch_step(p, s, all(1.2));  // 4 more seconds
  EXPECT_LT(s.output[0], 0.01);
  EXPECT_NEAR(s.minimum[0], 1.2, 0.01);
}

TEST(Touch, MinimumFollowsFallAtOnceAndWeakerTouchIsProportional) {
  TouchParams p;
  p.lowpass_tau_s = 0.0;  // no filter: numbers are exact
  TouchState s;
  touch_step(p, s, all(0.0));
  touch_step(p, s, all(1.0));  // excursion 1 - am
  const double am = 1.0 - std::exp(-0.02);
  EXPECT_NEAR(s.max_excursion[0], 1.0 - am, 1e-12);
  touch_step(p, s, all(-0.5));  // sensor offset drifts down: minimum follows at once
  EXPECT_DOUBLE_EQ(s.minimum[0], -0.5);
  EXPECT_DOUBLE_EQ(s.output[0], 0.0);
  touch_step(p, s, all(0.0));  // a touch of half the size
  EXPECT_NEAR(s.output[0], 0.5 * (1 - am) / (1 - am), 1e-12);
  EXPECT_NEAR(s.output[0], 0.5, 1e-12);
}

TEST(Touch, OutputIsClippedToUnitRange) {
  TouchParams p;
  p.lowpass_tau_s = 0.0;
  TouchState s;
  touch_step(p, s, all(0.0));
  touch_step(p, s, all(1.0));
  touch_step(p, s, all(0.0));
  touch_step(p, s, all(3.0));  // larger than ever: output 1 and the maximum grows
  EXPECT_DOUBLE_EQ(s.output[0], 1.0);
  for (double v : s.output) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

TEST(Touch, NonFiniteSampleIsRefusedAndChangesNothing) {
  TouchParams p;
  TouchState s;
  touch_step(p, s, all(0.0));
  touch_step(p, s, all(1.0));
  const TouchState before = s;
  TouchSample bad = all(1.0);
  bad[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(touch_step(p, s, bad), InputError);
  bad[4] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(touch_step(p, s, bad), InputError);
  EXPECT_EQ(s.filtered, before.filtered);
  EXPECT_EQ(s.minimum, before.minimum);
  EXPECT_EQ(s.max_excursion, before.max_excursion);
  EXPECT_EQ(s.samples, before.samples);
}

TEST(Touch, BadParamsAreRefused) {
  TouchState s;
  TouchParams p;
  p.sample_rate_hz = 0;
  EXPECT_THROW(touch_step(p, s, all(0)), InputError);
  p = TouchParams{};
  p.min_rise_tau_s = -1;
  EXPECT_THROW(touch_step(p, s, all(0)), InputError);
  EXPECT_FALSE(s.initialised);
}

}  // namespace
}  // namespace cog::perception
