#pragma once
// Attention (thesis §4.2.4): a 128x128 saliency map. Each frame the map is multiplied by
// the decay factor delta, then for every region reported by filter f (weight w_f),
// w_f (1 - delta) is added to each pixel inside the region (box or disc). A region that
// stays put therefore converges to w_f. The location of the map's maximum is the new
// centre of attention; since boxes add uniformly, the maximum is usually a plateau, and
// the centre is the centroid of the (8-connected) plateau holding the first maximum in
// raster order, rounded to the nearest pixel (cvRound: halves to even). The first raster
// maximum itself would be a box's top-left corner, often outside the object. Weights are run-time settable; a weight of 0 lesions a filter.
#include <array>
#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/region.hpp"

namespace cog::perception {

/// The saliency filters, in the order used by every per-filter array.
enum class Filter : std::size_t { kVividness = 0, kSkin = 1, kMotion = 2 };
inline constexpr std::size_t kFilterCount = 3;
/// Names of the filters ("vividness", "skin", "motion"), index-aligned with Filter.
extern const std::array<const char*, kFilterCount> kFilterNames;

/// Regions reported by each filter this frame, indexed by Filter.
using FilterRegions = std::array<std::vector<Region>, kFilterCount>;

/// Constant parameters of the attention map.
struct AttentionParams {
  int width = 128, height = 128;  ///< map size (pixels), equal to the frame size
  double decay = 0.8;             ///< delta: factor the map is multiplied by each frame (0..1); our choice
  /// Initial filter weights (saliency units); the thesis favours motion.
  std::array<double, kFilterCount> initial_weights{1.0, 1.0, 2.0};
};

/// The saliency map and the current weights.
struct AttentionState {
  cv::Mat map;  ///< CV_32F saliency map (saliency units); empty until the first step
  std::array<double, kFilterCount> weights{};  ///< current weights; set from params at the first step
  bool weights_set = false;
  long frames = 0;
  cv::Mat disc_mask, plateau;  ///< scratch
};

/// Output of one attention step.
struct AttentionOutput {
  cv::Point centre{-1, -1};  ///< centroid pixel of the maximal plateau; (-1,-1) if none
  cv::Point first_max{-1, -1};  ///< first maximum in raster order (pixels)
  double value = 0;          ///< saliency at the centre
  bool valid = false;        ///< true when the maximum is > 0
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const AttentionParams& p);

/// Sets filter f's weight (>= 0, finite; 0 lesions the filter). Throws cog::InputError
/// on a bad value, leaving the weights unchanged.
void set_weight(const AttentionParams& p, AttentionState& s, Filter f, double weight);

/// Decays the map, adds each filter's regions with its weight, and returns the maximum.
/// Regions may extend past the border (they are clipped); a region with a non-finite
/// centre or radius throws cog::InputError and changes nothing.
AttentionOutput attention_step(const AttentionParams& p, AttentionState& s, const FilterRegions& regions);

}  // namespace cog::perception
