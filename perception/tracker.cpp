#include "perception/tracker.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"
#include "perception/region.hpp"

namespace cog::perception {

void validate(const TrackerParams& p) {
  COG_REQUIRE(p.width > 0 && p.height > 0, "TrackerParams: frame size must be positive");
  COG_REQUIRE(p.patch_size >= 2 && p.patch_size <= std::min(p.width, p.height),
              "TrackerParams.patch_size must be in [2, frame size], got " << p.patch_size);
  COG_REQUIRE(p.search_size >= 1 && p.search_size + p.patch_size <= std::min(p.width, p.height),
              "TrackerParams.search_size must be >= 1 and fit in the frame with the patch, got " << p.search_size);
  COG_REQUIRE(std::isfinite(p.max_rms_error) && p.max_rms_error > 0,
              "TrackerParams.max_rms_error must be > 0, got " << p.max_rms_error);
  COG_REQUIRE(p.max_frames_tracked >= 0, "TrackerParams.max_frames_tracked must be >= 0");
  COG_REQUIRE(std::isfinite(p.min_patch_std) && p.min_patch_std >= 0 && p.min_patch_std < 128,
              "TrackerParams.min_patch_std must be in [0, 128), got " << p.min_patch_std);
  COG_REQUIRE(std::isfinite(p.max_relative_error) && p.max_relative_error >= 0 && p.max_relative_error <= 10,
              "TrackerParams.max_relative_error must be in [0, 10], got " << p.max_relative_error);
}

cv::Rect patch_rect(const TrackerParams& p, cv::Point position) {
  const int h = p.patch_size / 2;
  const int x = std::clamp(position.x - h, 0, p.width - p.patch_size);
  const int y = std::clamp(position.y - h, 0, p.height - p.patch_size);
  return {x, y, p.patch_size, p.patch_size};
}

double patch_std(const cv::Mat& patch) {
  cv::Scalar mean, sd;
  cv::meanStdDev(patch, mean, sd);
  return (sd[0] + sd[1] + sd[2]) / 3.0;
}

void tracker_release(TrackerState& s) {
  s.tracking = false;
  s.frames_tracked = 0;
  s.patch.release();
}

TrackerOutput tracker_step(const TrackerParams& p, TrackerState& s, const cv::Mat& rgb, cv::Point attention_centre,
                           bool attention_valid, cv::Point2f expected_shift) {
  validate(p);
  require_rgb_frame(rgb, p.width, p.height, "tracker frame");
  COG_REQUIRE(std::isfinite(expected_shift.x) && std::isfinite(expected_shift.y) &&
                  std::abs(expected_shift.x) < 1e4 && std::abs(expected_shift.y) < 1e4,
              "tracker: expected image shift must be finite, got (" << expected_shift.x << ", " << expected_shift.y
                                                                    << ")");
  COG_REQUIRE(!attention_valid || (attention_centre.x >= 0 && attention_centre.x < p.width &&
                                   attention_centre.y >= 0 && attention_centre.y < p.height),
              "tracker: attention centre (" << attention_centre.x << ", " << attention_centre.y
                                            << ") is outside the frame");
  TrackerOutput out;
  if (s.tracking && p.max_frames_tracked > 0 && s.frames_tracked >= p.max_frames_tracked && attention_valid) {
    out.expired = true;
    tracker_release(s);
  }
  if (s.tracking) {
    const cv::Point predicted(s.position.x + cvRound(expected_shift.x), s.position.y + cvRound(expected_shift.y));
    // Candidate top-left corners: search_size x search_size around the predicted patch.
    const int lo = p.search_size / 2;
    const cv::Rect centre_patch(predicted.x - p.patch_size / 2, predicted.y - p.patch_size / 2, p.patch_size,
                                p.patch_size);
    const cv::Rect area = cv::Rect(centre_patch.x - lo, centre_patch.y - lo, p.patch_size + p.search_size - 1,
                                   p.patch_size + p.search_size - 1) &
                          cv::Rect(0, 0, p.width, p.height);
    bool found = false;
    if (area.width >= p.patch_size && area.height >= p.patch_size) {
      cv::matchTemplate(rgb(area), s.patch, s.result, cv::TM_SQDIFF);
      // Tie-break toward the prediction: add 0.01 d^2 (d = candidate's distance from the
      // predicted place, pixels). One grey level of real difference over the patch costs
      // 108, so this only decides between equally good matches (e.g. a uniform patch).
      const cv::Point pred_in_result = centre_patch.tl() - area.tl();
      for (int y = 0; y < s.result.rows; ++y) {
        float* row = s.result.ptr<float>(y);
        for (int x = 0; x < s.result.cols; ++x) {
          const int dx = x - pred_in_result.x, dy = y - pred_in_result.y;
          row[x] += 0.01f * static_cast<float>(dx * dx + dy * dy);
        }
      }
      double best = 0;
      cv::Point loc;
      cv::minMaxLoc(s.result, &best, nullptr, &loc, nullptr);
      const int ddx = loc.x - pred_in_result.x, ddy = loc.y - pred_in_result.y;
      const double ssd = best - 0.01 * (ddx * ddx + ddy * ddy);  // remove the tie-break term
      out.rms_error = std::sqrt(std::max(0.0, ssd) / (p.patch_size * p.patch_size * 3.0));
      const cv::Point tl = area.tl() + loc;
      const cv::Mat match = rgb(cv::Rect(tl.x, tl.y, p.patch_size, p.patch_size));
      const double worst = std::max(p.max_rms_error, p.max_relative_error > 0 ? p.max_relative_error * patch_std(s.patch) : 0.0);
      if (out.rms_error <= worst && (p.min_patch_std <= 0 || patch_std(match) >= p.min_patch_std)) {
        found = true;
        s.position = tl + cv::Point(p.patch_size / 2, p.patch_size / 2);
        match.copyTo(s.patch);
        ++s.frames_tracked;
      }
    }
    if (!found) {
      out.lost = true;
      tracker_release(s);
    }
  }
  if (!s.tracking && attention_valid) {
    const cv::Rect r = patch_rect(p, attention_centre);
    if (p.min_patch_std > 0 && patch_std(rgb(r)) < p.min_patch_std) {
      out.refused = true;
      out.tracking = false;
      return out;
    }
    rgb(r).copyTo(s.patch);
    s.position = r.tl() + cv::Point(p.patch_size / 2, p.patch_size / 2);
    s.tracking = true;
    s.frames_tracked = 0;
    ++s.acquisitions;
    out.acquired = true;
  }
  out.tracking = s.tracking;
  out.position = s.tracking ? s.position : cv::Point(-1, -1);
  return out;
}

}  // namespace cog::perception
