#pragma once
// Log-polar images (thesis §4.2.2). Cog's vision ran much of its processing on a
// log-polar transform: full resolution at the centre, coarse at the periphery, so a 16 kB
// 128x128 frame becomes 8 kB and the filters run on half the pixels. Here the transform
// is cv::warpPolar with WARP_POLAR_LOG; the default 64 (log-radius) x 128 (angle) grid is
// exactly the thesis' 8 kB for 16 kB.
//
// Where it pays: a foveated view centred on the tracker's target, for consumers that
// look closely at the target (object appearance, features with a fovea-weighted
// context), carries full detail at the target in half the bytes. It does NOT pay, on a
// modern core, for our 128x128 saliency filters: the bench (perception_bench) measures
// the warp itself costing about as much as running a filter on the full frame, so the
// pipeline runs its filters on rectilinear frames and makes the log-polar fovea an
// optional output (VisionParams::log_polar_fovea).
#include <opencv2/core.hpp>

namespace cog::perception {

/// Constant parameters of the log-polar transform.
struct LogPolarParams {
  int rho_bins = 64;         ///< samples along log-radius (columns of the output)
  int theta_bins = 128;      ///< samples around the circle (rows of the output)
  double max_radius_px = 64; ///< radius mapped to the last column (pixels)
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const LogPolarParams& p);

/// Log-polar image of `src` (any type warpPolar takes) around `centre` (pixels), into
/// `dst` (theta_bins rows x rho_bins cols, same type), bilinear, zero outside.
void to_log_polar(const LogPolarParams& p, const cv::Mat& src, cv::Point2f centre, cv::Mat& dst);

/// Log-polar coordinates (col = rho, row = theta) of image point `pt` around `centre`;
/// the forward mapping of to_log_polar: rho = rho_bins * ln(r) / ln(max_radius),
/// theta = theta_bins * angle / 2pi, angle in [0, 2pi) measured from +x toward +y (down).
cv::Point2f image_to_log_polar(const LogPolarParams& p, cv::Point2f centre, cv::Point2f pt);

/// Image point of log-polar coordinates `lp` (col = rho, row = theta) around `centre`.
cv::Point2f log_polar_to_image(const LogPolarParams& p, cv::Point2f centre, cv::Point2f lp);

}  // namespace cog::perception
