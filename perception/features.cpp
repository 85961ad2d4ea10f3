#include "perception/features.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"
#include "perception/skin_tone.hpp"
#include "perception/vividness.hpp"

namespace cog::perception {

const std::array<const char*, kFeatureCount> kFeatureNames = {"red", "green", "blue", "vividness", "skin", "motion"};

void validate(const FeatureParams& p) {
  COG_REQUIRE(p.window >= 1 && p.window <= 128, "FeatureParams.window must be in [1, 128], got " << p.window);
}

cv::Rect feature_window(const FeatureParams& p, cv::Size size, cv::Point centre) {
  const int w = std::min({p.window, size.width, size.height});
  return {std::clamp(centre.x - w / 2, 0, size.width - w), std::clamp(centre.y - w / 2, 0, size.height - w), w, w};
}

FeatureVector target_features(const FeatureParams& p, const cv::Mat& rgb, const cv::Mat& chroma, const cv::Mat& skin,
                              const cv::Mat& moving, cv::Point centre) {
  validate(p);
  COG_REQUIRE(!rgb.empty() && rgb.type() == CV_8UC3, "features: frame must be CV_8UC3");
  COG_REQUIRE(chroma.type() == CV_8UC1 && chroma.size() == rgb.size(), "features: chroma must be CV_8U, frame-sized");
  COG_REQUIRE(skin.type() == CV_32FC1 && skin.size() == rgb.size(), "features: skin must be CV_32F, frame-sized");
  COG_REQUIRE(moving.type() == CV_8UC1 && moving.size() == rgb.size(), "features: motion mask must be CV_8U, frame-sized");
  COG_REQUIRE(centre.x >= 0 && centre.x < rgb.cols && centre.y >= 0 && centre.y < rgb.rows,
              "features: centre (" << centre.x << ", " << centre.y << ") is outside the frame");
  const cv::Rect r = feature_window(p, rgb.size(), centre);
  const cv::Scalar c = cv::mean(rgb(r));
  return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, cv::mean(chroma(r))[0] / 255.0, cv::mean(skin(r))[0] / 255.0,
          cv::mean(moving(r))[0] / 255.0};
}

FeatureVector compute_features(const FeatureParams& p, const cv::Mat& rgb, const cv::Mat& previous_rgb,
                               cv::Point centre, double motion_threshold) {
  COG_REQUIRE(!rgb.empty() && rgb.type() == CV_8UC3, "features: frame must be CV_8UC3");
  COG_REQUIRE(previous_rgb.empty() || (previous_rgb.type() == CV_8UC3 && previous_rgb.size() == rgb.size()),
              "features: previous frame must be empty or match the frame");
  VividnessState v;
  compute_chroma(rgb, v.chroma, v.planes, v.tmp_max, v.tmp_min);
  SkinState s;
  compute_skin_tone(rgb, s.skin, s);
  cv::Mat moving = cv::Mat::zeros(rgb.size(), CV_8U);
  if (!previous_rgb.empty()) {
    cv::Mat a, b, d;
    cv::cvtColor(rgb, a, cv::COLOR_RGB2GRAY);
    cv::cvtColor(previous_rgb, b, cv::COLOR_RGB2GRAY);
    cv::absdiff(a, b, d);
    cv::threshold(d, moving, motion_threshold, 255, cv::THRESH_BINARY);
  }
  return target_features(p, rgb, v.chroma, s.skin, moving, centre);
}

}  // namespace cog::perception
