#include "perception/skin_tone.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"

namespace cog::perception {

double skin_tone_value(double r, double g, double b) {
  const bool in = 1.05 * g < r && r < 2.0 * g && 0.9 * b < r && r < 2.0 * b && 20 < r && r < 250;
  if (!in) return 0.0;
  const double s = 2.5 * (0.000968 * r * r + 0.217 * r - 0.000501 * g * g - 0.364 * g - 0.00287 * b * b +
                          0.906 * b - 50.1);
  return std::clamp(s, 0.0, 255.0);
}

void compute_skin_tone(const cv::Mat& rgb, cv::Mat& skin, SkinState& t) {
  rgb.convertTo(t.f, CV_32F);
  cv::split(t.f, t.planes);
  const cv::Mat& R = t.planes[0];
  const cv::Mat& G = t.planes[1];
  const cv::Mat& B = t.planes[2];
  // Constraint mask: each comparison gives 0/255; AND them together.
  cv::compare(R, G * 1.05, t.cond, cv::CMP_GT);
  cv::compare(R, G * 2.0, t.tmp, cv::CMP_LT);
  cv::bitwise_and(t.cond, t.tmp, t.cond);
  cv::compare(R, B * 0.9, t.tmp, cv::CMP_GT);
  cv::bitwise_and(t.cond, t.tmp, t.cond);
  cv::compare(R, B * 2.0, t.tmp, cv::CMP_LT);
  cv::bitwise_and(t.cond, t.tmp, t.cond);
  cv::compare(R, 20.0, t.tmp, cv::CMP_GT);
  cv::bitwise_and(t.cond, t.tmp, t.cond);
  cv::compare(R, 250.0, t.tmp, cv::CMP_LT);
  cv::bitwise_and(t.cond, t.tmp, t.cond);
  // Polynomial: 2.5 * (aR^2 + bR + cG^2 + dG + eB^2 + fB - 50.1), computed per plane.
  for (int c = 0; c < 3; ++c) cv::multiply(t.planes[c], t.planes[c], t.sq[c]);
  cv::scaleAdd(t.sq[0], 0.000968, R * 0.217, skin);
  cv::scaleAdd(t.sq[1], -0.000501, skin, skin);
  cv::scaleAdd(G, -0.364, skin, skin);
  cv::scaleAdd(t.sq[2], -0.00287, skin, skin);
  cv::scaleAdd(B, 0.906, skin, skin);
  skin.convertTo(skin, CV_32F, 2.5, -2.5 * 50.1);
  cv::threshold(skin, skin, 0.0, 0.0, cv::THRESH_TOZERO);
  cv::threshold(skin, skin, 255.0, 255.0, cv::THRESH_TRUNC);
  t.tmp2 = cv::Mat::zeros(skin.size(), CV_32F);
  skin.copyTo(t.tmp2, t.cond);
  std::swap(skin, t.tmp2);
}

void validate(const SkinParams& p) {
  COG_REQUIRE(p.width > 0 && p.height > 0, "SkinParams: frame size must be positive");
  COG_REQUIRE(p.grow_threshold > 0 && p.grow_threshold <= 255,
              "SkinParams.grow_threshold must be in (0, 255], got " << p.grow_threshold);
  COG_REQUIRE(p.seed_threshold >= p.grow_threshold && p.seed_threshold <= 255,
              "SkinParams.seed_threshold must be in [grow_threshold, 255], got " << p.seed_threshold);
  COG_REQUIRE(p.min_area_px >= 1, "SkinParams.min_area_px must be >= 1");
  COG_REQUIRE(p.max_regions >= 1, "SkinParams.max_regions must be >= 1");
}

const std::vector<Region>& skin_step(const SkinParams& p, SkinState& s, const cv::Mat& rgb) {
  validate(p);
  require_rgb_frame(rgb, p.width, p.height, "skin frame");
  compute_skin_tone(rgb, s.skin, s);
  cv::compare(s.skin, p.grow_threshold, s.mask, cv::CMP_GE);
  s.regions = regions_from_mask(s.mask, s.skin, p.min_area_px, p.seed_threshold, p.max_regions, s.scratch);
  return s.regions;
}

}  // namespace cog::perception
