#include "perception/attention.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::perception {
namespace {

Region box(cv::Rect r) {
  Region g;
  g.box = r;
  g.centre = cv::Point2f(r.x + (r.width - 1) / 2.f, r.y + (r.height - 1) / 2.f);
  return g;
}

TEST(Attention, DecayAndAccumulationNumbers) {
  AttentionParams p;
  p.decay = 0.8;
  AttentionState s;
  FilterRegions in;
  in[0] = {box({20, 30, 10, 10})};
  // With a region present every frame the value is w (1 - delta^n): 0.2, 0.36, 0.488.
  const double want[] = {0.2, 0.36, 0.488};
  for (double w : want) {
    const AttentionOutput o = attention_step(p, s, in);
    EXPECT_TRUE(o.valid);
    EXPECT_NEAR(o.value, w, 1e-6);
    EXPECT_EQ(o.first_max, cv::Point(20, 30));  // first maximum in raster order
    EXPECT_EQ(o.centre, cv::Point(24, 34));     // plateau centroid (24.5, 34.5), halves to even
  }
  EXPECT_EQ(s.map.at<float>(29, 20), 0.f);
  // Without input it decays by delta each frame: 0.488 * 0.8 = 0.3904, then 0.31232.
  in[0].clear();
  EXPECT_NEAR(attention_step(p, s, in).value, 0.3904, 1e-6);
  EXPECT_NEAR(attention_step(p, s, in).value, 0.31232, 1e-6);
  for (int i = 0; i < 100; ++i) attention_step(p, s, in);
  EXPECT_LT(attention_step(p, s, in).value, 1e-9);
}

TEST(Attention, WeightsPickTheWinnerAndZeroLesions) {
  AttentionParams p;  // weights vividness 1, skin 1, motion 2
  AttentionState s;
  FilterRegions in;
  in[static_cast<int>(Filter::kVividness)] = {box({10, 10, 8, 8})};
  Region disc;
  disc.shape = Region::Shape::kDisc;
  disc.centre = {90, 70};
  disc.radius = 5;
  disc.box = cv::Rect(85, 65, 11, 11);
  in[static_cast<int>(Filter::kMotion)] = {disc};
  AttentionOutput o = attention_step(p, s, in);
  EXPECT_EQ(o.centre, cv::Point(90, 70));  // the disc's centre
  EXPECT_EQ(o.first_max.y, 65);            // top of the disc
  EXPECT_NEAR(o.value, 2 * (1 - p.decay), 1e-6);
  EXPECT_NEAR(s.map.at<float>(70, 90), 2 * (1 - p.decay), 1e-6);
  EXPECT_EQ(s.map.at<float>(65, 85), 0.f);  // box corner lies outside the disc
  set_weight(p, s, Filter::kMotion, 0.0);   // lesion motion
  s.map.setTo(0);
  o = attention_step(p, s, in);
  EXPECT_EQ(o.centre, cv::Point(14, 14));  // centroid (13.5, 13.5)
  EXPECT_EQ(s.map.at<float>(70, 90), 0.f);
}

TEST(Attention, EmptyMapHasNoCentreAndRegionsAreClipped) {
  AttentionParams p;
  AttentionState s;
  FilterRegions in;
  EXPECT_FALSE(attention_step(p, s, in).valid);
  in[1] = {box({120, 120, 20, 20})};
  const AttentionOutput o = attention_step(p, s, in);
  EXPECT_EQ(o.centre, cv::Point(124, 124));  // clipped box 120..127: centroid 123.5
  EXPECT_NEAR(cv::sum(s.map)[0], 64 * (1 - p.decay), 1e-4);
}

TEST(Attention, OverlapOfTwoFiltersWins) {
  AttentionParams p;
  AttentionState s;
  FilterRegions in;
  in[0] = {box({10, 10, 30, 30})};
  in[1] = {box({30, 20, 30, 10})};  // overlap x 30..39, y 20..29
  const AttentionOutput o = attention_step(p, s, in);
  EXPECT_NEAR(o.value, 2 * (1 - p.decay), 1e-6);
  EXPECT_EQ(o.centre, cv::Point(34, 24));  // (34.5, 24.5) rounded half to even
}

TEST(Attention, BadInputIsRefusedAndChangesNothing) {
  AttentionParams p;
  AttentionState s;
  FilterRegions in;
  in[0] = {box({20, 30, 10, 10})};
  attention_step(p, s, in);
  const cv::Mat before = s.map.clone();
  FilterRegions bad = in;
  bad[2] = {box({1, 1, 2, 2})};
  bad[2][0].centre.x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(attention_step(p, s, bad), InputError);
  EXPECT_EQ(cv::norm(before, s.map, cv::NORM_INF), 0.0);
  EXPECT_THROW(set_weight(p, s, Filter::kSkin, -1.0), InputError);
  EXPECT_THROW(set_weight(p, s, Filter::kSkin, std::nan("")), InputError);
  EXPECT_EQ(s.weights[1], 1.0);
  AttentionParams badp;
  badp.decay = 1.0;
  EXPECT_THROW(attention_step(badp, s, in), InputError);
  EXPECT_EQ(cv::norm(before, s.map, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace cog::perception
