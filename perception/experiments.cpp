#include "perception/experiments.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::perception {

namespace {
cv::Vec3d unit(GazeAngles g) {
  return {std::cos(g.tilt) * std::cos(g.pan), std::cos(g.tilt) * std::sin(g.pan), std::sin(g.tilt)};
}
bool finite(GazeAngles g) { return std::isfinite(g.pan) && std::isfinite(g.tilt); }
}  // namespace

double angle_between(GazeAngles a, GazeAngles b) {
  COG_REQUIRE(finite(a) && finite(b), "angle_between: gaze angles must be finite");
  const cv::Vec3d u = unit(a), v = unit(b);
  // atan2(|u x v|, u.v) is accurate for small and large angles alike.
  return std::atan2(cv::norm(u.cross(v)), u.dot(v));
}

GazeScore score_gaze_trace(const std::vector<GazeSample>& trace, double tolerance_rad) {
  COG_REQUIRE(!trace.empty(), "score_gaze_trace: the trace is empty");
  COG_REQUIRE(std::isfinite(tolerance_rad) && tolerance_rad >= 0, "score_gaze_trace: tolerance must be >= 0");
  for (std::size_t i = 0; i < trace.size(); ++i) {
    COG_REQUIRE(std::isfinite(trace[i].time_s) && finite(trace[i].target) && finite(trace[i].gaze),
                "score_gaze_trace: sample " << i << " is not finite");
    COG_REQUIRE(i == 0 || trace[i].time_s > trace[i - 1].time_s,
                "score_gaze_trace: times must increase (sample " << i << ")");
  }
  GazeScore s;
  double sum_sq = 0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double e = angle_between(trace[i].gaze, trace[i].target);
    sum_sq += e * e;
    s.max_error_rad = std::max(s.max_error_rad, e);
    if (e <= tolerance_rad) {
      if (s.first_on_target_s < 0) s.first_on_target_s = trace[i].time_s;
      if (i + 1 < trace.size()) s.time_on_target_s += trace[i + 1].time_s - trace[i].time_s;
    }
  }
  s.rms_error_rad = std::sqrt(sum_sq / trace.size());
  const double span = trace.back().time_s - trace.front().time_s;
  s.fraction_on_target = span > 0 ? s.time_on_target_s / span : 0.0;
  return s;
}

double rms_pixel_error(const std::vector<cv::Point2f>& tracked, const std::vector<cv::Point2f>& truth) {
  COG_REQUIRE(!tracked.empty() && tracked.size() == truth.size(),
              "rms_pixel_error: need two non-empty traces of equal length");
  double sum = 0;
  for (std::size_t i = 0; i < tracked.size(); ++i) {
    const cv::Point2f d = tracked[i] - truth[i];
    COG_REQUIRE(std::isfinite(d.x) && std::isfinite(d.y), "rms_pixel_error: sample " << i << " is not finite");
    sum += static_cast<double>(d.x) * d.x + static_cast<double>(d.y) * d.y;
  }
  return std::sqrt(sum / tracked.size());
}

double mean_hold_frames(const std::vector<bool>& acquired) {
  long holds = 0, frames = 0;
  bool started = false;
  for (bool a : acquired) {
    if (a) {
      ++holds;
      started = true;
    }
    if (started) ++frames;
  }
  return holds > 0 ? static_cast<double>(frames) / holds : 0.0;
}

double decay_time_constant(const std::vector<double>& t, const std::vector<double>& v, double floor) {
  COG_REQUIRE(t.size() == v.size(), "decay_time_constant: times and values differ in length");
  COG_REQUIRE(std::isfinite(floor) && floor > 0, "decay_time_constant: floor must be > 0");
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    COG_REQUIRE(std::isfinite(t[i]) && std::isfinite(v[i]), "decay_time_constant: sample " << i << " is not finite");
    if (v[i] <= floor) continue;
    const double y = std::log(v[i]);
    n += 1;
    sx += t[i];
    sy += y;
    sxx += t[i] * t[i];
    sxy += t[i] * y;
  }
  COG_REQUIRE(n >= 2, "decay_time_constant: need at least two samples above the floor");
  const double den = n * sxx - sx * sx;
  COG_REQUIRE(den > 0, "decay_time_constant: samples must span more than one time");
  const double slope = (n * sxy - sx * sy) / den;
  COG_REQUIRE(slope < 0, "decay_time_constant: the values do not decay");
  return -1.0 / slope;
}

}  // namespace cog::perception
