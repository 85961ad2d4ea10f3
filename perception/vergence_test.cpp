#include "perception/vergence.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "perception/test_frames.hpp"

namespace cog::perception {
namespace {

cv::Mat textured_at(cv::Point c, std::uint64_t seed = 9) {
  cv::Mat f = testing::flat_frame({90, 90, 90});
  cog::Rng rng(seed);
  for (int dy = -10; dy < 10; ++dy)
    for (int dx = -10; dx < 10; ++dx) {
      const auto v = static_cast<unsigned char>(rng.below(256));
      f.at<cv::Vec3b>(c.y + dy, c.x + dx) = cv::Vec3b(v, static_cast<unsigned char>(255 - v), 128);
    }
  return f;
}

TEST(Vergence, DisparityOfAShiftedObject) {
  VergenceParams p;
  const cv::Mat right = textured_at({64, 64});
  const cv::Mat left = textured_at({74, 63});
  const Disparity d = measure_disparity(p, right, left, {64, 64});
  ASSERT_TRUE(d.valid);
  EXPECT_EQ(d.disparity_px, 10);
  EXPECT_EQ(d.left_pixel, cv::Point2d(74, 63));
  EXPECT_NEAR(d.rms_error, 0.0, 1e-2);
  // Too far apart for the search range: no good match.
  EXPECT_FALSE(measure_disparity(p, textured_at({30, 64}), textured_at({110, 64}), {30, 64}).valid);
}

TEST(Vergence, VelocityTurnsTheLeftEyeTowardTheTarget) {
  VergenceParams p;  // gain 3 /s
  CameraModel c;
  Disparity d;
  d.valid = true;
  d.left_pixel = {74, 64};
  const double f = focal_x(c);
  const double want = 3.0 * (-std::atan(10.5 / f) + std::atan(0.5 / f));
  EXPECT_NEAR(vergence_velocity(p, c, d, {64, 64}), want, 1e-12);
  EXPECT_LT(want, 0);  // target to the right in the left image: turn right
  d.valid = false;
  EXPECT_EQ(vergence_velocity(p, c, d, {64, 64}), 0.0);
}

TEST(Vergence, DistanceFromEyePans) {
  const double b = 0.1;
  const double a = std::atan(0.05 / 1.0);
  EXPECT_NEAR(target_distance(b, -a, a), 1.0, 1e-12);  // symmetric: (b/2) / tan(a)
  // Target at (1, 0.3): right eye at y = -0.05, left at +0.05.
  EXPECT_NEAR(target_distance(b, std::atan2(0.25, 1.0), std::atan2(0.35, 1.0)), std::hypot(1.0, 0.3), 1e-12);
  EXPECT_TRUE(std::isinf(target_distance(b, 0.1, 0.1)));   // parallel
  EXPECT_TRUE(std::isinf(target_distance(b, 0.2, -0.2)));  // diverging
  EXPECT_THROW(target_distance(0.0, 0, 0.1), InputError);
  EXPECT_THROW(target_distance(b, NAN, 0.1), InputError);
}

TEST(Vergence, BadInputIsRefused) {
  VergenceParams p;
  const cv::Mat f = textured_at({64, 64});
  EXPECT_THROW(measure_disparity(p, f, cv::Mat(), {64, 64}), InputError);
  EXPECT_THROW(measure_disparity(p, f, f, {-1, 64}), InputError);
  p.baseline_m = -1;
  EXPECT_THROW(measure_disparity(p, f, f, {64, 64}), InputError);
}

}  // namespace
}  // namespace cog::perception
