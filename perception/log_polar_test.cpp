#include "perception/log_polar.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "common/check.hpp"

namespace cog::perception {
namespace {

TEST(LogPolar, HalvesTheFrameLikeTheThesis) {
  LogPolarParams p;
  cv::Mat f(128, 128, CV_8UC3, cv::Scalar(10, 20, 30)), lp;
  to_log_polar(p, f, {64, 64}, lp);
  EXPECT_EQ(lp.cols, 64);
  EXPECT_EQ(lp.rows, 128);
  EXPECT_EQ(lp.total() * 2, f.total());  // 8 kB per channel instead of 16 kB
}

TEST(LogPolar, CoordinateMappingHandValuesAndRoundTrip) {
  LogPolarParams p;  // 64 x 128, max radius 64
  const cv::Point2f c(64, 64);
  // r = 8 at angle 0: rho = 64 ln 8 / ln 64 = 32 (half way in log radius).
  cv::Point2f lp = image_to_log_polar(p, c, {72, 64});
  EXPECT_NEAR(lp.x, 32.0, 1e-4);
  EXPECT_NEAR(lp.y, 0.0, 1e-4);
  // Straight down (image +y) is a quarter turn: theta = 32.
  lp = image_to_log_polar(p, c, {64, 64 + 64});
  EXPECT_NEAR(lp.x, 64.0, 1e-4);
  EXPECT_NEAR(lp.y, 32.0, 1e-4);
  const cv::Point2f back = log_polar_to_image(p, c, image_to_log_polar(p, c, {30.5f, 90.25f}));
  EXPECT_NEAR(back.x, 30.5, 1e-3);
  EXPECT_NEAR(back.y, 90.25, 1e-3);
}

TEST(LogPolar, WarpPutsABrightSpotWhereTheMappingSays) {
  LogPolarParams p;
  cv::Mat f = cv::Mat::zeros(128, 128, CV_8U), lp;
  const cv::Point2f c(60, 70);
  cv::circle(f, cv::Point(60 - 20, 70), 3, cv::Scalar(255), cv::FILLED);  // left of centre, r = 20
  to_log_polar(p, f, c, lp);
  const cv::Moments m = cv::moments(lp);
  const cv::Point2f want = image_to_log_polar(p, c, {40, 70});  // rho = 46.1, theta = 64
  EXPECT_NEAR(m.m10 / m.m00, want.x, 1.0);
  EXPECT_NEAR(m.m01 / m.m00, want.y, 1.0);
  // The view keeps full resolution at the centre: the inner columns are a few pixels wide.
  EXPECT_LT(log_polar_to_image(p, c, {16, 0}).x - c.x, 3.0f);
}

TEST(LogPolar, BadInputIsRefused) {
  LogPolarParams p;
  cv::Mat lp;
  EXPECT_THROW(to_log_polar(p, cv::Mat(), {1, 1}, lp), InputError);
  EXPECT_THROW(to_log_polar(p, cv::Mat::zeros(8, 8, CV_8U), {NAN, 1}, lp), InputError);
  p.max_radius_px = 0.5;
  EXPECT_THROW(to_log_polar(p, cv::Mat::zeros(8, 8, CV_8U), {1, 1}, lp), InputError);
  EXPECT_TRUE(lp.empty());
}

}  // namespace
}  // namespace cog::perception
