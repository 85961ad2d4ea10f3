#pragma once
// Synthetic RGB frames for the perception unit tests (test-only header).
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "common/rng.hpp"

namespace cog::perception::testing {

/// A 128x128 RGB frame of one colour.
inline cv::Mat flat_frame(cv::Vec3b rgb, int size = 128) { return cv::Mat(size, size, CV_8UC3, cv::Scalar(rgb[0], rgb[1], rgb[2])); }

/// Grey background with a filled disc of colour `rgb` at `centre`, radius `r` (pixels).
inline cv::Mat disc_frame(cv::Point centre, int r, cv::Vec3b rgb, cv::Vec3b background = {128, 128, 128}) {
  cv::Mat f = flat_frame(background);
  cv::circle(f, centre, r, cv::Scalar(rgb[0], rgb[1], rgb[2]), cv::FILLED, cv::LINE_8);
  return f;
}

/// A frame of per-pixel uniform grey noise in [lo, hi], from a fixed seed.
inline cv::Mat noise_frame(std::uint64_t seed, int lo = 60, int hi = 200) {
  cog::Rng rng(seed);
  cv::Mat f(128, 128, CV_8UC3);
  for (int y = 0; y < f.rows; ++y)
    for (int x = 0; x < f.cols; ++x) {
      const auto v = static_cast<unsigned char>(lo + rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
      f.at<cv::Vec3b>(y, x) = cv::Vec3b(v, v, v);
    }
  return f;
}

}  // namespace cog::perception::testing
