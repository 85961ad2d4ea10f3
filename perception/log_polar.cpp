#include "perception/log_polar.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"

namespace cog::perception {

void validate(const LogPolarParams& p) {
  COG_REQUIRE(p.rho_bins >= 2 && p.rho_bins <= 4096, "LogPolarParams.rho_bins must be in [2, 4096]");
  COG_REQUIRE(p.theta_bins >= 4 && p.theta_bins <= 4096, "LogPolarParams.theta_bins must be in [4, 4096]");
  COG_REQUIRE(std::isfinite(p.max_radius_px) && p.max_radius_px > 1, "LogPolarParams.max_radius_px must be > 1");
}

void to_log_polar(const LogPolarParams& p, const cv::Mat& src, cv::Point2f centre, cv::Mat& dst) {
  validate(p);
  COG_REQUIRE(!src.empty(), "to_log_polar: source image is empty");
  COG_REQUIRE(std::isfinite(centre.x) && std::isfinite(centre.y), "to_log_polar: centre must be finite");
  cv::warpPolar(src, dst, cv::Size(p.rho_bins, p.theta_bins), centre, p.max_radius_px,
                cv::INTER_LINEAR | cv::WARP_FILL_OUTLIERS | cv::WARP_POLAR_LOG);
}

cv::Point2f image_to_log_polar(const LogPolarParams& p, cv::Point2f centre, cv::Point2f pt) {
  validate(p);
  const double dx = pt.x - centre.x, dy = pt.y - centre.y;
  const double r = std::hypot(dx, dy);
  double a = std::atan2(dy, dx);
  if (a < 0) a += 2 * M_PI;
  const double rho = r > 0 ? p.rho_bins * std::log(r) / std::log(p.max_radius_px) : -INFINITY;
  return {static_cast<float>(rho), static_cast<float>(p.theta_bins * a / (2 * M_PI))};
}

cv::Point2f log_polar_to_image(const LogPolarParams& p, cv::Point2f centre, cv::Point2f lp) {
  validate(p);
  const double r = std::exp(lp.x * std::log(p.max_radius_px) / p.rho_bins);
  const double a = lp.y * 2 * M_PI / p.theta_bins;
  return {static_cast<float>(centre.x + r * std::cos(a)), static_cast<float>(centre.y + r * std::sin(a))};
}

}  // namespace cog::perception
