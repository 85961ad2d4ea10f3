#include "perception/features.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "perception/test_frames.hpp"

namespace cog::perception {
namespace {
using testing::flat_frame;

cv::Mat patch_frame(cv::Vec3b colour, cv::Point c) {
  cv::Mat f = flat_frame({128, 128, 128});
  cv::rectangle(f, cv::Rect(c.x - 8, c.y - 8, 16, 16), cv::Scalar(colour[0], colour[1], colour[2]), cv::FILLED);
  return f;
}

TEST(Features, PureRedVersusPureGreenPatch) {
  FeatureParams p;
  const FeatureVector red = compute_features(p, patch_frame({255, 0, 0}, {40, 40}), cv::Mat(), {40, 40});
  const FeatureVector want_red = {1, 0, 0, 1, 0, 0};  // R = 255 is outside the skin box (R < 250)
  for (std::size_t i = 0; i < kFeatureCount; ++i) EXPECT_NEAR(red[i], want_red[i], 1e-12) << kFeatureNames[i];
  const FeatureVector green = compute_features(p, patch_frame({0, 255, 0}, {90, 30}), cv::Mat(), {90, 30});
  const FeatureVector want_green = {0, 1, 0, 1, 0, 0};
  for (std::size_t i = 0; i < kFeatureCount; ++i) EXPECT_NEAR(green[i], want_green[i], 1e-12) << kFeatureNames[i];
}

TEST(Features, SkinAndMotionValues) {
  FeatureParams p;
  const cv::Mat skin = patch_frame({200, 150, 120}, {64, 64});
  const FeatureVector f = compute_features(p, skin, skin, {64, 64});
  EXPECT_NEAR(f[0], 200 / 255.0, 1e-12);
  EXPECT_NEAR(f[3], 80 / 255.0, 1e-12);  // chroma 200 - 120
  EXPECT_NEAR(f[4], 83.84875 / 255.0, 1e-5);
  EXPECT_EQ(f[5], 0.0);  // same frame twice: no motion
  // Half the window (left 8 columns) was dark before: motion fraction 0.5.
  cv::Mat before = skin.clone();
  cv::rectangle(before, cv::Rect(56, 56, 8, 16), cv::Scalar(0, 0, 0), cv::FILLED);
  EXPECT_NEAR(compute_features(p, skin, before, {64, 64})[5], 0.5, 1e-12);
}

TEST(Features, WindowIsShiftedInsideTheFrame) {
  FeatureParams p;
  EXPECT_EQ(feature_window(p, {128, 128}, {64, 64}), cv::Rect(56, 56, 16, 16));
  EXPECT_EQ(feature_window(p, {128, 128}, {2, 127}), cv::Rect(0, 112, 16, 16));
}

TEST(Features, BadInputIsRefused) {
  FeatureParams p;
  const cv::Mat f = flat_frame({1, 2, 3});
  EXPECT_THROW(compute_features(p, f, cv::Mat(), {128, 0}), InputError);
  EXPECT_THROW(compute_features(p, f, cv::Mat(10, 10, CV_8UC3), {1, 1}), InputError);
  EXPECT_THROW(compute_features(p, cv::Mat(), cv::Mat(), {1, 1}), InputError);
  p.window = 0;
  EXPECT_THROW(compute_features(p, f, cv::Mat(), {1, 1}), InputError);
}

}  // namespace
}  // namespace cog::perception
