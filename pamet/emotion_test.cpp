#include "pamet/emotion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "pamet/age.hpp"

namespace cog::pamet {
namespace {

TEST(Emotion, LeakyIntegratorByHand) {
  const EmotionParams p;  // 40 Hz, τ = 2 s, gain 1/80
  EXPECT_NEAR(decay_factor(p), 0.9875778004938814, 1e-15);  // exp(−1/80)
  EmotionState s;
  EXPECT_DOUBLE_EQ(step_emotion(p, s, 1.0), 0.0125);
  EXPECT_NEAR(step_emotion(p, s, 1.0), 0.02484472250617352, 1e-15);
  for (int i = 0; i < 4000; ++i) step_emotion(p, s, 1.0);
  EXPECT_NEAR(s.r, 1.006263020799426, 1e-9);  // gain/(1 − λ)
  const double r0 = s.r;
  for (int i = 0; i < 80; ++i) step_emotion(p, s, 0.0);  // one time constant
  EXPECT_NEAR(s.r, r0 * std::exp(-1.0), 1e-12);
}

TEST(Emotion, InputsAndBadValues) {
  EXPECT_DOUBLE_EQ(happy_input({0, 0.5, 0, 0.25, 0, 1}), 1.75);
  EXPECT_THROW(happy_input({0, 0, 0}), InputError);
  EXPECT_THROW(happy_input({0, 0, 0, 0, 0, -1}), InputError);
  EXPECT_THROW(happy_input({0, 0, 0, 0, 0, NAN}), InputError);
  EXPECT_DOUBLE_EQ(sad_input({0.1, 0.2}, {0.5}), 0.8);
  EXPECT_THROW(sad_input({NAN}, {}), InputError);
  const EmotionParams p;
  EmotionState s{0.5};
  EXPECT_THROW(step_emotion(p, s, NAN), InputError);
  EXPECT_THROW(step_emotion(p, s, -1.0), InputError);
  EXPECT_DOUBLE_EQ(s.r, 0.5);
  EmotionParams bad;
  bad.tau_s = 0;
  EXPECT_THROW(step_emotion(bad, s, 1.0), InputError);
  EXPECT_DOUBLE_EQ(s.r, 0.5);
}

TEST(Age, WakeTable) {
  const auto& t = default_wake_ages();
  EXPECT_TRUE(is_awake(t, "proto-mover-modeller", 0.0));
  EXPECT_FALSE(is_awake(t, "proto-controller", 0.049));
  EXPECT_TRUE(is_awake(t, "proto-controller", 0.05));
  EXPECT_DOUBLE_EQ(wake_age(t, "proto-transform-modeller"), 0.1);
  EXPECT_THROW(wake_age(t, "proto-nothing"), InputError);
  EXPECT_THROW(is_awake(t, "proto-controller", -1.0), InputError);
  EXPECT_THROW(is_awake(t, "proto-controller", NAN), InputError);
  EXPECT_DOUBLE_EQ(0.05 * kSecondsPerDay, 4320.0);
}

}  // namespace
}  // namespace cog::pamet
