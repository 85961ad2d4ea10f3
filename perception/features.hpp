#pragma once
// Target features (thesis §4.2.6, eye/features): a six-vector (red, green, blue,
// vividness, skin tone, motion), each 0..1, averaged over the 16x16 window centred on
// the tracker's target, computed like the saliency filters: colour = mean channel / 255,
// vividness = mean chroma / 255, skin = mean S / 255, motion = fraction of the window's
// pixels whose frame difference exceeds the motion threshold.
#include <array>
#include <cstddef>

#include <opencv2/core.hpp>

namespace cog::perception {

inline constexpr std::size_t kFeatureCount = 6;
/// Feature names: red, green, blue, vividness, skin, motion.
extern const std::array<const char*, kFeatureCount> kFeatureNames;
/// One feature vector, each entry 0..1, indexed as kFeatureNames.
using FeatureVector = std::array<double, kFeatureCount>;

/// Constant parameters of the feature extractor.
struct FeatureParams {
  int window = 16;  ///< side of the averaging window (pixels); thesis: 16
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const FeatureParams& p);

/// The averaging window around `centre`: x in [cx - w/2, cx + w/2 - 1], shifted to lie
/// inside a frame of `size`.
cv::Rect feature_window(const FeatureParams& p, cv::Size size, cv::Point centre);

/// Features from the filters' images of one frame: `rgb` CV_8UC3, `chroma` CV_8U
/// (0..255), `skin` CV_32F (0..255), `moving` CV_8U (0/255), all of one size. Throws
/// cog::InputError on mismatched images or a centre outside the frame.
FeatureVector target_features(const FeatureParams& p, const cv::Mat& rgb, const cv::Mat& chroma, const cv::Mat& skin,
                              const cv::Mat& moving, cv::Point centre);

/// Stand-alone version: computes chroma, skin and motion (threshold `motion_threshold`
/// grey levels against `previous_rgb`; no motion if it is empty) itself.
FeatureVector compute_features(const FeatureParams& p, const cv::Mat& rgb, const cv::Mat& previous_rgb,
                               cv::Point centre, double motion_threshold = 20);

}  // namespace cog::perception
