#pragma once
// Vividness filter (thesis §4.2.4): regions of high chroma, which make Cog notice
// brightly coloured toys. Chroma of an R'G'B' pixel = max(R', G', B') - min(R', G', B')
// (0..255): 0 for greys, 255 for a saturated primary.
//
// A region is a connected area of one vivid colour: the vivid pixels are split by hue
// into hue_sectors equal sectors (the first centred on red) and each sector is labelled
// on its own (our reading of "regions with high chroma content"; with a single mask a red
// toy held in front of the blue floor would merge into the floor's box).
#include <vector>

#include <opencv2/core.hpp>

#include "perception/region.hpp"

namespace cog::perception {

/// Constant parameters of the vividness filter.
struct VividnessParams {
  int width = 128, height = 128;  ///< frame size (pixels)
  double chroma_threshold = 110;  ///< chroma (0..255) a pixel needs to count as vivid
  int open_radius_px = 1;         ///< radius of the morphological opening that removes speckle (0 = none)
  int min_area_px = 6;            ///< smallest region reported (pixels)
  std::size_t max_regions = kMaxRegions;  ///< regions reported per frame (thesis: 5)
  /// Hue sectors the vivid pixels are split into before labelling (1 = all hues together;
  /// 12 = 30 degrees each: red, orange, yellow, ... so brown wood and skin, orange at
  /// 20-30 degrees, stay apart from a red toy at 0 degrees).
  int hue_sectors = 12;
};

/// Last outputs and scratch images of the vividness filter.
struct VividnessState {
  cv::Mat chroma;  ///< CV_8U chroma image of the last frame (0..255)
  cv::Mat mask;    ///< CV_8U vivid pixels after opening (0/255)
  std::vector<Region> regions;  ///< last regions, strongest first
  cv::Mat planes[3], tmp_max, tmp_min, kernel;
  cv::Mat hsv, hue, sector, sector_mask, sector_lut;  ///< hue sector per pixel (CV_8U, 0..hue_sectors-1) and scratch
  ComponentScratch scratch;
};

/// Computes the chroma image max(R,G,B) - min(R,G,B) of an RGB frame into `chroma` (CV_8U).
void compute_chroma(const cv::Mat& rgb, cv::Mat& chroma, cv::Mat planes[3], cv::Mat& tmp_max, cv::Mat& tmp_min);

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const VividnessParams& p);

/// Hue sector (0..sectors-1) of an OpenCV 8-bit hue h (0..179, 2 degrees per unit):
/// floor((2h + 180/sectors) / (360/sectors)) mod sectors, so sector 0 is centred on red.
int hue_sector(int h, int sectors);

/// Runs the filter on one RGB frame (CV_8UC3, p.width x p.height); returns the regions
/// (bounding boxes of one-hue-sector components, strength = summed chroma / 255),
/// strongest first (ties: lower sector first, then raster order). Bad frame ->
/// cog::InputError, state unchanged.
const std::vector<Region>& vividness_step(const VividnessParams& p, VividnessState& s, const cv::Mat& rgb);

}  // namespace cog::perception
