#pragma once
// Skin-tone filter (thesis §4.2.4, formula as in DESIGN.md). For R', G', B' in 0..255,
// where 1.05G' < R' < 2.0G', 0.9B' < R' < 2.0B' and 20 < R' < 250,
//   S = 2.5(0.000968R'^2 + 0.217R' - 0.000501G'^2 - 0.364G' - 0.00287B'^2 + 0.906B' - 50.1)
// clipped to [0, 255]; elsewhere S = 0. Region growing over S: a region is an
// 8-connected set of pixels with S >= grow_threshold containing a seed with S >= seed_threshold.
#include <vector>

#include <opencv2/core.hpp>

#include "perception/region.hpp"

namespace cog::perception {

/// The skin-tonedness S (0..255) of one R'G'B' pixel (each 0..255); the reference formula.
double skin_tone_value(double r, double g, double b);

/// Constant parameters of the skin filter.
struct SkinParams {
  int width = 128, height = 128;  ///< frame size (pixels)
  double seed_threshold = 60;     ///< S (0..255) a region must reach somewhere (region-growing seed)
  double grow_threshold = 20;     ///< S (0..255) a pixel needs to join a region
  int min_area_px = 6;            ///< smallest region reported (pixels)
  std::size_t max_regions = kMaxRegions;  ///< regions reported per frame (thesis: 5)
};

/// Last outputs and scratch images of the skin filter.
struct SkinState {
  cv::Mat skin;  ///< CV_32F image of S (0..255) of the last frame
  cv::Mat mask;  ///< CV_8U pixels with S >= grow_threshold (0/255)
  std::vector<Region> regions;  ///< last regions, strongest first
  cv::Mat f, planes[3], sq[3], cond, tmp, tmp2;
  ComponentScratch scratch;
};

/// Computes S for every pixel of an RGB frame into `skin` (CV_32F, 0..255) with OpenCV
/// operations: three per-channel lookup tables for the polynomial (S is a sum of one
/// quadratic per channel) and exact 16-bit comparisons for the constraint. `scratch`
/// holds the intermediate planes.
void compute_skin_tone(const cv::Mat& rgb, cv::Mat& skin, SkinState& scratch);

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const SkinParams& p);

/// Runs the filter on one RGB frame; returns its regions (bounding boxes, strength =
/// summed S / 255), strongest first. Bad frame -> cog::InputError, state unchanged.
const std::vector<Region>& skin_step(const SkinParams& p, SkinState& s, const cv::Mat& rgb);

}  // namespace cog::perception
