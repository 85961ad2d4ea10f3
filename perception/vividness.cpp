#include "perception/vividness.hpp"

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"

namespace cog::perception {

void compute_chroma(const cv::Mat& rgb, cv::Mat& chroma, cv::Mat planes[3], cv::Mat& tmp_max, cv::Mat& tmp_min) {
  cv::split(rgb, planes);
  cv::max(planes[0], planes[1], tmp_max);
  cv::max(tmp_max, planes[2], tmp_max);
  cv::min(planes[0], planes[1], tmp_min);
  cv::min(tmp_min, planes[2], tmp_min);
  cv::subtract(tmp_max, tmp_min, chroma);
}

void validate(const VividnessParams& p) {
  COG_REQUIRE(p.width > 0 && p.height > 0, "VividnessParams: frame size must be positive");
  COG_REQUIRE(p.chroma_threshold >= 0 && p.chroma_threshold <= 255,
              "VividnessParams.chroma_threshold must be in [0, 255], got " << p.chroma_threshold);
  COG_REQUIRE(p.open_radius_px >= 0 && p.open_radius_px <= 8, "VividnessParams.open_radius_px must be in [0, 8]");
  COG_REQUIRE(p.min_area_px >= 1, "VividnessParams.min_area_px must be >= 1");
  COG_REQUIRE(p.max_regions >= 1, "VividnessParams.max_regions must be >= 1");
}

const std::vector<Region>& vividness_step(const VividnessParams& p, VividnessState& s, const cv::Mat& rgb) {
  validate(p);
  require_rgb_frame(rgb, p.width, p.height, "vividness frame");
  compute_chroma(rgb, s.chroma, s.planes, s.tmp_max, s.tmp_min);
  // Pixels strictly above the threshold are vivid.
  cv::threshold(s.chroma, s.mask, p.chroma_threshold, 255, cv::THRESH_BINARY);
  if (p.open_radius_px > 0) {
    const int k = 2 * p.open_radius_px + 1;
    if (s.kernel.rows != k) s.kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
    cv::morphologyEx(s.mask, s.mask, cv::MORPH_OPEN, s.kernel);
  }
  s.regions = regions_from_mask(s.mask, s.chroma, p.min_area_px, 0.0, p.max_regions, s.scratch);
  return s.regions;
}

}  // namespace cog::perception
