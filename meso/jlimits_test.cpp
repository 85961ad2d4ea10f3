#include "meso/jlimits.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

using namespace cog::meso;

namespace {
// One joint exercised over [-1, 1]: band 15% = 0.3 rad, so θ_L0 = -0.7, θ_H0 = 0.7.
JlimitsState exercised(const JlimitsParams& p) {
  auto s = jlimits_init(p);
  for (double th : {0.0, -1.0, 1.0, 0.2}) jlimits_update(p, s, Eigen::VectorXd::Constant(1, th), 0.0);
  return s;
}
}  // namespace

TEST(Jlimits, LearnsExtremes) {
  const auto p = jlimits_params(1);
  auto s = exercised(p);
  EXPECT_DOUBLE_EQ(s.lo[0], -1.0);
  EXPECT_DOUBLE_EQ(s.hi[0], 1.0);
  EXPECT_NEAR(pain_boundary_low(p, s, 0), -0.7, 1e-12);
  EXPECT_NEAR(pain_boundary_high(p, s, 0), 0.7, 1e-12);
}

TEST(Jlimits, PainFormulaHandComputed) {
  const auto p = jlimits_params(1);
  auto s = exercised(p);
  EXPECT_DOUBLE_EQ(joint_pain(p, s, 0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(joint_pain(p, s, 0, 0.69), 0.0);
  // θ = 0.85: ((0.85-0.7)/(1-0.7))² = 0.25
  EXPECT_NEAR(joint_pain(p, s, 0, 0.85), 0.25, 1e-12);
  // θ = -0.925: ((-0.925+0.7)/(-1+0.7))² = 0.75² = 0.5625
  EXPECT_NEAR(joint_pain(p, s, 0, -0.925), 0.5625, 1e-12);
  EXPECT_NEAR(joint_pain(p, s, 0, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(joint_pain(p, s, 0, -1.0), 1.0, 1e-12);
}

TEST(Jlimits, IndependentBands) {
  auto p = jlimits_params(1);
  p.band_low[0] = 0.25;  // θ_L0 = -0.5
  p.band_high[0] = 0.0;  // no pain at the top
  auto s = exercised(p);
  EXPECT_NEAR(joint_pain(p, s, 0, -0.75), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(joint_pain(p, s, 0, 1.0), 0.0);
}

TEST(Jlimits, UnknownOrTinyRangeGivesNoPain) {
  const auto p = jlimits_params(2);
  auto s = jlimits_init(p);
  EXPECT_DOUBLE_EQ(joint_pain(p, s, 0, 3.0), 0.0);
  jlimits_update(p, s, Eigen::Vector2d(0.0, 0.0), 0.0);
  jlimits_update(p, s, Eigen::Vector2d(0.01, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(joint_pain(p, s, 0, 0.01), 0.0);   // range 0.01 < 0.05
  EXPECT_NEAR(joint_pain(p, s, 1, 0.5), 1.0, 1e-12);  // range 0.5
}

TEST(Jlimits, LimitsDecaySlowly) {
  const auto p = jlimits_params(1);
  auto s = exercised(p);
  // One decay time constant at the middle: range shrinks by e^-1.
  jlimits_update(p, s, Eigen::VectorXd::Constant(1, 0.0), p.decay_tau_s);
  EXPECT_NEAR(s.hi[0], std::exp(-1.0), 1e-12);
  EXPECT_NEAR(s.lo[0], -std::exp(-1.0), 1e-12);
  // A good stretch restores the range.
  jlimits_update(p, s, Eigen::VectorXd::Constant(1, 1.0), 0.002);
  EXPECT_DOUBLE_EQ(s.hi[0], 1.0);
}

TEST(Jlimits, SaveLoadRoundTrip) {
  const auto p = jlimits_params(3);
  auto s = jlimits_init(p);
  jlimits_update(p, s, Eigen::Vector3d(0.1, -0.2, 0.3), 0);
  jlimits_update(p, s, Eigen::Vector3d(1.1, -1.2, 0.4), 0);
  const std::string blob = jlimits_save(s);
  auto t = jlimits_init(p);
  jlimits_load(p, t, blob);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(t.lo[j], s.lo[j]);
    EXPECT_EQ(t.hi[j], s.hi[j]);
    EXPECT_TRUE(t.known[j]);
  }
}

TEST(Jlimits, CorruptBlobRefusedStateUnchanged) {
  const auto p = jlimits_params(2);
  auto s = jlimits_init(p);
  jlimits_update(p, s, Eigen::Vector2d(-1, -2), 0);
  jlimits_update(p, s, Eigen::Vector2d(1, 2), 0);
  const std::string good = jlimits_save(s);
  auto t = jlimits_init(p);
  jlimits_update(p, t, Eigen::Vector2d(0.5, 0.5), 0);
  const auto before = jlimits_save(t);

  std::string flipped = good;
  flipped[20] ^= 0x40;
  EXPECT_THROW(jlimits_load(p, t, flipped), cog::InputError);
  EXPECT_THROW(jlimits_load(p, t, good.substr(0, good.size() - 3)), cog::InputError);
  EXPECT_THROW(jlimits_load(p, t, "garbage"), cog::InputError);
  EXPECT_THROW(jlimits_load(p, t, std::string()), cog::InputError);
  std::string bad_magic = good;
  bad_magic[0] = 'X';
  EXPECT_THROW(jlimits_load(p, t, bad_magic), cog::InputError);
  // A valid blob for a different joint count.
  const auto p3 = jlimits_params(3);
  EXPECT_THROW(jlimits_load(p, t, jlimits_save(jlimits_init(p3))), cog::InputError);
  EXPECT_EQ(jlimits_save(t), before);
}

TEST(Jlimits, BadInputRefused) {
  const auto p = jlimits_params(2);
  auto s = jlimits_init(p);
  jlimits_update(p, s, Eigen::Vector2d(0, 0), 0);
  const auto before = jlimits_save(s);
  EXPECT_THROW(jlimits_update(p, s, Eigen::Vector2d(NAN, 0), 0), cog::InputError);
  EXPECT_THROW(jlimits_update(p, s, Eigen::Vector3d(0, 0, 0), 0), cog::InputError);
  EXPECT_THROW(jlimits_update(p, s, Eigen::Vector2d(0, 0), -1), cog::InputError);
  EXPECT_THROW(joint_pain(p, s, Eigen::Vector2d(INFINITY, 0)), cog::InputError);
  EXPECT_THROW(joint_pain(p, s, 5, 0.0), cog::InputError);
  EXPECT_EQ(jlimits_save(s), before);
  auto bad = p;
  bad.band_low[0] = 0.7;
  EXPECT_THROW(validate(bad), cog::InputError);
}
