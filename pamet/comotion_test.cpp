#include "pamet/comotion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::pamet {
namespace {

TEST(Comotion, HandComputedPhi) {
  ComotionParams p;
  SpeedTrace a, b;
  // Speeds a: 1 3 1 3, b: 2 4 4 2. With n = 4 the median is the 3rd smallest (a's 3,
  // b's 4): nothing is above it, neither varies → φ = 0.
  for (double x : {0.0, 1.0, 4.0, 5.0, 8.0}) add_value(p, a, {x});
  for (double x : {0.0, 2.0, 6.0, 10.0, 12.0}) add_value(p, b, {x});
  EXPECT_EQ(comotion(a, b), 0.0);
  // Speeds a: 1 3 1 3 1, b: 2 4 2 4 2 (median 1 and 2): moving 0 1 0 1 0 both → φ = 1.
  SpeedTrace c, d;
  for (double x : {0.0, 1.0, 4.0, 5.0, 8.0, 9.0}) add_value(p, c, {x});
  for (double x : {0.0, 2.0, 6.0, 8.0, 12.0, 14.0}) add_value(p, d, {x});
  EXPECT_DOUBLE_EQ(comotion(c, d), 1.0);
  // Speeds 3 1 3 1 1 (median 1): moving 1 0 1 0 0 against 0 1 0 1 0:
  // n11 = 0, n10 = 2, n01 = 2, n00 = 1 → φ = (0·1 − 2·2)/√(2·3·2·3) = −2/3.
  SpeedTrace e;
  for (double x : {0.0, 3.0, 4.0, 7.0, 8.0, 9.0}) add_value(p, e, {x});
  EXPECT_DOUBLE_EQ(comotion(c, e), -2.0 / 3.0);
  // 2-d values: the speed is the Euclidean norm (3-4-5).
  SpeedTrace f;
  add_value(p, f, {0.0, 0.0});
  add_value(p, f, {3.0, 4.0});
  EXPECT_DOUBLE_EQ(f.speeds.back(), 5.0);
}

// x babbles; y follows it (a view of the same process) a share of the time and holds
// junk the rest; z is another process. Related: (x, y); not: (x, z).
TEST(Comotion, AViewOfTheSameProcessIsRelatedAnotherIsNot) {
  ComotionParams p;
  Rng rng(3);
  SpeedTrace x, y, z;
  double q = 0, qz = 0, vx = 0, vz = 0, junk = 0;
  for (int i = 0; i < 400; ++i) {
    if (i % 15 == 0) vx = rng.uniform(-0.2, 0.2) * (rng.uniform(0, 1) < 0.7 ? 1 : 0);
    if (i % 11 == 0) vz = rng.uniform(-0.2, 0.2) * (rng.uniform(0, 1) < 0.7 ? 1 : 0);
    q += vx;
    qz += vz;
    if (i % 5 == 0) junk = rng.uniform(0, 128);
    const bool tracking = (i / 20) % 2 == 0;  // half the time on the hand
    add_value(p, x, {q, 0.5 * q});
    add_value(p, y, {tracking ? 60 + 40 * std::sin(q) : junk});
    add_value(p, z, {qz});
  }
  EXPECT_TRUE(related(p, x, y)) << comotion(x, y);
  EXPECT_FALSE(related(p, x, z)) << comotion(x, z);
  EXPECT_LT(std::fabs(comotion(x, z)), 0.2);
  EXPECT_EQ(x.speeds.size(), p.window);
}

TEST(Comotion, BadInputChangesNothing) {
  ComotionParams p;
  SpeedTrace s;
  add_value(p, s, {1.0, 2.0});
  EXPECT_THROW(add_value(p, s, {NAN, 2.0}), InputError);
  EXPECT_THROW(add_value(p, s, {1.0}), InputError);
  EXPECT_THROW(add_value(p, s, {}), InputError);
  EXPECT_TRUE(s.speeds.empty());
  EXPECT_EQ(s.last, (std::vector<double>{1.0, 2.0}));
  SpeedTrace t;
  EXPECT_FALSE(related(p, s, t));  // too few instants
  p.min_samples = 5;
  EXPECT_THROW(validate(p), InputError);
  p = {};
  p.threshold = 0;
  EXPECT_THROW(validate(p), InputError);
}

}  // namespace
}  // namespace cog::pamet
