#include "pamet/mover_modeller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::pamet {
namespace {

TEST(MoverModeller, RegressionByHand) {
  MoverModellerParams p;
  p.dt = 1.0;
  p.smooth_half = 0;
  p.drop_tail = 0;
  p.min_pairs = 1;
  p.saturation_margin = 0;  // every pair counts
  // Axis 0: x = 0,1,3,6 → v = 1,2,3 with A = 1,2,3: m = 14/14 = 1, R² = 14²/(14·14) = 1.
  // Axis 1: x = 0,1,0,1 → v = 1,−1,1: Σ vA = 2, Σ v² = 3: m = 2/14, R² = 4/(3·14).
  const MoverEpisode e{{{0, 0}, {1, 1}, {3, 0}, {6, 1}}, {1, 1, 2, 3}};
  const auto r = regress_mover(p, {e});
  EXPECT_EQ(r.pairs, 3u);
  EXPECT_NEAR(r.m[0], 1.0, 1e-12);
  EXPECT_NEAR(r.r2[0], 1.0, 1e-12);
  EXPECT_NEAR(r.m[1], 2.0 / 14, 1e-12);
  EXPECT_NEAR(r.r2[1], 4.0 / 42, 1e-12);

  p.r2_threshold = 0.05;
  p.r2_relative = 0.2;  // 0.095 < 0.2·1: axis 1 dropped by the relative threshold
  auto m = analyse_mover(p, {e}, "E+", "STATE.arm");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->axes, (std::vector<bool>{true, false}));
  EXPECT_DOUBLE_EQ(m->m[1], 0.0);
  EXPECT_EQ(m->mover, "E+");
  p.r2_relative = 0.05;
  m = analyse_mover(p, {e}, "E+", "STATE.arm");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->axes, (std::vector<bool>{true, true}));
  p.r2_threshold = 0.4;  // absolute threshold drops axis 1
  m = analyse_mover(p, {e}, "E+", "STATE.arm");
  EXPECT_EQ(m->axes, (std::vector<bool>{true, false}));
}

TEST(MoverModeller, LeavesOutPairsOnAnAxisStop) {
  MoverModellerParams p;
  p.dt = 1.0;
  p.smooth_half = 0;
  p.drop_tail = 0;
  p.min_pairs = 1;
  // The joint moves at 1/s under A = 1 until its stop at 3, then stays there while A = 1
  // goes on: pairs (state, v) = (1,1), (2,1), (3,1), (3,0), (3,0), (3,0).
  const MoverEpisode e{{{0}, {1}, {2}, {3}, {3}, {3}, {3}}, {1, 1, 1, 1, 1, 1, 1}};
  p.saturation_margin = 0;  // all six: m = 3/6, R² = 3²/(3·6)
  auto r = regress_mover(p, {e});
  EXPECT_NEAR(r.m[0], 0.5, 1e-12);
  EXPECT_NEAR(r.r2[0], 0.5, 1e-12);
  // Observed range [1, 3], band 0.02·2 = 0.04: the pairs at 1 and at 3 are left out, the
  // one at 2 remains: m = 1, R² = 1.
  p.saturation_margin = 0.02;
  r = regress_mover(p, {e});
  EXPECT_EQ(r.pairs, 6u);
  EXPECT_NEAR(r.m[0], 1.0, 1e-12);
  EXPECT_NEAR(r.r2[0], 1.0, 1e-12);
  p.saturation_margin = 0.5;
  EXPECT_THROW(regress_mover(p, {e}), InputError);
  p.saturation_margin = -0.1;
  EXPECT_THROW(regress_mover(p, {e}), InputError);
}

TEST(MoverModeller, DropsFilterTails) {
  MoverModellerParams p;
  p.dt = 1.0;
  p.smooth_half = 1;
  p.drop_tail = 1;
  const MoverEpisode e{{{0}, {1}, {2}, {3}, {4}, {5}, {6}, {7}}, {10, 11, 12, 13, 14, 15, 16, 17}};
  std::vector<std::vector<double>> v;
  std::vector<double> a;
  episode_pairs(p, e, v, a);
  // 8 samples → 6 filtered → 5 velocities → 3 after dropping one at each end,
  // velocity j ↔ input sample j + h + 1, so A = 13, 14, 15.
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a, (std::vector<double>{13, 14, 15}));
  for (const auto& r : v) EXPECT_NEAR(r[0], 1.0, 1e-12);
}

// Synthetic data like Fig. 7-2/7-4: the elbow moves with the mover's activation, the
// thumb is pushed around by other (unobserved) movers.
std::vector<MoverEpisode> elbow_episodes(std::uint64_t seed, double elbow_gain) {
  Rng rng(seed);
  std::vector<MoverEpisode> eps;
  double elbow = 0, thumb = 0;
  for (int k = 0; k < 80; ++k) {
    MoverEpisode e;
    const double level = rng.uniform(-1, 1);
    const int n = 50 + static_cast<int>(rng.below(100));
    double thumb_v = rng.uniform(-0.03, 0.03);
    for (int i = 0; i < n; ++i) {
      if (rng.uniform() < 0.02) thumb_v = rng.uniform(-0.03, 0.03);
      elbow += 0.02 * (elbow_gain * level) + 0.0003 * rng.normal();
      thumb += 0.02 * thumb_v + 0.0003 * rng.normal();
      e.state.push_back({elbow, thumb});
      e.activation.push_back(level);
    }
    eps.push_back(std::move(e));
  }
  return eps;
}

TEST(MoverModeller, ElbowClaimedThumbNot) {
  MoverModellerParams p;
  const auto eps = elbow_episodes(7, 0.02);
  const auto r = regress_mover(p, eps);
  EXPECT_GT(r.r2[0], 0.8);
  EXPECT_LT(r.r2[1], 0.2);
  EXPECT_NEAR(r.m[0], 0.02, 0.002);
  const auto m = analyse_mover(p, eps, "E+", "STATE.arm");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->axes, (std::vector<bool>{true, false}));
  EXPECT_NEAR(m->m[0], 0.02, 0.002);
  EXPECT_NO_THROW(validate(*m));
}

TEST(MoverModeller, NoModelWhenMoverDoesNothing) {
  MoverModellerParams p;
  EXPECT_FALSE(analyse_mover(p, elbow_episodes(8, 0.0), "E+", "STATE.arm"));
  EXPECT_FALSE(analyse_mover(p, {}, "E+", "STATE.arm"));
}

TEST(MoverModeller, GivesUpAfterMaxBatches) {
  MoverModellerParams p;
  p.max_batches = 2;
  MoverModellerState st;
  st.episodes = elbow_episodes(9, 0.0);  // a mover that does nothing
  auto r = analyse_mover_batch(p, st, "E+", "s");
  EXPECT_FALSE(r.model);
  EXPECT_FALSE(r.give_up);
  EXPECT_TRUE(st.episodes.empty());
  st.episodes = elbow_episodes(10, 0.0);
  r = analyse_mover_batch(p, st, "E+", "s");
  EXPECT_TRUE(r.give_up);
  st = MoverModellerState{};
  st.episodes = elbow_episodes(11, 0.02);
  r = analyse_mover_batch(p, st, "E+", "s");
  ASSERT_TRUE(r.model);
  EXPECT_FALSE(r.give_up);
  EXPECT_EQ(st.batches_tried, 0);
  st.episodes = {MoverEpisode{{{0}, {1}}, {1}}};  // malformed: refused, batch kept
  EXPECT_THROW(analyse_mover_batch(p, st, "E+", "s"), InputError);
  EXPECT_EQ(st.episodes.size(), 1u);
}

TEST(MoverModeller, RecorderSplitsEpisodesOnSilence) {
  MoverModellerParams p;
  p.batch_s = 0.1;
  MoverModellerState st;
  EXPECT_FALSE(record_mover_sample(p, st, 0.5, {1, 2}));
  EXPECT_FALSE(record_mover_sample(p, st, 0.5, {1, 2}));
  EXPECT_FALSE(record_mover_sample(p, st, std::nullopt, {1, 2}));
  ASSERT_EQ(st.episodes.size(), 1u);
  EXPECT_EQ(st.episodes[0].activation.size(), 2u);
  EXPECT_NEAR(st.collected_s, 0.04, 1e-12);
  for (int i = 0; i < 3; ++i) record_mover_sample(p, st, 1.0, {1, 2});
  EXPECT_TRUE(record_mover_sample(p, st, std::nullopt, {1, 2}));
  EXPECT_THROW(record_mover_sample(p, st, 1.0, {1, 2, 3}), InputError);
  EXPECT_THROW(record_mover_sample(p, st, NAN, {1, 2}), InputError);
  EXPECT_THROW(record_mover_sample(p, st, 1.0, {1, NAN}), InputError);
  EXPECT_EQ(st.episodes.size(), 2u);
  EXPECT_TRUE(st.current_a.empty());
}

TEST(MoverModeller, BadEpisodesRefused) {
  MoverModellerParams p;
  EXPECT_THROW(regress_mover(p, {MoverEpisode{{{0}, {1}}, {1}}}), InputError);
  EXPECT_THROW(regress_mover(p, {MoverEpisode{{{0}, {1, 2}}, {1, 1}}}), InputError);
  EXPECT_THROW(regress_mover(p, {MoverEpisode{{{0}, {1}}, {1, NAN}}}), InputError);
  p.dt = 0;
  EXPECT_THROW(regress_mover(p, {}), InputError);
  MoverModel bad{"E+", "s", {1.0}, {1.5}, {true}};
  EXPECT_THROW(validate(bad), InputError);
}

}  // namespace
}  // namespace cog::pamet
