#include "pamet/mover.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

using Ext = std::vector<std::optional<double>>;

TEST(Mover, Table71AsData) {
  const auto& arm = right_arm_movers();
  ASSERT_EQ(arm.size(), 13u);
  EXPECT_EQ(arm[0].name, "Sb+Sc-");
  EXPECT_EQ(arm[0].velocity, (std::vector<double>{0, 2, -2, 0, 0, 0}));
  EXPECT_EQ(arm[4].name, "Sa+E-");
  EXPECT_EQ(arm[4].velocity, (std::vector<double>{3, 0, 0, -2, 0, 0}));
  EXPECT_EQ(arm[8].name, "E+");
  EXPECT_EQ(arm[8].velocity, (std::vector<double>{0, 0, 0, 3, 0, 0}));
  EXPECT_EQ(arm[12].name, "Wa+Wb+");
  EXPECT_EQ(arm[12].velocity, (std::vector<double>{0, 0, 0, 0, 2, 2}));
  ASSERT_EQ(hand_movers().size(), 2u);
  EXPECT_EQ(hand_movers()[0].velocity, (std::vector<double>{-1, 1}));
  EXPECT_EQ(hand_movers()[1].name, "point");
  EXPECT_EQ(hand_movers()[1].velocity, (std::vector<double>{-1, -1}));
  EXPECT_EQ(right_arm_muscles().size(), 6u);
  EXPECT_EQ(hand_muscles()[0], "Paddle");
  EXPECT_EQ(right_arm_group().movers.size(), 13u);
  EXPECT_EQ(hand_group().muscles, hand_muscles());
}

TEST(Mover, CommandIsMaskedAndScaled) {
  const auto p = make_mover_group("right_arm", right_arm_muscles(), right_arm_movers());
  const auto c = mover_command(p, 8, 0.5);  // E+ at A = 0.5
  EXPECT_EQ(c.mask, 0b001000u);
  EXPECT_DOUBLE_EQ(c.velocity[3], 1.5);
  EXPECT_DOUBLE_EQ(c.stiffness[3], 10.0);
  EXPECT_DOUBLE_EQ(c.velocity[0], 0.0);
  const auto c2 = mover_command(p, 3, -1.0);  // Sa+E+ reversed
  EXPECT_EQ(c2.mask, 0b001001u);
  EXPECT_DOUBLE_EQ(c2.velocity[0], -3.0);
  EXPECT_DOUBLE_EQ(c2.velocity[3], -2.0);
}

TEST(Mover, MalformedTableRefused) {
  EXPECT_THROW(make_mover_group("g", {"a", "b"}, {{"m", {1.0}}}), InputError);
  EXPECT_THROW(make_mover_group("g", {"a"}, {{"m", {NAN}}}), InputError);
  EXPECT_THROW(make_mover_group("g", {"a"}, {}), InputError);
}

TEST(Mover, RateFallsWithExternalActivation) {
  auto p = make_mover_group("hand", hand_muscles(), hand_movers());
  auto s = init_mover_group(p);
  Rng rng(1);
  EXPECT_DOUBLE_EQ(spontaneous_rate(p, s, 0), 0.2);
  for (int i = 0; i < 3000; ++i) step_mover_group(p, s, Ext{1.0, std::nullopt}, 0.02, rng);  // 60 s
  EXPECT_NEAR(s.external_s[0], 60.0, 1e-9);
  EXPECT_NEAR(spontaneous_rate(p, s, 0), 0.1, 1e-12);  // 0.2 / (1 + 60/60)
  EXPECT_DOUBLE_EQ(spontaneous_rate(p, s, 1), 0.2);
  s.rate_scale = 0.5;
  EXPECT_NEAR(spontaneous_rate(p, s, 0), 0.05, 1e-12);
}

TEST(Mover, ExternalDriveAndMutualInhibition) {
  auto p = make_mover_group("right_arm", right_arm_muscles(), right_arm_movers());
  p.base_rate = 0;  // no spontaneous firing
  auto s = init_mover_group(p);
  Rng rng(2);
  Ext e(13);
  EXPECT_EQ(step_mover_group(p, s, e, 0.02, rng).active, -1);
  e[4] = 0.7;
  e[1] = 0.3;
  auto o = step_mover_group(p, s, e, 0.02, rng);
  EXPECT_EQ(o.active, 1);  // lowest index wins
  EXPECT_DOUBLE_EQ(o.activation, 0.3);
  EXPECT_FALSE(o.spontaneous);
  e[0] = 1.0;  // a new sender does not pre-empt the holder
  o = step_mover_group(p, s, e, 0.02, rng);
  EXPECT_EQ(o.active, 1);
  e[1].reset();
  o = step_mover_group(p, s, e, 0.02, rng);
  EXPECT_EQ(o.active, 0);
  EXPECT_EQ(o.command.mask, 0b000110u);
  o = step_mover_group(p, s, Ext(13), 0.02, rng);
  EXPECT_EQ(o.active, -1);
  EXPECT_EQ(o.command.mask, 0u);
}

TEST(Mover, SpontaneousOnsetsArePoisson) {
  auto p = make_mover_group("hand", hand_muscles(), hand_movers());
  p.base_rate = 0.5;
  p.min_duration_s = p.max_duration_s = 1.0;
  auto s = init_mover_group(p);
  Rng rng(3);
  int onsets = 0, prev = -1;
  double idle = 0;
  const double dt = 0.02;
  for (int i = 0; i < 100000; ++i) {
    if (s.active < 0) idle += dt;
    const auto o = step_mover_group(p, s, Ext(2), dt, rng);
    if (o.active >= 0 && prev < 0) ++onsets;
    if (o.active >= 0) {
      EXPECT_TRUE(o.spontaneous);
      EXPECT_GE(std::fabs(o.activation), p.min_level);
      EXPECT_LE(std::fabs(o.activation), p.max_level);
    }
    prev = o.active;
  }
  const double expected = 1.0 * idle;  // two movers at 0.5/s while idle
  EXPECT_NEAR(onsets, expected, 5 * std::sqrt(expected));
  EXPECT_GT(onsets, 100);
}

TEST(Mover, ExternalPreemptsSpontaneous) {
  auto p = make_mover_group("hand", hand_muscles(), hand_movers());
  p.base_rate = 1e6;  // fires at once
  auto s = init_mover_group(p);
  Rng rng(4);
  auto o = step_mover_group(p, s, Ext(2), 0.02, rng);
  ASSERT_GE(o.active, 0);
  EXPECT_TRUE(o.spontaneous);
  o = step_mover_group(p, s, Ext{std::nullopt, 0.4}, 0.02, rng);
  EXPECT_EQ(o.active, 1);
  EXPECT_FALSE(o.spontaneous);
  EXPECT_DOUBLE_EQ(o.command.velocity[0], -0.4);
}

TEST(Mover, BadStepInputChangesNothing) {
  auto p = make_mover_group("hand", hand_muscles(), hand_movers());
  auto s = init_mover_group(p);
  s.external_s = {1.0, 2.0};
  Rng rng(5);
  EXPECT_THROW(step_mover_group(p, s, Ext(3), 0.02, rng), InputError);
  EXPECT_THROW(step_mover_group(p, s, Ext{NAN, std::nullopt}, 0.02, rng), InputError);
  EXPECT_THROW(step_mover_group(p, s, Ext(2), 0.0, rng), InputError);
  EXPECT_THROW(step_mover_group(p, s, Ext(2), NAN, rng), InputError);
  EXPECT_EQ(s.external_s, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(s.active, -1);
  EXPECT_THROW(mover_command(p, 2, 1.0), InputError);
  s.active = 5;  // a corrupt state is refused, not followed
  EXPECT_THROW(step_mover_group(p, s, Ext(2), 0.02, rng), InputError);
}

}  // namespace
}  // namespace cog::pamet
