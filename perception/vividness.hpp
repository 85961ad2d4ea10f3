#pragma once
// Vividness filter (thesis §4.2.4): regions of high chroma, which make Cog notice
// brightly coloured toys. Chroma of an R'G'B' pixel = max(R', G', B') - min(R', G', B')
// (0..255): 0 for greys, 255 for a saturated primary.
#include <vector>

#include <opencv2/core.hpp>

#include "perception/region.hpp"

namespace cog::perception {

/// Constant parameters of the vividness filter.
struct VividnessParams {
  int width = 128, height = 128;  ///< frame size (pixels)
  double chroma_threshold = 60;   ///< chroma (0..255) a pixel needs to count as vivid
  int open_radius_px = 1;         ///< radius of the morphological opening that removes speckle (0 = none)
  int min_area_px = 6;            ///< smallest region reported (pixels)
  std::size_t max_regions = kMaxRegions;  ///< regions reported per frame (thesis: 5)
};

/// Last outputs and scratch images of the vividness filter.
struct VividnessState {
  cv::Mat chroma;  ///< CV_8U chroma image of the last frame (0..255)
  cv::Mat mask;    ///< CV_8U vivid pixels after opening (0/255)
  std::vector<Region> regions;  ///< last regions, strongest first
  cv::Mat planes[3], tmp_max, tmp_min, kernel;
  ComponentScratch scratch;
};

/// Computes the chroma image max(R,G,B) - min(R,G,B) of an RGB frame into `chroma` (CV_8U).
void compute_chroma(const cv::Mat& rgb, cv::Mat& chroma, cv::Mat planes[3], cv::Mat& tmp_max, cv::Mat& tmp_min);

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const VividnessParams& p);

/// Runs the filter on one RGB frame (CV_8UC3, p.width x p.height); returns the regions
/// (bounding boxes, strength = summed chroma / 255), strongest first. Bad frame ->
/// cog::InputError, state unchanged.
const std::vector<Region>& vividness_step(const VividnessParams& p, VividnessState& s, const cv::Mat& rgb);

}  // namespace cog::perception
