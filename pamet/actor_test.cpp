#include "pamet/actor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

ActionModel goal_model(ActionKind kind = ActionKind::kPositionConstant) {
  ActionModel m;
  m.kind = kind;
  m.state = "STATE.hand";
  m.axes = {true, false};
  m.area = {0.4, 0.0};
  m.rewarded = {{0.5}, {0.01}};
  m.unrewarded = {{0.0}, {0.2}};
  return m;
}

ActorParams quiet() {
  ActorParams p;
  p.initial_rate = 0;  // no random self-activation unless a test wants it
  return p;
}

TEST(Actor, DrivesTowardGoalWithGainAndLimit) {
  const auto p = quiet();
  const auto m = goal_model();
  auto s = init_actor(0.0);
  Rng rng(1);
  auto o = step_actor(p, m, s, 0.0, 0.02, {0.0, 7.0}, {}, true, rng);
  EXPECT_TRUE(o.active);
  EXPECT_NEAR(o.velocity[0], 1.0, 1e-12);  // gain 2 · (0.5 − 0)
  EXPECT_DOUBLE_EQ(o.velocity[1], 0.0);    // unclaimed axis untouched
  o = step_actor(p, m, s, 0.02, 0.02, {-1.0, 7.0}, {}, true, rng);
  EXPECT_NEAR(o.velocity[0], 1.0, 1e-12);  // 2 · 1.5 = 3 clipped to max_speed 1
}

TEST(Actor, InstantActivationPursuesUntilTimeout) {
  const auto p = quiet();
  const auto m = goal_model();
  auto s = init_actor(0.0);
  Rng rng(2);
  EXPECT_TRUE(step_actor(p, m, s, 0.0, 0.02, {0.0, 0.0}, {}, true, rng).active);
  EXPECT_TRUE(step_actor(p, m, s, 2.9, 0.02, {0.0, 0.0}, {}, false, rng).active);
  const auto o = step_actor(p, m, s, 3.0, 0.02, {0.0, 0.0}, {}, false, rng);  // timeout 3 s
  EXPECT_FALSE(o.active);
  EXPECT_DOUBLE_EQ(o.velocity[0], 0.0);
}

TEST(Actor, StopsWithinThresholdButHoldsWhileActivated) {
  const auto p = quiet();
  const auto m = goal_model();
  auto s = init_actor(0.0);
  Rng rng(3);
  step_actor(p, m, s, 0.0, 0.02, {0.0, 0.0}, {}, true, rng);
  EXPECT_TRUE(step_actor(p, m, s, 0.5, 0.02, {0.46, 0.0}, {}, true, rng).active);  // held
  EXPECT_FALSE(step_actor(p, m, s, 0.52, 0.02, {0.46, 0.0}, {}, false, rng).active);  // |e| 0.04 < 0.05
}

TEST(Actor, RandomRateDecays) {
  ActorParams p;
  const auto s = init_actor(100.0);
  EXPECT_DOUBLE_EQ(actor_random_rate(p, s, 100.0), 0.1);
  EXPECT_NEAR(actor_random_rate(p, s, 700.0), 0.1 * std::exp(-1.0), 1e-12);
  EXPECT_DOUBLE_EQ(actor_random_rate(p, s, 50.0), 0.1);  // before creation: no decay
}

TEST(Actor, SelfActivatesAtItsRandomRate) {
  ActorParams p;
  const auto m = goal_model();
  auto s = init_actor(0.0);
  Rng rng(4);
  int onsets = 0;
  for (int i = 0; i < 30000; ++i) {  // 600 s; state never reaches the goal, so each pursuit times out
    const auto o = step_actor(p, m, s, i * 0.02, 0.02, {-5.0, 0.0}, {}, false, rng);
    onsets += o.self_activated ? 1 : 0;
  }
  // Expected about ∫ rate dt over idle time (≈ 600 s · 0.063/s · idle fraction ≈ 0.84) ≈ 32.
  EXPECT_GT(onsets, 15);
  EXPECT_LT(onsets, 55);
  p.initial_rate = 1e6;
  auto s2 = init_actor(0.0);
  EXPECT_TRUE(step_actor(p, m, s2, 0.0, 0.02, {0.0, 0.0}, {}, false, rng).self_activated);
}

TEST(Actor, ExpiresUnlessTriggeredWithinDeadline) {
  const auto p = quiet();
  const auto m = goal_model();
  auto s = init_actor(0.0);
  Rng rng(5);
  EXPECT_FALSE(step_actor(p, m, s, 1799.0, 0.02, {0.0, 0.0}, {}, false, rng).expired);
  EXPECT_TRUE(step_actor(p, m, s, 1800.5, 0.02, {0.0, 0.0}, {}, false, rng).expired);
  EXPECT_TRUE(step_actor(p, m, s, 1801.0, 0.02, {0.0, 0.0}, {}, true, rng).expired);  // stays expired
  auto s2 = init_actor(0.0);
  step_actor(p, m, s2, 10.0, 0.02, {0.0, 0.0}, {}, true, rng);
  EXPECT_FALSE(step_actor(p, m, s2, 5000.0, 0.02, {0.0, 0.0}, {}, false, rng).expired);
}

TEST(Actor, PositionParameterTracksGoalState) {
  const auto p = quiet();
  const auto m = goal_model(ActionKind::kPositionParameter);
  auto s = init_actor(0.0);
  Rng rng(6);
  // goal = s_g + 0.5 on axis 0 = 0.7; error 0.7 − 0.4 = 0.3 → V = 0.6.
  const auto o = step_actor(p, m, s, 0.0, 0.02, {0.4, 0.0}, {0.2, 9.0}, true, rng);
  EXPECT_NEAR(o.velocity[0], 0.6, 1e-12);
  EXPECT_THROW(step_actor(p, m, s, 0.02, 0.02, {0.4, 0.0}, {0.2}, true, rng), InputError);
}

TEST(Actor, BadInputChangesNothing) {
  const auto p = quiet();
  const auto m = goal_model();
  auto s = init_actor(0.0);
  Rng rng(7);
  EXPECT_THROW(step_actor(p, m, s, 0.0, 0.02, {0.0}, {}, true, rng), InputError);
  EXPECT_THROW(step_actor(p, m, s, 0.0, 0.02, {NAN, 0.0}, {}, true, rng), InputError);
  EXPECT_THROW(step_actor(p, m, s, NAN, 0.02, {0.0, 0.0}, {}, true, rng), InputError);
  EXPECT_THROW(step_actor(p, m, s, 0.0, 0.0, {0.0, 0.0}, {}, true, rng), InputError);
  EXPECT_FALSE(s.proven);
  EXPECT_FALSE(s.pursuing);
  auto bad = p;
  bad.gain = -1;
  EXPECT_THROW(step_actor(bad, m, s, 0.0, 0.02, {0.0, 0.0}, {}, true, rng), InputError);
  EXPECT_FALSE(s.proven);
}

}  // namespace
}  // namespace cog::pamet
