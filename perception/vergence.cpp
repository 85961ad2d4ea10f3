#include "perception/vergence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"
#include "perception/region.hpp"

namespace cog::perception {

void validate(const VergenceParams& p) {
  COG_REQUIRE(p.width > 0 && p.height > 0, "VergenceParams: frame size must be positive");
  COG_REQUIRE(p.patch_size >= 2 && p.patch_size <= std::min(p.width, p.height),
              "VergenceParams.patch_size must be in [2, frame size]");
  COG_REQUIRE(p.max_disparity_px >= 0 && p.vertical_slack_px >= 0, "VergenceParams: search ranges must be >= 0");
  COG_REQUIRE(std::isfinite(p.max_rms_error) && p.max_rms_error > 0, "VergenceParams.max_rms_error must be > 0");
  COG_REQUIRE(std::isfinite(p.gain) && p.gain >= 0, "VergenceParams.gain must be finite and >= 0");
  COG_REQUIRE(std::isfinite(p.max_speed) && p.max_speed > 0, "VergenceParams.max_speed must be > 0");
  COG_REQUIRE(std::isfinite(p.baseline_m) && p.baseline_m > 0, "VergenceParams.baseline_m must be > 0");
}

Disparity measure_disparity(const VergenceParams& p, const cv::Mat& right, const cv::Mat& left, cv::Point target) {
  validate(p);
  require_rgb_frame(right, p.width, p.height, "vergence right frame");
  require_rgb_frame(left, p.width, p.height, "vergence left frame");
  COG_REQUIRE(target.x >= 0 && target.x < p.width && target.y >= 0 && target.y < p.height,
              "vergence: target (" << target.x << ", " << target.y << ") is outside the frame");
  const int h = p.patch_size / 2;
  const cv::Rect frame(0, 0, p.width, p.height);
  const cv::Rect patch(std::clamp(target.x - h, 0, p.width - p.patch_size),
                       std::clamp(target.y - h, 0, p.height - p.patch_size), p.patch_size, p.patch_size);
  const cv::Rect strip = cv::Rect(patch.x - p.max_disparity_px, patch.y - p.vertical_slack_px,
                                  p.patch_size + 2 * p.max_disparity_px, p.patch_size + 2 * p.vertical_slack_px) &
                         frame;
  Disparity d;
  cv::Mat result;
  cv::matchTemplate(left(strip), right(patch), result, cv::TM_SQDIFF);
  double best = 0;
  cv::Point loc;
  cv::minMaxLoc(result, &best, nullptr, &loc, nullptr);
  d.rms_error = std::sqrt(std::max(0.0, best) / (p.patch_size * p.patch_size * 3.0));
  const cv::Point shift = strip.tl() + loc - patch.tl();
  d.left_pixel = cv::Point2d(target.x + shift.x, target.y + shift.y);
  d.disparity_px = shift.x;
  d.valid = d.rms_error <= p.max_rms_error;
  return d;
}

double vergence_velocity(const VergenceParams& p, const CameraModel& camera, const Disparity& d,
                         cv::Point2d right_pixel) {
  validate(p);
  if (!d.valid) return 0.0;
  const double err = pixel_to_camera_angles(camera, d.left_pixel).pan - pixel_to_camera_angles(camera, right_pixel).pan;
  return std::clamp(p.gain * err, -p.max_speed, p.max_speed);
}

double target_distance(double baseline_m, double left_pan, double right_pan) {
  COG_REQUIRE(std::isfinite(baseline_m) && baseline_m > 0, "target_distance: baseline must be > 0");
  COG_REQUIRE(std::isfinite(left_pan) && std::isfinite(right_pan), "target_distance: pans must be finite");
  // Eyes at y = +b/2 (left) and -b/2 (right), looking along (cos pan, sin pan).
  const double s = std::sin(right_pan - left_pan);
  if (s <= 1e-9) return std::numeric_limits<double>::infinity();
  const double t = baseline_m * std::cos(left_pan) / s;  // range along the right eye's ray
  if (t <= 0) return std::numeric_limits<double>::infinity();
  const double x = t * std::cos(right_pan), y = -0.5 * baseline_m + t * std::sin(right_pan);
  return std::hypot(x, y);
}

}  // namespace cog::perception
