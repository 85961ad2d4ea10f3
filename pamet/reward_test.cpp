#include "pamet/reward.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

std::vector<double> steps(std::size_t n, std::vector<std::pair<std::size_t, double>> at) {
  std::vector<double> r(n, 0.0);
  for (auto [i, v] : at)
    for (std::size_t j = i; j < n; ++j) r[j] = v;
  return r;
}

TEST(Reward, StepOnsetsByHand) {
  RewardParams p;
  p.detrend = false;
  // 0 → 1 at 100, back to 0 at 200, 0 → 1 at 300. The 11-sample average starts rising
  // at filtered index 95, so the first slope above threshold is d[94].
  const auto r = steps(400, {{100, 1.0}, {200, 0.0}, {300, 1.0}});
  EXPECT_EQ(reward_events(p, r), (std::vector<std::size_t>{94, 294}));
}

TEST(Reward, RefractoryMergesCloseRises) {
  RewardParams p;
  p.detrend = false;
  const auto r = steps(300, {{100, 1.0}, {120, 2.0}});
  EXPECT_EQ(reward_events(p, r), (std::vector<std::size_t>{94}));  // 114 is within 1 s
  p.refractory_s = 0;
  EXPECT_EQ(reward_events(p, r), (std::vector<std::size_t>{94, 114}));
}

TEST(Reward, DetrendedStepStillFound) {
  RewardParams p;  // detrend on
  const auto r = steps(400, {{100, 1.0}, {200, 0.0}, {300, 1.0}});
  EXPECT_EQ(reward_events(p, r), (std::vector<std::size_t>{94, 294}));
  EXPECT_TRUE(reward_events(p, std::vector<double>(400, 3.0)).empty());
}

TEST(Reward, DetrendByHand) {
  const auto y = detrend_linear({0, 1, 0});
  EXPECT_NEAR(y[0], -1.0 / 3, 1e-12);
  EXPECT_NEAR(y[1], 2.0 / 3, 1e-12);
  EXPECT_NEAR(y[2], -1.0 / 3, 1e-12);
  for (double v : detrend_linear({1, 3, 5, 7})) EXPECT_NEAR(v, 0.0, 1e-12);
}

TEST(Reward, BadInputRefused) {
  RewardParams p;
  EXPECT_THROW(reward_events(p, {0, NAN, 1}), InputError);
  p.dt = 0;
  EXPECT_THROW(reward_events(p, {0, 1}), InputError);
  p.dt = 0.02;
  p.rise_threshold = -1;
  EXPECT_THROW(reward_events(p, {0, 1}), InputError);
}

}  // namespace
}  // namespace cog::pamet
