#include "perception/vividness.hpp"

#include <algorithm>
#include <cmath>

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
  COG_REQUIRE(p.hue_sectors >= 1 && p.hue_sectors <= 36, "VividnessParams.hue_sectors must be in [1, 36], got "
                                                             << p.hue_sectors);
}

int hue_sector(int h, int sectors) {
  const double width = 360.0 / sectors;  // degrees per sector
  return static_cast<int>(std::floor((2.0 * h + 0.5 * width) / width)) % sectors;
}

namespace {
/// Labels each hue sector of the vivid mask on its own and keeps the strongest regions.
/// Works inside the vivid pixels' bounding box; only sectors with enough pixels are labelled.
std::vector<Region> regions_by_hue(const VividnessParams& p, VividnessState& s, const cv::Mat& rgb) {
  std::vector<Region> all;
  const cv::Rect roi = cv::boundingRect(s.mask);
  if (roi.empty()) return all;
  if (s.sector_lut.empty() || s.sector_lut.at<unsigned char>(0, 255) != p.hue_sectors) {
    s.sector_lut.create(1, 256, CV_8U);
    for (int h = 0; h < 256; ++h)  // entry 255 (no hue) remembers the sector count the table is for
      s.sector_lut.at<unsigned char>(0, h) = static_cast<unsigned char>(h < 180 ? hue_sector(h, p.hue_sectors) : p.hue_sectors);
  }
  cv::cvtColor(rgb(roi), s.hsv, cv::COLOR_RGB2HSV);
  cv::extractChannel(s.hsv, s.hue, 0);
  cv::LUT(s.hue, s.sector_lut, s.sector);
  cv::bitwise_not(s.mask(roi), s.hue);  // reuse: 255 where not vivid
  cv::max(s.sector, s.hue, s.sector);   // not vivid -> 255, no sector
  const int channels[] = {0};
  const int bins[] = {256};
  const float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&s.sector, 1, channels, cv::Mat(), hist, 1, bins, ranges);
  s.sector_mask.create(rgb.size(), CV_8U);
  s.sector_mask.setTo(0);
  for (int k = 0; k < p.hue_sectors; ++k) {
    if (hist.at<float>(k) < p.min_area_px) continue;
    cv::Mat view = s.sector_mask(roi);
    cv::compare(s.sector, k, view, cv::CMP_EQ);
    const auto r = regions_from_mask(s.sector_mask, s.chroma, p.min_area_px, 0.0, p.max_regions, s.scratch);
    all.insert(all.end(), r.begin(), r.end());
  }
  std::stable_sort(all.begin(), all.end(), [](const Region& a, const Region& b) { return a.strength > b.strength; });
  if (all.size() > p.max_regions) all.resize(p.max_regions);
  return all;
}
}  // namespace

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
  s.regions = p.hue_sectors > 1 ? regions_by_hue(p, s, rgb)
                                : regions_from_mask(s.mask, s.chroma, p.min_area_px, 0.0, p.max_regions, s.scratch);
  return s.regions;
}

}  // namespace cog::perception
