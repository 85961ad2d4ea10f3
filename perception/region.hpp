#pragma once
// Salient regions reported by the saliency filters (thesis §4.2.4), and the helpers
// they share: frame validation and connected-component extraction.
//
// Frames everywhere in cog::perception are cv::Mat CV_8UC3 in **RGB** channel order
// (not OpenCV's usual BGR), 128x128 by default. Pixel coordinates: x to the right,
// y down, origin at the top-left pixel's centre (so pixel (i, j) is at x = j, y = i).
#include <cstddef>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace cog::perception {

/// Maximum number of regions a filter reports per frame (thesis: up to five).
inline constexpr std::size_t kMaxRegions = 5;

/// One salient region: a bounding box (vividness, skin) or a disc (motion).
struct Region {
  enum class Shape { kBox, kDisc };
  Shape shape = Shape::kBox;
  cv::Point2f centre;   ///< centroid of the box's pixels, or the disc's centre (pixels)
  cv::Rect box;         ///< bounding box (pixels); for a disc, the box around the disc
  float radius = 0.f;   ///< disc radius (pixels); 0 for a box
  double area = 0.0;    ///< pixels in the region's connected component
  double strength = 0.0;  ///< sum of the filter response over the component / 255 (pixel-equivalents)
};

/// Throws cog::InputError unless `frame` is a non-empty CV_8UC3 image of the given size;
/// `what` names the argument in the message.
void require_rgb_frame(const cv::Mat& frame, int width, int height, const std::string& what);

/// Scratch images for regions_from_mask, kept in filter states to avoid reallocation.
struct ComponentScratch {
  cv::Mat labels, stats, centroids, component;
  cv::Point offset;  ///< frame position of labels(0, 0) (labels cover only the mask's bounding box)
};

/// 8-connected labelling of `mask` (CV_8U) restricted to its nonzero bounding box (for
/// speed: labelling costs the same per pixel whatever the content). Fills sc.labels,
/// sc.stats (boxes in frame coordinates), sc.centroids (frame coordinates) and
/// sc.offset; returns the number of labels including background (1 if the mask is empty).
int label_components(const cv::Mat& mask, ComponentScratch& sc);

/// Labels the 8-connected components of `mask` (CV_8U, nonzero = in), keeps those with at
/// least `min_area` pixels whose peak `response` (CV_8U or CV_32F, 0..255) reaches
/// `seed_threshold`, and returns the strongest `max_regions` as boxes, sorted by
/// strength (descending; ties by position in raster order).
std::vector<Region> regions_from_mask(const cv::Mat& mask, const cv::Mat& response, int min_area,
                                      double seed_threshold, std::size_t max_regions, ComponentScratch& scratch);

}  // namespace cog::perception
