#include "pamet/transform_cv.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

SampleSet grid(int n) {
  SampleSet s;
  for (int i = 0; i < n; ++i) add_sample(s, {static_cast<double>(i)}, {10.0 + i, 20.0 + i});
  return s;
}

TEST(TransformCv, JunkReplacesExactlyTheShare) {
  for (double share : {0.0, 0.25, 0.8, 1.0}) {
    auto s = grid(200);
    const auto clean = s;
    std::vector<double> t(200);
    for (int i = 0; i < 200; ++i) t[i] = i / 30.0;
    Rng rng(3);
    const auto tracking = replace_with_junk(s, t, share, JunkParams{}, rng);
    std::size_t junk = 0;
    for (std::size_t i = 0; i < 200; ++i) {
      if (tracking[i]) {
        EXPECT_EQ(s.y_at(i), clean.y_at(i));
      } else {
        ++junk;
        EXPECT_NE(s.y_at(i), clean.y_at(i));
        EXPECT_GT(s.y_row(i)[0], -3.0);
        EXPECT_LT(s.y_row(i)[1], 131.0);
      }
    }
    EXPECT_EQ(junk, static_cast<std::size_t>(std::llround(share * 200))) << share;
    EXPECT_EQ(s.x, clean.x);
  }
}

TEST(TransformCv, JunkHoldsItsTargetsForAWhile) {
  // All junk at 30 samples/s with 2 s fixations: neighbours mostly show the same target.
  auto s = grid(600);
  std::vector<double> t(600);
  for (int i = 0; i < 600; ++i) t[i] = i / 30.0;
  JunkParams p;
  p.fixation_s = 2;
  p.jitter = 0;
  Rng rng(4);
  replace_with_junk(s, t, 1.0, p, rng);
  int same = 0;
  for (std::size_t i = 1; i < 600; ++i) same += s.y_at(i) == s.y_at(i - 1);
  EXPECT_GT(same, 550);
  EXPECT_LT(same, 599);
}

TEST(TransformCv, JunkRefusesBadInput) {
  auto s = grid(10);
  const auto before = s;
  std::vector<double> t(10, 0.0);
  Rng rng(1);
  EXPECT_THROW(replace_with_junk(s, t, 1.5, JunkParams{}, rng), InputError);
  EXPECT_THROW(replace_with_junk(s, std::vector<double>(9, 0.0), 0.5, JunkParams{}, rng), InputError);
  t[3] = -1;
  EXPECT_THROW(replace_with_junk(s, t, 0.5, JunkParams{}, rng), InputError);
  JunkParams one_axis;
  one_axis.lo = {0};
  one_axis.hi = {1};
  EXPECT_THROW(replace_with_junk(s, std::vector<double>(10, 0.0), 0.5, one_axis, rng), InputError);
  EXPECT_EQ(s.y, before.y);
}

TEST(TransformCv, QualityByHand) {
  SampleSet test;
  add_sample(test, {0}, {1, 2});
  add_sample(test, {1}, {2, 4});
  add_sample(test, {2}, {3, 7});
  // Errors (0, 1), (1, 0), (−1, 1): rms √(4/6).
  const std::vector<double> pred{1, 3, 3, 4, 2, 8};
  const auto q = fit_quality(pred, test);
  EXPECT_NEAR(q.rms, std::sqrt(4.0 / 6.0), 1e-12);
  // Axis 0: ŷ (1, 3, 2) vs y (1, 2, 3): centred (−1, 1, 0)·(−1, 0, 1) = 1, Σ = 2, 2 → ½.
  // Axis 1: ŷ (3, 4, 8) vs y (2, 4, 7): ŷ centred (−2, −1, 3), y (−7/3, −1/3, 8/3):
  // Σab = 14/3 + 1/3 + 8 = 13, Σa² = 14, Σb² = 114/9 → 13/√(14·114/9) = 39/√1596.
  EXPECT_NEAR(q.corr, (0.5 + 39 / std::sqrt(1596.0)) / 2, 1e-12);
  EXPECT_THROW(fit_quality({1, 2}, test), InputError);
  std::vector<double> wild{-5, 300, 64, 1e7};
  clip_to_box(wild, {0, 0}, {128, 128});
  EXPECT_EQ(wild, (std::vector<double>{0, 128, 64, 128}));
  EXPECT_THROW(clip_to_box(wild, {0}, {128, 1}), InputError);
  const auto ms = mean_sd({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(ms.mean, 2.5);
  EXPECT_NEAR(ms.sd, std::sqrt(5.0 / 3.0), 1e-12);
}

TEST(TransformCv, FoldsByRecording) {
  const auto s = grid(10);
  const auto f = make_fold(s, {0, 3, 7, 10}, 1);
  EXPECT_EQ(f.test.size(), 4u);
  EXPECT_EQ(f.test.x_row(0)[0], 3.0);
  EXPECT_EQ(f.train.size(), 6u);
  EXPECT_EQ(f.train_index, (std::vector<std::size_t>{0, 1, 2, 7, 8, 9}));
  EXPECT_THROW(make_fold(s, {0, 3, 7, 10}, 3), InputError);
  EXPECT_THROW(make_fold(s, {0, 10}, 0), InputError);
  EXPECT_THROW(make_fold(s, {0, 5, 5, 10}, 0), InputError);
}

}  // namespace
}  // namespace cog::pamet
