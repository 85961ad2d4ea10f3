#pragma once
// Motion filter (thesis §4.2.4, Marjanović's own): each new frame is subtracted from the
// previous one; the difference is thresholded, dilated and tagged into 8-connected
// regions. Each region's orientation and its extents along the major and minor axes
// (from image moments) give a rotated bounding box. Its salient disc is centred halfway
// between the centroid and the end of the major axis nearest the image's upper-left
// corner, with radius equal to the minor (half-)axis. If too much of the frame moves the
// camera is assumed to have moved and the output is suppressed.
#include <vector>

#include <opencv2/core.hpp>

#include "perception/region.hpp"

namespace cog::perception {

/// Constant parameters of the motion filter.
struct MotionParams {
  int width = 128, height = 128;      ///< frame size (pixels)
  double diff_threshold = 20;         ///< grey-level difference (0..255) that counts as motion (strictly above)
  int dilate_radius_px = 2;           ///< half-size of the square dilation kernel (pixels; 0 = none)
  int min_area_px = 8;                ///< smallest region kept, after dilation (pixels)
  double max_moving_fraction = 0.25;  ///< fraction of moving pixels (before dilation) above which output is suppressed
  std::size_t max_regions = kMaxRegions;  ///< regions reported per frame (thesis: 5)
};

/// Oriented description of one moving region (pixels, radians; image axes x right, y down).
struct MotionBlob {
  cv::Point2f centroid;  ///< centroid of the dilated region
  double angle = 0;      ///< orientation of the major axis, atan2 in image axes (rad, in (-pi/2, pi/2])
  double major = 0;      ///< half-extent along the major axis: centroid to the far pixel edge, max of both ends (px)
  double minor = 0;      ///< half of the full extent along the minor axis (px)
  cv::Point2f major_end; ///< end of the major axis nearest the upper-left corner (px)
};

/// Previous frame and last outputs of the motion filter.
struct MotionState {
  bool has_previous = false;
  cv::Mat previous_grey;  ///< CV_8U luma of the last frame seen (the "previous" for the next one)
  cv::Mat moving;         ///< CV_8U thresholded difference of the last frame (0/255), before dilation
  cv::Mat dilated;        ///< CV_8U moving pixels after dilation (0/255)
  double moving_fraction = 0;  ///< fraction of pixels in `moving` last frame
  bool suppressed = false;     ///< last frame had too much motion
  std::vector<Region> regions;    ///< last salient discs, strongest (largest) first
  std::vector<MotionBlob> blobs;  ///< oriented boxes matching `regions`
  cv::Mat grey, diff, kernel;
  ComponentScratch scratch;
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const MotionParams& p);

/// Oriented extents of one region given as a CV_8U mask `component` (non-zero pixels
/// belong to it) whose top-left is at `offset` in the frame.
MotionBlob describe_blob(const cv::Mat& component, cv::Point offset);

/// Runs the filter on one RGB frame; returns up to max_regions salient discs (strength =
/// region area in pixels). The first frame only primes the state (no regions). Bad
/// frame -> cog::InputError, state unchanged.
const std::vector<Region>& motion_step(const MotionParams& p, MotionState& s, const cv::Mat& rgb);

}  // namespace cog::perception
