#include "perception/skin_tone.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"

namespace cog::perception {

double skin_tone_value(double r, double g, double b) {
  // The constraints in exact integer form: 1.05G < R <=> 21G < 20R, 0.9B < R <=> 9B < 10R.
  const bool in = 21 * g < 20 * r && r < 2 * g && 9 * b < 10 * r && r < 2 * b && 20 < r && r < 250;
  if (!in) return 0.0;
  const double s = 2.5 * (0.000968 * r * r + 0.217 * r - 0.000501 * g * g - 0.364 * g - 0.00287 * b * b +
                          0.906 * b - 50.1);
  return std::clamp(s, 0.0, 255.0);
}

namespace {
// S is a sum of one polynomial per channel, so three 256-entry tables give it exactly:
// S = clip(L_R(R) + L_G(G) + L_B(B)), L_R(r) = 2.5(0.000968r^2 + 0.217r - 50.1), etc.
struct SkinTables {
  cv::Mat r, g, b;  // 1x256 CV_32F
  SkinTables() : r(1, 256, CV_32F), g(1, 256, CV_32F), b(1, 256, CV_32F) {
    for (int v = 0; v < 256; ++v) {
      r.at<float>(v) = static_cast<float>(2.5 * (0.000968 * v * v + 0.217 * v - 50.1));
      g.at<float>(v) = static_cast<float>(2.5 * (-0.000501 * v * v - 0.364 * v));
      b.at<float>(v) = static_cast<float>(2.5 * (-0.00287 * v * v + 0.906 * v));
    }
  }
};
const SkinTables& tables() {
  static const SkinTables t;
  return t;
}
}  // namespace

void compute_skin_tone(const cv::Mat& rgb, cv::Mat& skin, SkinState& t) {
  const SkinTables& lut = tables();
  cv::split(rgb, t.planes);  // 8-bit R, G, B
  const cv::Mat& R = t.planes[0];
  const cv::Mat& G = t.planes[1];
  const cv::Mat& B = t.planes[2];
  cv::LUT(R, lut.r, skin);
  cv::LUT(G, lut.g, t.sq[1]);
  cv::LUT(B, lut.b, t.sq[2]);
  cv::add(skin, t.sq[1], skin);
  cv::add(skin, t.sq[2], skin);
  cv::threshold(skin, skin, 255.0, 255.0, cv::THRESH_TRUNC);
  // Constraint mask on 16-bit integers (exact): 21G < 20R, R < 2G, 9B < 10R, R < 2B, 20 < R < 250.
  cv::inRange(R, 21, 249, t.cond);
  R.convertTo(t.f, CV_16U, 20);
  G.convertTo(t.tmp2, CV_16U, 21);
  cv::compare(t.tmp2, t.f, t.tmp, cv::CMP_LT);
  cv::bitwise_and(t.cond, t.tmp, t.cond);
  R.convertTo(t.f, CV_16U, 10);
  B.convertTo(t.tmp2, CV_16U, 9);
  cv::compare(t.tmp2, t.f, t.tmp, cv::CMP_LT);
  cv::bitwise_and(t.cond, t.tmp, t.cond);
  R.convertTo(t.f, CV_16U);
  G.convertTo(t.tmp2, CV_16U, 2);
  cv::compare(t.f, t.tmp2, t.tmp, cv::CMP_LT);
  cv::bitwise_and(t.cond, t.tmp, t.cond);
  B.convertTo(t.tmp2, CV_16U, 2);
  cv::compare(t.f, t.tmp2, t.tmp, cv::CMP_LT);
  cv::bitwise_and(t.cond, t.tmp, t.cond);
  // Outside the constraint, or negative: 0.
  cv::bitwise_not(t.cond, t.cond);
  skin.setTo(0.0f, t.cond);
  cv::threshold(skin, skin, 0.0, 0.0, cv::THRESH_TOZERO);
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
