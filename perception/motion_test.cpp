#include "perception/motion.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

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

// describe_blob as it was written first, on OpenCV's matrix operations: the reference the
// one-pass version must match bit for bit (the lessons' results hang on these extents).
MotionBlob describe_blob_with_opencv(const cv::Mat& component, cv::Point offset) {
  const cv::Moments m = cv::moments(component, true);
  MotionBlob b;
  const double cx = m.m10 / m.m00, cy = m.m01 / m.m00;
  b.centroid = cv::Point2f(static_cast<float>(cx + offset.x), static_cast<float>(cy + offset.y));
  b.angle = 0.5 * std::atan2(2.0 * m.mu11, m.mu20 - m.mu02);
  const double ux = std::cos(b.angle), uy = std::sin(b.angle);
  cv::Mat points, points_f;
  cv::findNonZero(component, points);
  points.reshape(1).convertTo(points_f, CV_64F);
  points_f.col(0) -= cx;
  points_f.col(1) -= cy;
  const cv::Mat proj = points_f * cv::Mat(cv::Matx22d(ux, -uy, uy, ux));
  double u_min, u_max, v_min, v_max;
  cv::minMaxLoc(proj.col(0), &u_min, &u_max);
  cv::minMaxLoc(proj.col(1), &v_min, &v_max);
  u_max += 0.5;
  u_min -= 0.5;
  b.major = std::max(u_max, -u_min);
  b.minor = 0.5 * (v_max - v_min + 1.0);
  const cv::Point2d c(b.centroid.x, b.centroid.y);
  const cv::Point2d e1 = c + cv::Point2d(ux, uy) * u_max, e2 = c + cv::Point2d(ux, uy) * u_min;
  b.major_end = (e1.x * e1.x + e1.y * e1.y < e2.x * e2.x + e2.y * e2.y) ? cv::Point2f(e1) : cv::Point2f(e2);
  return b;
}

TEST(Motion, BlobExtentsAreTheMatrixVersionsBitForBit) {
  cv::RNG rng(7);
  for (int k = 0; k < 3000; ++k) {
    cv::Mat c = cv::Mat::zeros(rng.uniform(1, 40), rng.uniform(1, 40), CV_8U);
    const int shapes = rng.uniform(1, 4);
    for (int i = 0; i < shapes; ++i) {
      const cv::Point centre(rng.uniform(0, c.cols), rng.uniform(0, c.rows));
      const cv::Size axes(rng.uniform(0, c.cols), rng.uniform(0, c.rows));
      cv::ellipse(c, centre, axes, rng.uniform(0.0, 180.0), 0, 360, cv::Scalar(255), cv::FILLED);
    }
    if (cv::countNonZero(c) == 0) c.at<std::uint8_t>(0, 0) = 255;
    const cv::Point offset(rng.uniform(0, 80), rng.uniform(0, 80));
    const MotionBlob a = describe_blob(c, offset), b = describe_blob_with_opencv(c, offset);
    ASSERT_EQ(a.centroid, b.centroid) << k;
    ASSERT_EQ(a.angle, b.angle) << k;
    ASSERT_EQ(a.major, b.major) << k;
    ASSERT_EQ(a.minor, b.minor) << k;
    ASSERT_EQ(a.major_end, b.major_end) << k;
  }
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
