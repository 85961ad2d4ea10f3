#include "perception/motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"

namespace cog::perception {

void validate(const MotionParams& p) {
  COG_REQUIRE(p.width > 0 && p.height > 0, "MotionParams: frame size must be positive");
  COG_REQUIRE(p.diff_threshold >= 0 && p.diff_threshold < 255,
              "MotionParams.diff_threshold must be in [0, 255), got " << p.diff_threshold);
  COG_REQUIRE(p.dilate_radius_px >= 0 && p.dilate_radius_px <= 8, "MotionParams.dilate_radius_px must be in [0, 8]");
  COG_REQUIRE(p.min_area_px >= 1, "MotionParams.min_area_px must be >= 1");
  COG_REQUIRE(p.max_moving_fraction > 0 && p.max_moving_fraction <= 1,
              "MotionParams.max_moving_fraction must be in (0, 1], got " << p.max_moving_fraction);
  COG_REQUIRE(p.max_regions >= 1, "MotionParams.max_regions must be >= 1");
}

MotionBlob describe_blob(const cv::Mat& component, cv::Point offset) {
  const cv::Moments m = cv::moments(component, true);
  COG_CHECK(m.m00 > 0, "empty component");
  MotionBlob b;
  const double cx = m.m10 / m.m00, cy = m.m01 / m.m00;
  b.centroid = cv::Point2f(static_cast<float>(cx + offset.x), static_cast<float>(cy + offset.y));
  b.angle = 0.5 * std::atan2(2.0 * m.mu11, m.mu20 - m.mu02);
  const double ux = std::cos(b.angle), uy = std::sin(b.angle);
  // Project every pixel centre on the major (u) and minor (v) axes in one pass (OpenCV's
  // findNonZero, column arithmetic and minMaxLoc on strided columns cost ~0.5 M
  // instructions a blob); extents reach the pixel edges, hence the +0.5.
  double u_min = HUGE_VAL, u_max = -HUGE_VAL, v_min = HUGE_VAL, v_max = -HUGE_VAL;
  for (int y = 0; y < component.rows; ++y) {
    const std::uint8_t* row = component.ptr<std::uint8_t>(y);
    const double dy = y - cy;
    for (int x = 0; x < component.cols; ++x) {
      if (!row[x]) continue;
      const double dx = x - cx;
      const double u = dx * ux + dy * uy, v = dx * -uy + dy * ux;
      u_min = std::min(u_min, u), u_max = std::max(u_max, u);
      v_min = std::min(v_min, v), v_max = std::max(v_max, v);
    }
  }
  u_max += 0.5;
  u_min -= 0.5;
  b.major = std::max(u_max, -u_min);
  b.minor = 0.5 * (v_max - v_min + 1.0);
  const cv::Point2d c(b.centroid.x, b.centroid.y);
  const cv::Point2d e1 = c + cv::Point2d(ux, uy) * u_max;
  const cv::Point2d e2 = c + cv::Point2d(ux, uy) * u_min;
  // The end nearest the upper-left corner (0, 0); a tie goes to e2 (the -u end).
  b.major_end = (e1.x * e1.x + e1.y * e1.y < e2.x * e2.x + e2.y * e2.y) ? cv::Point2f(e1) : cv::Point2f(e2);
  return b;
}

const std::vector<Region>& motion_step(const MotionParams& p, MotionState& s, const cv::Mat& rgb) {
  validate(p);
  require_rgb_frame(rgb, p.width, p.height, "motion frame");
  cv::cvtColor(rgb, s.grey, cv::COLOR_RGB2GRAY);
  s.regions.clear();
  s.blobs.clear();
  s.suppressed = false;
  if (!s.has_previous) {
    s.moving = cv::Mat::zeros(s.grey.size(), CV_8U);
    s.dilated = s.moving.clone();
    s.moving_fraction = 0;
  } else {
    cv::absdiff(s.grey, s.previous_grey, s.diff);
    cv::threshold(s.diff, s.moving, p.diff_threshold, 255, cv::THRESH_BINARY);
    s.moving_fraction = static_cast<double>(cv::countNonZero(s.moving)) / s.moving.total();
    if (p.dilate_radius_px > 0) {
      const int k = 2 * p.dilate_radius_px + 1;
      if (s.kernel.rows != k) s.kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
      cv::dilate(s.moving, s.dilated, s.kernel);
    } else {
      s.moving.copyTo(s.dilated);
    }
    if (s.moving_fraction > p.max_moving_fraction) {
      s.suppressed = true;  // the camera (or everything) moved: say nothing
    } else {
      auto& sc = s.scratch;
      const int n = label_components(s.dilated, sc);
      std::vector<int> keep;
      for (int i = 1; i < n; ++i)
        if (sc.stats.at<int>(i, cv::CC_STAT_AREA) >= p.min_area_px) keep.push_back(i);
      std::stable_sort(keep.begin(), keep.end(), [&](int a, int b) {
        return sc.stats.at<int>(a, cv::CC_STAT_AREA) > sc.stats.at<int>(b, cv::CC_STAT_AREA);
      });
      if (keep.size() > p.max_regions) keep.resize(p.max_regions);
      for (int i : keep) {
        const cv::Rect box(sc.stats.at<int>(i, cv::CC_STAT_LEFT), sc.stats.at<int>(i, cv::CC_STAT_TOP),
                           sc.stats.at<int>(i, cv::CC_STAT_WIDTH), sc.stats.at<int>(i, cv::CC_STAT_HEIGHT));
        cv::compare(sc.labels(box - sc.offset), i, sc.component, cv::CMP_EQ);
        const MotionBlob b = describe_blob(sc.component, box.tl());
        Region r;
        r.shape = Region::Shape::kDisc;
        r.centre = (b.centroid + b.major_end) * 0.5f;
        r.radius = static_cast<float>(b.minor);
        r.box = cv::Rect(cv::Point(cvFloor(r.centre.x - r.radius), cvFloor(r.centre.y - r.radius)),
                         cv::Point(cvCeil(r.centre.x + r.radius) + 1, cvCeil(r.centre.y + r.radius) + 1));
        r.area = sc.stats.at<int>(i, cv::CC_STAT_AREA);
        r.strength = r.area;
        s.regions.push_back(r);
        s.blobs.push_back(b);
      }
    }
  }
  std::swap(s.previous_grey, s.grey);  // previous <- this frame; s.grey keeps the old buffer to reuse
  s.has_previous = true;
  return s.regions;
}

}  // namespace cog::perception
