#include "perception/vividness.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "perception/test_frames.hpp"

namespace cog::perception {
namespace {
using testing::disc_frame;
using testing::flat_frame;

TEST(Vividness, ChromaIsMaxMinusMin) {
  cv::Mat f = flat_frame({200, 30, 90});
  f.at<cv::Vec3b>(5, 7) = cv::Vec3b(10, 250, 100);
  VividnessState s;
  compute_chroma(f, s.chroma, s.planes, s.tmp_max, s.tmp_min);
  EXPECT_EQ(s.chroma.at<unsigned char>(0, 0), 170);  // 200 - 30
  EXPECT_EQ(s.chroma.at<unsigned char>(5, 7), 240);  // 250 - 10
}

TEST(Vividness, RedDiscOnGreyIsFoundAtItsPlace) {
  const cv::Mat f = disc_frame({40, 90}, 10, {220, 20, 20});
  VividnessParams p;
  VividnessState s;
  const auto& regions = vividness_step(p, s, f);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NEAR(regions[0].centre.x, 40.0, 0.01);
  EXPECT_NEAR(regions[0].centre.y, 90.0, 0.01);
  EXPECT_EQ(regions[0].box, cv::Rect(31, 81, 19, 19));  // the 3x3 opening trims the single-pixel tips
  const double area = cv::countNonZero(s.mask);
  EXPECT_EQ(regions[0].area, area);
  EXPECT_NEAR(regions[0].strength, area * 200.0 / 255.0, 1e-6);  // chroma 200 everywhere inside
  EXPECT_EQ(regions[0].shape, Region::Shape::kBox);
}

TEST(Vividness, AtMostFiveRegionsStrongestFirst) {
  cv::Mat f = flat_frame({128, 128, 128});
  for (int i = 0; i < 7; ++i)  // seven squares of growing size
    cv::rectangle(f, cv::Rect(4 + 17 * i, 50, 4 + i, 4 + i), cv::Scalar(0, 0, 255), cv::FILLED);
  VividnessParams p;
  VividnessState s;
  const auto& r = vividness_step(p, s, f);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].box.width, 10);  // largest first
  for (std::size_t i = 1; i < r.size(); ++i) EXPECT_GT(r[i - 1].strength, r[i].strength);
}

TEST(Vividness, GreyFrameHasNoRegionsAndSpeckleIsRemoved) {
  cv::Mat f = flat_frame({100, 100, 100});
  f.at<cv::Vec3b>(10, 10) = cv::Vec3b(255, 0, 0);  // one vivid pixel: opened away
  VividnessParams p;
  VividnessState s;
  EXPECT_TRUE(vividness_step(p, s, f).empty());
}

TEST(Vividness, HueSectorsAreCentredOnRed) {
  // OpenCV hue h is 2 degrees per unit; 12 sectors of 30 degrees, sector 0 = -15..15 degrees.
  EXPECT_EQ(hue_sector(0, 12), 0);
  EXPECT_EQ(hue_sector(7, 12), 0);    // 14 degrees
  EXPECT_EQ(hue_sector(8, 12), 1);    // 16 degrees: orange
  EXPECT_EQ(hue_sector(173, 12), 0);  // 346 degrees: red again
  EXPECT_EQ(hue_sector(60, 12), 4);   // 120 degrees: green
  EXPECT_EQ(hue_sector(120, 12), 8);  // 240 degrees: blue
  EXPECT_EQ(hue_sector(100, 1), 0);
}

TEST(Vividness, ARedToyOnTheBlueFloorIsARegionOfItsOwn) {
  const cv::Mat f = disc_frame({64, 40}, 5, {255, 16, 16}, {40, 70, 200});  // red ball on the blue floor
  VividnessParams p;
  VividnessState s;
  const auto& by_hue = vividness_step(p, s, f);
  ASSERT_EQ(by_hue.size(), 2u);
  EXPECT_EQ(by_hue[0].box, cv::Rect(0, 0, 128, 128));  // the floor first (strongest)
  EXPECT_NEAR(by_hue[1].centre.x, 64.0, 0.01);
  EXPECT_NEAR(by_hue[1].centre.y, 40.0, 0.01);
  EXPECT_LE(by_hue[1].box.width, 11);
  p.hue_sectors = 1;  // all hues together: the ball is lost inside the floor's box
  EXPECT_EQ(vividness_step(p, s, f).size(), 1u);
}

TEST(Vividness, SkinAndWoodAreNotVivid) {
  // The trainer's hand (255, 215, 172) has chroma 83 and the table (171, 124, 78) 93: below 110.
  VividnessParams p;
  VividnessState s;
  EXPECT_TRUE(vividness_step(p, s, disc_frame({64, 64}, 10, {255, 215, 172})).empty());
  EXPECT_TRUE(vividness_step(p, s, disc_frame({64, 64}, 10, {171, 124, 78})).empty());
}

TEST(Vividness, BadFrameIsRefusedAndStateKept) {
  VividnessParams p;
  VividnessState s;
  vividness_step(p, s, disc_frame({40, 90}, 10, {220, 20, 20}));
  EXPECT_THROW(vividness_step(p, s, cv::Mat()), InputError);
  EXPECT_THROW(vividness_step(p, s, cv::Mat(128, 128, CV_8UC1, cv::Scalar(0))), InputError);
  EXPECT_THROW(vividness_step(p, s, cv::Mat(64, 128, CV_8UC3, cv::Scalar(0))), InputError);
  ASSERT_EQ(s.regions.size(), 1u);
  EXPECT_NEAR(s.regions[0].centre.x, 40.0, 0.01);
  p.chroma_threshold = 300;
  EXPECT_THROW(vividness_step(p, s, flat_frame({0, 0, 0})), InputError);
  p.chroma_threshold = 110;
  p.hue_sectors = 0;
  EXPECT_THROW(vividness_step(p, s, flat_frame({0, 0, 0})), InputError);
  EXPECT_EQ(s.regions.size(), 1u);
}

}  // namespace
}  // namespace cog::perception
