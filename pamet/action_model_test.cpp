#include "pamet/action_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::pamet {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 120 s at 50 Hz: axis 0 sweeps 0.5 ± 0.4 with a 20 s period, axis 1 is noise; a
// squeeze (leaky reward) arrives at every peak of axis 0 (t = 5 + 20k).
struct Batch {
  std::vector<std::vector<double>> s;
  std::vector<double> r;
};
Batch pointing_batch(std::uint64_t seed, double phase_s = 0.0) {
  Rng rng(seed);
  Batch b;
  const double dt = 0.02;
  for (int i = 0; i < 6000; ++i) {
    const double t = i * dt;
    b.s.push_back({0.5 + 0.4 * std::sin(2 * kPi * (t - phase_s) / 20), rng.uniform()});
    double r = 0;
    for (int k = 0; k < 6; ++k) {
      const double tk = 5 + 20 * k + phase_s;
      if (t >= tk) r += std::exp(-(t - tk) / 2.0);
    }
    b.r.push_back(r);
  }
  return b;
}

TEST(ActionModel, RewardedPostureFound) {
  ActionModellerParams p;
  const auto b = pointing_batch(11);
  const auto a = analyse_position_constant(p, b.s, b.r, "STATE.hand");
  EXPECT_EQ(a.events.size(), 6u);
  ASSERT_TRUE(a.model);
  const auto& m = *a.model;
  EXPECT_EQ(m.axes, (std::vector<bool>{true, false}));
  EXPECT_GT(m.area[0], 0.1);
  EXPECT_LT(m.area[1], 0.1);
  // T windows cover the second before each peak (shifted by the smoothing): s₀ ≈ 0.89.
  EXPECT_NEAR(m.rewarded.mean[0], 0.89, 0.02);
  EXPECT_LT(m.rewarded.var[0], 0.001);
  EXPECT_NEAR(m.unrewarded.mean[0], 0.5, 0.05);
  const auto g = goal_offset(m);
  EXPECT_DOUBLE_EQ(g[0], m.rewarded.mean[0]);
  EXPECT_DOUBLE_EQ(g[1], 0.0);
}

TEST(ActionModel, UncorrelatedRewardGivesNoModel) {
  ActionModellerParams p;
  auto b = pointing_batch(12);
  Rng rng(13);
  for (auto& row : b.s) row[0] = rng.uniform();  // the state no longer follows the reward
  const auto a = analyse_position_constant(p, b.s, b.r, "STATE.hand");
  EXPECT_FALSE(a.model);
  EXPECT_FALSE(a.relevance.any());
  std::vector<double> none(b.r.size(), 0.0);
  EXPECT_FALSE(analyse_position_constant(p, b.s, none, "STATE.hand").model);
}

TEST(ActionModel, PositionParameterModelsTheError) {
  ActionModellerParams p;
  const auto b = pointing_batch(14);
  Rng rng(15);
  std::vector<std::vector<double>> sc, sg;
  for (const auto& row : b.s) {
    const double g0 = rng.uniform(-1, 1), g1 = rng.uniform(-1, 1);
    sg.push_back({g0, g1});
    sc.push_back({g0 + row[0], g1 + row[1]});
  }
  const auto a = analyse_position_parameter(p, sc, sg, b.r, "STATE.arm", "STATE.gaze");
  ASSERT_TRUE(a.model);
  EXPECT_EQ(a.model->kind, ActionKind::kPositionParameter);
  EXPECT_EQ(a.model->goal_state, "STATE.gaze");
  EXPECT_EQ(a.model->axes, (std::vector<bool>{true, false}));
  EXPECT_NEAR(a.model->rewarded.mean[0], 0.89, 0.02);
}

ActionModel one_axis(double mean, double var) {
  ActionModel m;
  m.state = "STATE.hand";
  m.axes = {true};
  m.area = {0.5};
  m.rewarded = {{mean}, {var}};
  m.unrewarded = {{0.0}, {1.0}};
  return m;
}

TEST(ActionModel, DistanceAndMergeByHand) {
  // Δμ = 1.2, σ̄² = (1 + 0.44)/2 = 0.72 → 1.2/√0.72 = 1.4142 < 1.5.
  const auto a = one_axis(0.0, 1.0), b = one_axis(1.2, 0.44);
  EXPECT_NEAR(model_distance(a, b), 1.2 / std::sqrt(0.72), 1e-12);
  auto m = a;
  merge_into(m, b);
  EXPECT_DOUBLE_EQ(m.rewarded.mean[0], 0.6);
  EXPECT_DOUBLE_EQ(m.rewarded.var[0], 0.72);
  EXPECT_EQ(m.merges, 1u);
  auto other = b;
  other.axes = {true, false};
  other.area = {0.5, 0.0};
  EXPECT_TRUE(std::isinf(model_distance(a, other)));
  EXPECT_THROW(merge_into(m, other), InputError);
}

// Models on different axes of one state are compared on the axes both claim; the blend
// keeps an axis only one claims when its averaged CDF area is still above the threshold.
TEST(ActionModel, ModelsOnDifferentAxesCompareOnSharedAxes) {
  ActionModel a;  // claims axes 0 and 1 (areas 0.5, 0.3)
  a.state = "STATE.arm";
  a.axes = {true, true, false};
  a.area = {0.5, 0.3, 0.02};
  a.rewarded = {{0.7, 0.2}, {0.01, 0.04}};
  a.unrewarded = {{0.0, 0.0}, {0.1, 0.1}};
  ActionModel b;  // claims axes 0 and 2 (areas 0.3, 0.4); axis 1's area 0.06
  b.state = "STATE.arm";
  b.axes = {true, false, true};
  b.area = {0.3, 0.06, 0.4};
  b.rewarded = {{0.8, -0.5}, {0.03, 0.02}};
  b.unrewarded = {{0.1, 0.0}, {0.1, 0.2}};
  // Shared axis 0: Δμ = 0.1, σ̄² = 0.02 → 0.1/√0.02 = 0.7071.
  EXPECT_NEAR(model_distance(a, b), 0.1 / std::sqrt(0.02), 1e-12);
  auto m = a;
  merge_into(m, b, 0.1);
  // Areas averaged: 0.4, 0.18, 0.21 → all three axes stay claimed.
  EXPECT_EQ(m.axes, (std::vector<bool>{true, true, true}));
  EXPECT_DOUBLE_EQ(m.area[1], 0.18);
  ASSERT_EQ(m.rewarded.mean.size(), 3u);
  EXPECT_DOUBLE_EQ(m.rewarded.mean[0], 0.75);   // averaged on the shared axis
  EXPECT_DOUBLE_EQ(m.rewarded.var[0], 0.02);
  EXPECT_DOUBLE_EQ(m.rewarded.mean[1], 0.2);    // a's own axis: a's values
  EXPECT_DOUBLE_EQ(m.rewarded.mean[2], -0.5);   // b's own axis: b's values
  EXPECT_DOUBLE_EQ(m.unrewarded.var[2], 0.2);
  // With a stricter threshold axis 1 (0.18) and axis 2 (0.21) drop out of the blend.
  m = a;
  merge_into(m, b, 0.25);
  EXPECT_EQ(m.axes, (std::vector<bool>{true, false, false}));
  EXPECT_EQ(m.rewarded.mean.size(), 1u);
  EXPECT_NO_THROW(validate(m));
  // No shared axis: not comparable.
  auto c = b;
  c.axes = {false, false, true};
  c.rewarded = {{-0.5}, {0.02}};
  c.unrewarded = {{0.0}, {0.2}};
  auto d = a;
  d.axes = {false, true, false};
  d.rewarded = {{0.2}, {0.04}};
  d.unrewarded = {{0.0}, {0.1}};
  EXPECT_TRUE(std::isinf(model_distance(d, c)));
  EXPECT_THROW(merge_into(d, c), InputError);
}

TEST(ActionModel, IncorporateMergesOrRegisters) {
  ActionModellerParams p;
  ActionModellerState st;
  auto d = incorporate(p, st, one_axis(0.0, 1.0));
  EXPECT_FALSE(d.merged);
  EXPECT_EQ(d.id, 1u);
  d = incorporate(p, st, one_axis(1.2, 0.44));  // within 1.5σ: refine model 1
  EXPECT_TRUE(d.merged);
  EXPECT_EQ(d.id, 1u);
  EXPECT_DOUBLE_EQ(st.models[0].rewarded.mean[0], 0.6);
  d = incorporate(p, st, one_axis(5.0, 0.1));  // far: new model, new actor
  EXPECT_FALSE(d.merged);
  EXPECT_EQ(d.id, 2u);
  EXPECT_EQ(d.index, 1u);
  EXPECT_EQ(st.models.size(), 2u);
  auto bad = one_axis(0.0, -1.0);
  EXPECT_THROW(incorporate(p, st, bad), InputError);
  EXPECT_EQ(st.models.size(), 2u);
  EXPECT_DOUBLE_EQ(st.models[0].rewarded.mean[0], 0.6);
}

// §7.3 "Shaping" (Fig. 7-20): each session the trainer holds the arm a little higher
// before rewarding; the modeller refines the one model instead of making new ones.
TEST(ActionModel, ShapingRefinesOneModel) {
  ActionModellerParams p;
  ActionModellerState st;
  Rng rng(16);
  std::vector<double> means;
  for (int session = 0; session < 5; ++session) {
    const double target = 0.8 + 0.02 * session;  // "stretched a little bit higher" (< ¾σ a step)
    std::vector<std::vector<double>> s;
    std::vector<double> r;
    double rr = 0, x = 0;
    for (int i = 0; i < 6000; ++i) {
      const double ph = std::fmod(i * 0.02, 12.0);
      const bool held = ph >= 8.0 && ph < 10.0;
      x = held ? target + 0.03 * rng.normal() : std::clamp(x + 0.03 * rng.normal(), -0.5, 0.5);
      rr = rr * std::exp(-0.02 / 2.0) + (ph >= 10.0 && ph < 10.5 ? 0.05 : 0.0);
      s.push_back({x});
      r.push_back(rr);
    }
    const auto a = analyse_position_constant(p, s, r, "STATE.arm");
    ASSERT_TRUE(a.model) << "session " << session;
    const auto d = incorporate(p, st, *a.model);
    EXPECT_EQ(d.merged, session > 0) << "session " << session;
    EXPECT_EQ(d.id, 1u);
    means.push_back(st.models[0].rewarded.mean[0]);
  }
  EXPECT_EQ(st.models.size(), 1u);
  EXPECT_EQ(st.models[0].merges, 4u);
  for (std::size_t i = 1; i < means.size(); ++i) EXPECT_GT(means[i], means[i - 1]);
  EXPECT_NEAR(means[0], 0.8, 0.03);
}

// pointing_batch's rewards over a state that wanders on its own (a slow random walk, as
// the arm babbles while the hand is squeezed, or the resting hand drifts).
Batch wandering_batch(std::uint64_t seed) {
  auto b = pointing_batch(seed);
  Rng rng(100 + seed);
  double x = 0.5;
  for (auto& row : b.s) {
    x = std::clamp(x + 0.02 * rng.normal(), 0.0, 1.0);
    row[0] = x;
  }
  return b;
}

TEST(ActionModel, ChanceTestTellsAPostureFromWhereAWanderingStateHappenedToBe) {
  ActionModellerParams p;
  const auto held = analyse_position_constant(p, pointing_batch(11).s, pointing_batch(11).r, "STATE.hand");
  ASSERT_TRUE(held.model);
  EXPECT_FALSE(held.by_chance);
  EXPECT_GT(held.claimed_area, held.chance_mean + p.chance_z * held.chance_sd);
  // The same rewards over a state that wanders on its own (a slow random walk, as the arm
  // babbles while the hand is squeezed): any model it gives is marked by_chance.
  int flagged = 0, models = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto b = wandering_batch(seed);
    const auto a = analyse_position_constant(p, b.s, b.r, "STATE.hand");
    models += a.model ? 1 : 0;
    flagged += a.model && a.by_chance ? 1 : 0;
  }
  EXPECT_GT(models, 0);  // the bare area test alone is fooled
  EXPECT_EQ(flagged, models);
}

// A state that wanders on its own (the resting hand's drift while the arm is guided and
// squeezed) is mostly not even refine_z above chance: it may not refine a model either
// (the area of such a state is drawn as the chance windows' are: above mean + 1 σ about
// one time in six). The held posture beats refine_z as it beats chance_z.
TEST(ActionModel, AWanderingStateMostlyRefinesNothing) {
  ActionModellerParams p;
  p.refine_z = 1;
  const auto held = analyse_position_constant(p, pointing_batch(11).s, pointing_batch(11).r, "STATE.hand");
  EXPECT_FALSE(held.below_refine);
  int below = 0, models = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto b = wandering_batch(seed);
    const auto a = analyse_position_constant(p, b.s, b.r, "STATE.hand");
    if (!a.model) continue;
    ++models;
    below += a.below_refine ? 1 : 0;
  }
  ASSERT_GT(models, 0);
  EXPECT_GE(4 * below, 3 * models) << below << " of " << models;
  p.refine_z = -1;
  EXPECT_THROW(validate(p), InputError);
}

TEST(ActionModel, BatchWaitsForRewardEvents) {
  ActionModellerParams p;
  p.batch_s = 0.1;
  p.max_batch_s = 4.0;
  p.min_events = 1;
  ActionBatch b;
  int n = 0;
  while (!record_action_sample(p, b, {0.0}, {}, 0.0)) ++n;  // no reward: closes at max_batch_s
  EXPECT_EQ(n + 1, 200);
  b = {};
  n = 0;
  while (!record_action_sample(p, b, {0.0}, {}, n >= 60 ? 1.0 : 0.0)) ++n;  // a squeeze at 1.2 s
  EXPECT_LT(n + 1, 200);
  EXPECT_GE(n + 1, 61);
  p.max_batch_s = 0.05;
  EXPECT_THROW(validate(p), InputError);
}

TEST(ActionModel, BatchRecorder) {
  ActionModellerParams p;
  p.batch_s = 0.06;  // three samples at 50 Hz
  p.min_events = 0;  // close at batch_s
  ActionBatch b;
  EXPECT_FALSE(record_action_sample(p, b, {1.0}, {}, 0.0));
  EXPECT_FALSE(record_action_sample(p, b, {2.0}, {}, 0.5));
  EXPECT_THROW(record_action_sample(p, b, {1.0, 2.0}, {}, 0.0), InputError);
  EXPECT_THROW(record_action_sample(p, b, {NAN}, {}, 0.0), InputError);
  EXPECT_THROW(record_action_sample(p, b, {1.0}, {}, NAN), InputError);
  EXPECT_THROW(record_action_sample(p, b, {1.0}, {2.0}, 0.0), InputError);  // goal appears mid-batch
  EXPECT_EQ(b.s.size(), 2u);
  EXPECT_TRUE(record_action_sample(p, b, {3.0}, {}, 1.0));
  EXPECT_EQ(b.r, (std::vector<double>{0.0, 0.5, 1.0}));
}

TEST(ActionModel, BadBatchesRefused) {
  ActionModellerParams p;
  EXPECT_THROW(analyse_position_constant(p, {{1}, {2}}, {0}, "s"), InputError);
  EXPECT_THROW(analyse_position_constant(p, {{1}, {2, 3}}, {0, 0}, "s"), InputError);
  EXPECT_THROW(analyse_position_constant(p, {{1}, {NAN}}, {0, 0}, "s"), InputError);
  EXPECT_THROW(analyse_position_constant(p, {{1}, {2}}, {0, NAN}, "s"), InputError);
  EXPECT_THROW(analyse_position_parameter(p, {{1}, {2}}, {{1, 2}, {2, 3}}, {0, 0}, "s", "g"), InputError);
  p.window_s = 0;
  EXPECT_THROW(analyse_position_constant(p, {{1}, {2}}, {0, 0}, "s"), InputError);
}

}  // namespace
}  // namespace cog::pamet
