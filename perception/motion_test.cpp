#include "perception/motion.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "perception/test_frames.hpp"

namespace cog::perception {
namespace {
using testing::flat_frame;
using testing::noise_frame;

cv::Mat with_rect(cv::Rect r, cv::Vec3b colour = {200, 200, 200}) {
  cv::Mat f = flat_frame({100, 100, 100});
  cv::rectangle(f, r, cv::Scalar(colour[0], colour[1], colour[2]), cv::FILLED);
  return f;
}

TEST(Motion, FirstFrameOnlyPrimes) {
  MotionParams p;
  MotionState s;
  EXPECT_TRUE(motion_step(p, s, with_rect({10, 10, 10, 10})).empty());
  EXPECT_TRUE(s.has_previous);
  EXPECT_FALSE(s.suppressed);
}

TEST(Motion, MovingSquareGivesTwoRegionsAtOldAndNewPlace) {
  MotionParams p;
  MotionState s;
  motion_step(p, s, with_rect({20, 50, 10, 10}));
  const auto& r = motion_step(p, s, with_rect({70, 50, 10, 10}));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(s.moving_fraction, 200.0 / (128 * 128), 1e-12);
  EXPECT_FALSE(s.suppressed);
  // Centroids of the two dilated squares (14x14 each) are the squares' centres.
  EXPECT_NEAR(s.blobs[0].centroid.x, 24.5, 1e-4);
  EXPECT_NEAR(s.blobs[0].centroid.y, 54.5, 1e-4);
  EXPECT_NEAR(s.blobs[1].centroid.x, 74.5, 1e-4);
  EXPECT_EQ(r[0].area, 196);
  EXPECT_EQ(r[0].shape, Region::Shape::kDisc);
  // A still frame afterwards shows no motion.
  EXPECT_TRUE(motion_step(p, s, with_rect({70, 50, 10, 10})).empty());
}

TEST(Motion, SalientDiscOfHorizontalBarMatchesHandComputation) {
  MotionParams p;  // 5x5 dilation
  MotionState s;
  motion_step(p, s, with_rect({40, 30, 24, 8}));
  const auto& r = motion_step(p, s, with_rect({40, 60, 24, 8}));
  ASSERT_EQ(r.size(), 2u);
  // Dilated bar: x 38..65, y 28..39 -> centroid (51.5, 33.5), half-extents 14 and 6.
  EXPECT_NEAR(s.blobs[0].angle, 0.0, 1e-9);
  EXPECT_NEAR(s.blobs[0].major, 14.0, 1e-9);
  EXPECT_NEAR(s.blobs[0].minor, 6.0, 1e-9);
  EXPECT_NEAR(s.blobs[0].major_end.x, 37.5, 1e-4);  // left end: nearer the upper-left corner
  EXPECT_NEAR(r[0].centre.x, 44.5, 1e-4);           // halfway between 51.5 and 37.5
  EXPECT_NEAR(r[0].centre.y, 33.5, 1e-4);
  EXPECT_NEAR(r[0].radius, 6.0, 1e-5);
  EXPECT_NEAR(r[1].centre.y, 63.5, 1e-4);
  EXPECT_NEAR(r[1].centre.x, 44.5, 1e-4);
}

TEST(Motion, SalientDiscOfVerticalBarIsTowardTheTop) {
  MotionParams p;
  p.dilate_radius_px = 0;
  MotionState s;
  motion_step(p, s, with_rect({20, 40, 6, 30}));
  const auto& r = motion_step(p, s, with_rect({90, 40, 6, 30}));
  ASSERT_EQ(r.size(), 2u);
  // Bar x 20..25, y 40..69: centroid (22.5, 54.5), major half-extent 15, top end y = 39.5.
  EXPECT_NEAR(std::abs(s.blobs[0].angle), M_PI / 2, 1e-9);
  EXPECT_NEAR(r[0].centre.x, 22.5, 1e-4);
  EXPECT_NEAR(r[0].centre.y, 47.0, 1e-4);
  EXPECT_NEAR(r[0].radius, 3.0, 1e-5);
}

TEST(Motion, WholeFrameChangeIsSuppressed) {
  MotionParams p;
  MotionState s;
  motion_step(p, s, noise_frame(1));
  EXPECT_TRUE(motion_step(p, s, noise_frame(2)).empty());
  EXPECT_TRUE(s.suppressed);
  EXPECT_GT(s.moving_fraction, 0.5);
  motion_step(p, s, flat_frame({50, 50, 50}));
  EXPECT_TRUE(motion_step(p, s, flat_frame({150, 150, 150})).empty());  // lights on
  EXPECT_TRUE(s.suppressed);
  EXPECT_DOUBLE_EQ(s.moving_fraction, 1.0);
  // Just under the limit is reported: a 64x63 block is 24.6% of the frame.
  motion_step(p, s, with_rect({0, 0, 64, 63}, {100, 100, 100}));
  EXPECT_EQ(motion_step(p, s, with_rect({0, 0, 64, 63})).size(), 1u);
  EXPECT_FALSE(s.suppressed);
}

TEST(Motion, AtMostFiveRegionsLargestFirst) {
  MotionParams p;
  MotionState s;
  motion_step(p, s, flat_frame({100, 100, 100}));
  cv::Mat f = flat_frame({100, 100, 100});
  for (int i = 0; i < 7; ++i) cv::rectangle(f, cv::Rect(5 + 17 * i, 60, 3 + i, 3 + i), cv::Scalar(250, 250, 250), cv::FILLED);
  const auto& r = motion_step(p, s, f);
  ASSERT_EQ(r.size(), 5u);
  for (std::size_t i = 1; i < r.size(); ++i) EXPECT_GE(r[i - 1].area, r[i].area);
  EXPECT_EQ(r[0].area, 13 * 13);
}

TEST(Motion, BadInputIsRefusedAndStateKept) {
  MotionParams p;
  MotionState s;
  motion_step(p, s, with_rect({20, 50, 10, 10}));
  const cv::Mat before = s.previous_grey.clone();
  EXPECT_THROW(motion_step(p, s, cv::Mat(128, 127, CV_8UC3, cv::Scalar(0))), InputError);
  EXPECT_EQ(cv::countNonZero(before != s.previous_grey), 0);
  p.max_moving_fraction = 0;
  EXPECT_THROW(motion_step(p, s, with_rect({70, 50, 10, 10})), InputError);
  EXPECT_EQ(cv::countNonZero(before != s.previous_grey), 0);
}

}  // namespace
}  // namespace cog::perception
