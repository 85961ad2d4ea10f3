#include "pamet/comotion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::pamet {
namespace {

TEST(Comotion, HandComputedSpearman) {
  ComotionParams p;
  SpeedTrace a, b, c, d, e;
  for (double x : {0.0, 1.0, 4.0, 6.0}) add_value(p, a, {x});     // speeds 1 3 2
  for (double x : {0.0, 10.0, 40.0, 60.0}) add_value(p, b, {x});  // 10 30 20: the same order
  EXPECT_DOUBLE_EQ(comotion(a, b), 1.0);
  for (double x : {0.0, 30.0, 40.0, 60.0}) add_value(p, c, {x});  // 30 10 20: ranks 3 1 2 against 1 3 2
  EXPECT_DOUBLE_EQ(comotion(a, c), -1.0);                        // 1 − 6·(4 + 4 + 0)/(3·(9 − 1))
  // Ties: speeds 1 1 2 (ranks 1.5 1.5 3) against 1 2 3: cov 1.5, var 1.5 and 2 → 1.5/√3.
  for (double x : {0.0, 1.0, 2.0, 4.0}) add_value(p, d, {x});
  for (double x : {0.0, 1.0, 3.0, 6.0}) add_value(p, e, {x});
  EXPECT_DOUBLE_EQ(comotion(d, e), 1.5 / std::sqrt(3.0));
  // Instants where either did not move are left out: speeds 1 0 2 3 against 5 6 0 7
  // leave (1, 5) and (3, 7): ρ = 1.
  SpeedTrace g, h;
  for (double x : {0.0, 1.0, 1.0, 3.0, 6.0}) add_value(p, g, {x});
  for (double x : {0.0, 5.0, 11.0, 11.0, 18.0}) add_value(p, h, {x});
  EXPECT_DOUBLE_EQ(comotion(g, h), 1.0);
  EXPECT_EQ(moved_together(g, h), 2u);
  // 2-d values: the speed is the Euclidean norm (3-4-5).
  SpeedTrace f;
  add_value(p, f, {0.0, 0.0});
  add_value(p, f, {3.0, 4.0});
  EXPECT_DOUBLE_EQ(f.speeds.back(), 5.0);
  EXPECT_EQ(comotion(f, a), 0.0);  // one common instant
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
