#include "pamet/trigger_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::pamet {
namespace {

TEST(TriggerModel, ActionIntervals) {
  const auto iv = action_intervals({false, true, true, false, true});
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_EQ(iv[0].onset, 1u);
  EXPECT_EQ(iv[0].end, 3u);
  EXPECT_EQ(iv[1].onset, 4u);
  EXPECT_EQ(iv[1].end, 5u);
}

TEST(TriggerModel, StimulusMaskByHand) {
  auto p = default_trigger_params(TriggerBasis::kActionOnset);
  p.reward.dt = 1.0;
  p.window_s = 2.0;
  const std::vector<ActionInterval> acts{{2, 6}};
  // Event 7 is associated with the action (1 s after its end); event 15 is spurious.
  const std::vector<std::size_t> ev{7, 15};
  const std::vector<int> assoc{0, -1};
  // Onset basis, lag 1: S_A = S_R = [3, 5); the spurious window [15 − 5 + 1, 13) has no S_A.
  auto m = stimulus_mask(p, 20, ev, acts, assoc, 5.0, 1.0);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(m[i], i == 3 || i == 4) << i;
  // A reward ends its window (the squeeze is not the cue of the action it rewards): with
  // a 4 s window S_R = [3, 7) stops at event 7 anyway; with the event at 4 it is [3, 4).
  p.window_s = 4.0;
  m = stimulus_mask(p, 20, ev, acts, assoc, 5.0, 1.0);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(m[i], i >= 3 && i < 7) << i;
  m = stimulus_mask(p, 20, {4, 15}, acts, assoc, 5.0, 1.0);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(m[i], i == 3) << i;
  p.window_s = 2.0;
  p.basis = TriggerBasis::kRewardCoincident;  // window [7 − 1, 8) around the associated reward
  m = stimulus_mask(p, 20, ev, acts, assoc, 5.0, -1.0);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(m[i], i == 6 || i == 7) << i;
}

// Like Fig. 7-8: a pointing actor runs for 2 s every 10 s; on every other run the trainer
// taps the outer finger 0.5–1.5 s after onset and squeezes 0.5 s after the action ends.
// Axis 0 (outer thumb) is noise; axis 1 (outer finger) carries the tap.
struct TBatch {
  std::vector<std::vector<double>> s;
  std::vector<bool> a;
  std::vector<double> r;
};
TBatch tap_batch(std::uint64_t seed, bool reward_after_action = true) {
  Rng rng(seed);
  TBatch b;
  const double dt = 0.02;
  double r = 0;
  for (int i = 0; i < 12000; ++i) {  // 240 s
    const double t = i * dt;
    const double ph = std::fmod(t, 10.0);
    const int k = static_cast<int>(t / 10.0);
    const bool act = ph >= 1.0 && ph < 3.0;
    const bool trained = k % 2 == 0;
    const bool tap = trained && ph >= 1.5 && ph < 2.5;
    const double squeeze_at = reward_after_action ? 3.5 : 7.0;
    const bool squeeze = trained && ph >= squeeze_at && ph < squeeze_at + 0.5;
    r = r * std::exp(-dt / 2.0) + (squeeze ? 0.05 : 0.0);
    b.s.push_back({0.3 * rng.uniform(), (tap ? 0.8 : 0.05) + 0.02 * rng.normal()});
    b.a.push_back(act);
    b.r.push_back(r);
  }
  return b;
}

TEST(TriggerModel, TapBeforeRewardBecomesStimulus) {
  const auto p = default_trigger_params(TriggerBasis::kActionOnset);
  const auto b = tap_batch(21);
  const auto an = analyse_trigger(p, b.s, b.a, b.r, "STATE.tactile", "_PCA/0x1");
  EXPECT_EQ(an.actions.size(), 24u);
  EXPECT_EQ(an.events.size(), 12u);
  EXPECT_EQ(an.rewarded_actions, 12u);
  for (int x : an.reward_action) EXPECT_GE(x, 0);
  EXPECT_NEAR(an.t_avg_s, 2.5, 0.2);  // onset at 1 s, squeeze at 3.5 s
  ASSERT_TRUE(an.model);
  const auto& m = *an.model;
  EXPECT_EQ(m.axes, (std::vector<bool>{false, true}));
  EXPECT_NEAR(m.lag_s, 0.5, 1e-9);  // the tap starts 0.5 s after onset
  EXPECT_NEAR(m.stimulus_g.mean[0], 0.8, 0.05);
  EXPECT_NEAR(m.background_g.mean[0], 0.05, 0.05);
  EXPECT_GT(m.p_t, 0.0);
  EXPECT_LT(m.p_t, 0.1);
  const TriggerParams tp;
  EXPECT_TRUE(evaluate_trigger(tp, m, m.background_g, {0.1, 0.8}).fire);
  EXPECT_FALSE(evaluate_trigger(tp, m, m.background_g, {0.1, 0.05}).fire);
  EXPECT_GT(evaluate_trigger(tp, m, m.background_g, {0.1, 0.8}).p_t, 0.5);
}

TEST(TriggerModel, RewardFarFromActionsDiscardsBatch) {
  const auto p = default_trigger_params(TriggerBasis::kActionOnset);
  const auto b = tap_batch(22, false);  // squeezes 4 s after the action ended (Fig. 7-19)
  const auto an = analyse_trigger(p, b.s, b.a, b.r, "STATE.tactile", "_PCA/0x1");
  EXPECT_EQ(an.events.size(), 12u);
  EXPECT_EQ(an.rewarded_actions, 0u);
  EXPECT_FALSE(an.model);
}

TEST(TriggerModel, RewardCoincidentBasis) {
  // Stimulus shown with the reward near the end of the action (§7.3).
  Rng rng(23);
  std::vector<std::vector<double>> s;
  std::vector<bool> a;
  std::vector<double> r;
  double rr = 0;
  for (int i = 0; i < 12000; ++i) {
    const double t = i * 0.02, ph = std::fmod(t, 10.0);
    const bool trained = static_cast<int>(t / 10.0) % 2 == 0;
    const bool ball = trained && ph >= 3.35 && ph < 4.4;
    rr = rr * std::exp(-0.02 / 2.0) + (trained && ph >= 3.5 && ph < 4.0 ? 0.05 : 0.0);
    s.push_back({(ball ? 0.9 : 0.3) + 0.05 * rng.normal(), rng.uniform()});
    a.push_back(ph >= 1.0 && ph < 3.0);
    r.push_back(rr);
  }
  const auto p = default_trigger_params(TriggerBasis::kRewardCoincident);
  const auto an = analyse_trigger(p, s, a, r, "STATE.features", "_PCA/0x2");
  ASSERT_TRUE(an.model);
  EXPECT_EQ(an.model->axes, (std::vector<bool>{true, false}));
  EXPECT_NEAR(an.model->stimulus_g.mean[0], 0.9, 0.08);
}

// A model on one axis: stimulus N(mt, vt), background N(mf, vf), prior p_t.
TriggerModel one_axis(double mt, double vt, double mf, double vf, double p_t) {
  TriggerModel m;
  m.stimulus = "s";
  m.actor = "a";
  m.axes = {true};
  m.area = {0.5};
  m.stimulus_g = {{mt}, {vt}};
  m.background_g = {{mf}, {vf}};
  m.p_t = p_t;
  return m;
}

TEST(TriggerModel, CriterionByHand) {
  TriggerModel m = one_axis(1.0, 0.25, 0.0, 1.0, 0.2);
  const TriggerParams p;
  // log p(1|T) − log p(1|F) = −½ln ¼ + ½ = 1.193147; + ln(0.2/0.8) = −0.193147.
  auto e = evaluate_trigger(p, m, m.background_g, {1.0});
  EXPECT_NEAR(e.log_ratio, -0.19314718055994518, 1e-12);
  EXPECT_NEAR(e.p_t, 0.45186276187760616, 1e-12);
  EXPECT_FALSE(e.fire);
  m.p_t = 0.5;
  e = evaluate_trigger(p, m, m.background_g, {1.0});
  EXPECT_NEAR(e.log_ratio, 1.1931471805599454, 1e-12);
  EXPECT_NEAR(e.p_t, 0.7673034623811015, 1e-12);
  EXPECT_TRUE(e.fire);
  auto strict = p;
  strict.lambda = 2.0;
  EXPECT_FALSE(evaluate_trigger(strict, m, m.background_g, {1.0}).fire);
}

TEST(TriggerModel, BoundedCriterionClosesTheFiringRegion) {
  // A stimulus broader than its background (σ_T 0.2, σ_F 0.1): raw, the log ratio
  // −½ln(0.04) − (s − 0.7)²/0.08 + ½ln(0.01) + (s − 0.4)²/0.02 grows without bound as s
  // leaves the background, so s = 0 (far from the stimulus at 0.7) fires. Bounded, the
  // background's variance is raised to 0.04 and the ratio is linear with one boundary:
  // −(s − 0.7)²/0.08 + (s − 0.4)²/0.08 = (0.6 s − 0.33)/0.08 > 0 ⇔ s > 0.55.
  const TriggerModel m = one_axis(0.7, 0.04, 0.4, 0.01, 0.5);
  const TriggerParams raw;  // the default: the thesis' criterion
  ASSERT_FALSE(raw.bounded);
  TriggerParams bounded;
  bounded.bounded = true;
  const double raw_at_0 = -0.5 * std::log(0.04) - 0.49 / 0.08 + 0.5 * std::log(0.01) + 0.16 / 0.02;
  EXPECT_NEAR(evaluate_trigger(raw, m, m.background_g, {0.0}).log_ratio, raw_at_0, 1e-12);
  EXPECT_TRUE(evaluate_trigger(raw, m, m.background_g, {0.0}).fire);
  EXPECT_NEAR(evaluate_trigger(bounded, m, m.background_g, {0.0}).log_ratio, -0.33 / 0.08, 1e-12);
  EXPECT_FALSE(evaluate_trigger(bounded, m, m.background_g, {0.0}).fire);
  EXPECT_FALSE(evaluate_trigger(bounded, m, m.background_g, {0.54}).fire);
  EXPECT_TRUE(evaluate_trigger(bounded, m, m.background_g, {0.56}).fire);
  EXPECT_TRUE(evaluate_trigger(bounded, m, m.background_g, {0.7}).fire);
  // A background already broader than the stimulus is left as it is.
  const auto wide = effective_background(m, DiagGaussian{{0.4}, {0.09}}, true);
  EXPECT_DOUBLE_EQ(wide.var[0], 0.09);
  EXPECT_DOUBLE_EQ(effective_background(m, m.background_g, true).var[0], 0.04);
  EXPECT_DOUBLE_EQ(effective_background(m, m.background_g, false).var[0], 0.01);
  EXPECT_THROW(effective_background(m, DiagGaussian{{0.4, 0.1}, {0.01, 0.01}}, true), InputError);
}

TEST(TriggerModel, BackgroundHalfLife) {
  TriggerModel m;
  m.stimulus = "s";
  m.actor = "a";
  m.axes = {false, true};
  m.area = {0.0, 0.5};
  m.stimulus_g = {{1.0}, {0.25}};
  m.background_g = {{0.0}, {1.0}};
  m.p_t = 0.1;
  TriggerParams p;
  auto st = init_trigger(m);
  // dt = one half-life → weight ½: μ = 1, σ² = ½(1 + ½·4) = 1.5.
  step_trigger(p, m, st, {123.0, 2.0}, 300.0);
  EXPECT_DOUBLE_EQ(st.background.mean[0], 1.0);
  EXPECT_DOUBLE_EQ(st.background.var[0], 1.5);
  // Bad input: background unchanged.
  EXPECT_THROW(step_trigger(p, m, st, {0.0, NAN}, 0.02), InputError);
  EXPECT_THROW(step_trigger(p, m, st, {0.0}, 0.02), InputError);
  EXPECT_THROW(step_trigger(p, m, st, {0.0, 1.0}, 0.0), InputError);
  EXPECT_DOUBLE_EQ(st.background.mean[0], 1.0);
  EXPECT_DOUBLE_EQ(st.background.var[0], 1.5);
}

TEST(TriggerModel, HabituatesWhenStimulusBecomesFrequent) {
  const auto p0 = default_trigger_params(TriggerBasis::kActionOnset);
  const auto b = tap_batch(24);
  const auto m = *analyse_trigger(p0, b.s, b.a, b.r, "STATE.tactile", "x").model;
  TriggerParams p;
  auto st = init_trigger(m);
  EXPECT_TRUE(step_trigger(p, m, st, {0.0, 0.8}, 0.02).fire);
  for (int i = 0; i < 100000; ++i) step_trigger(p, m, st, {0.0, 0.8}, 0.02);  // 2000 s of constant touch
  EXPECT_NEAR(st.background.mean[0], 0.8, 0.01);
  EXPECT_LT(evaluate_trigger(p, m, st.background, {0.0, 0.8}).p_t, 0.5);
}

TEST(TriggerModel, RefineSimilarModels) {
  TriggerModel a;
  a.stimulus = "s";
  a.actor = "x";
  a.axes = {true};
  a.area = {0.4};
  a.stimulus_g = {{0.8}, {0.01}};
  a.background_g = {{0.1}, {0.02}};
  a.p_t = 0.04;
  TriggerModellerParams p;
  TriggerModellerState st;
  EXPECT_FALSE(incorporate(p, st, a).merged);
  auto b = a;
  b.stimulus_g = {{0.9}, {0.03}};  // Δμ 0.1, σ̄ = √0.02 = 0.141 → 0.707σ
  b.p_t = 0.06;
  const auto d = incorporate(p, st, b);
  EXPECT_TRUE(d.merged);
  EXPECT_EQ(d.id, 1u);
  EXPECT_NEAR(st.models[0].stimulus_g.mean[0], 0.85, 1e-12);
  EXPECT_NEAR(st.models[0].stimulus_g.var[0], 0.02, 1e-12);
  EXPECT_NEAR(st.models[0].p_t, 0.05, 1e-12);
  auto c = a;
  c.actor = "other";
  EXPECT_FALSE(incorporate(p, st, c).merged);
  EXPECT_EQ(st.models.size(), 2u);
  auto bad = a;
  bad.stimulus_g.var = {0.0};
  EXPECT_THROW(incorporate(p, st, bad), InputError);
  bad = a;
  bad.p_t = 1.5;
  EXPECT_THROW(incorporate(p, st, bad), InputError);
  EXPECT_EQ(st.models.size(), 2u);
  EXPECT_NEAR(st.models[0].stimulus_g.mean[0], 0.85, 1e-12);
}

TEST(TriggerModel, BatchRecorder) {
  auto p = default_trigger_params(TriggerBasis::kActionOnset);
  p.batch_s = 0.04;
  TriggerBatch b;
  EXPECT_FALSE(record_trigger_sample(p, b, {0.1, 0.2}, false, 0.0));
  EXPECT_THROW(record_trigger_sample(p, b, {0.1}, true, 0.0), InputError);
  EXPECT_THROW(record_trigger_sample(p, b, {0.1, NAN}, true, 0.0), InputError);
  EXPECT_THROW(record_trigger_sample(p, b, {0.1, 0.2}, true, INFINITY), InputError);
  auto bad = p;
  bad.batch_s = 0;
  EXPECT_THROW(record_trigger_sample(bad, b, {0.1, 0.2}, true, 0.0), InputError);
  EXPECT_EQ(b.s.size(), 1u);
  EXPECT_TRUE(record_trigger_sample(p, b, {0.3, 0.4}, true, 0.2));
  EXPECT_EQ(b.active, (std::vector<bool>{false, true}));
}

TEST(TriggerModel, BadBatchesRefused) {
  const auto p = default_trigger_params(TriggerBasis::kActionOnset);
  EXPECT_THROW(analyse_trigger(p, {{1}, {2}}, {true}, {0, 0}, "s", "a"), InputError);
  EXPECT_THROW(analyse_trigger(p, {{1}, {2, 3}}, {true, false}, {0, 0}, "s", "a"), InputError);
  EXPECT_THROW(analyse_trigger(p, {{1}, {NAN}}, {true, false}, {0, 0}, "s", "a"), InputError);
  EXPECT_THROW(analyse_trigger(p, {{1}, {2}}, {true, false}, {0, INFINITY}, "s", "a"), InputError);
  EXPECT_THROW(analyse_trigger(p, {}, {}, {}, "s", "a"), InputError);
  auto bad = p;
  bad.lag_max_s = -5;
  EXPECT_THROW(analyse_trigger(bad, {{1}}, {true}, {0}, "s", "a"), InputError);
}

}  // namespace
}  // namespace cog::pamet
