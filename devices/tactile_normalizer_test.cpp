#include "devices/tactile_normalizer.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::devices {

TEST(TactileNormalizer, HandComputedSequence) {
  // 50 Hz, tau 1 s: the minimum rises by a = 1 - exp(-0.02) = 0.0198013 of the gap.
  const TactileNormalizerParams p;
  TactileChannelState s;
  EXPECT_DOUBLE_EQ(tactile_normalize(p, s, 0.0), 0.0);  // first sample: min = max = 0
  EXPECT_DOUBLE_EQ(tactile_normalize(p, s, 4.0), 1.0);  // new maximum
  EXPECT_NEAR(s.minimum, 0.0792053068, 1e-9);
  EXPECT_NEAR(tactile_normalize(p, s, 2.0), 0.4849025464, 1e-9);
  EXPECT_NEAR(s.minimum, 0.1172395900, 1e-9);
  EXPECT_NEAR(tactile_normalize(p, s, 2.0), 0.4799087794, 1e-9);
  // Falling below the minimum: it follows at once, and the output is 0.
  EXPECT_DOUBLE_EQ(tactile_normalize(p, s, -0.5), 0.0);
  EXPECT_DOUBLE_EQ(s.minimum, -0.5);
  EXPECT_DOUBLE_EQ(s.maximum, 4.0);
}

TEST(TactileNormalizer, HabituatesToASteadyPressWithTheOneSecondTimeConstant) {
  const TactileNormalizerParams p;
  TactileChannelState s;
  tactile_normalize(p, s, 0.0);
  tactile_normalize(p, s, 5.0);  // a hard touch sets the maximum
  for (int i = 0; i < 100; ++i) tactile_normalize(p, s, 0.0);  // released: min drops to 0
  EXPECT_DOUBLE_EQ(s.minimum, 0.0);
  // Now a steady press at 2.5: the output starts near 0.5 and decays as the minimum
  // rises: after 50 samples (1 s) the gap is exp(-1) of what it was.
  double first = tactile_normalize(p, s, 2.5);
  for (int i = 1; i < 50; ++i) tactile_normalize(p, s, 2.5);
  EXPECT_NEAR(2.5 - s.minimum, 2.5 * std::exp(-1.0), 1e-9);
  const double later = (2.5 - s.minimum) / (5.0 - s.minimum);
  EXPECT_NEAR(first, (2.5 - 2.5 * (1 - std::exp(-0.02))) / (5.0 - 2.5 * (1 - std::exp(-0.02))), 1e-12);
  // 2.5 e^-1 / (2.5 + 2.5 e^-1) = 0.2689414: habituated to about half the first response.
  EXPECT_NEAR(later, 0.2689414, 1e-6);
  EXPECT_LT(later, 0.6 * first);
}

TEST(TactileNormalizer, ZeroOffsetDriftIsCancelled) {
  const TactileNormalizerParams p;
  TactileChannelState s;
  tactile_normalize(p, s, 1.0);
  tactile_normalize(p, s, 3.0);
  double out = 1;
  for (int i = 0; i < 500; ++i) out = tactile_normalize(p, s, 1.2 + 0.0001 * i);  // slow drift up, no touch
  EXPECT_LT(out, 0.02);
}

TEST(TactileNormalizer, OptionalLowPass) {
  TactileNormalizerParams p;
  p.filter_tau_s = 0.1;
  TactileChannelState s;
  tactile_normalize(p, s, 0.0);
  tactile_normalize(p, s, 1.0);
  EXPECT_NEAR(s.filtered, 1.0 - std::exp(-0.2), 1e-12);
}

TEST(TactileNormalizer, BadInputChangesNothing) {
  const TactileNormalizerParams p;
  TactileState s;
  tactile_normalize(p, s, {0, 0, 0, 0, 0, 0});
  tactile_normalize(p, s, {1, 2, 3, 4, 5, 6});
  const TactileState before = s;
  EXPECT_THROW(tactile_normalize(p, s, {1, 2, std::nan(""), 4, 5, 6}), InputError);
  EXPECT_THROW(tactile_normalize(p, s[0], std::numeric_limits<double>::infinity()), InputError);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_EQ(s[c].minimum, before[c].minimum);
    EXPECT_EQ(s[c].maximum, before[c].maximum);
  }
  TactileNormalizerParams bad;
  bad.sample_rate_hz = 0;
  EXPECT_THROW(tactile_normalize(bad, s[0], 1.0), InputError);
}

}  // namespace cog::devices
