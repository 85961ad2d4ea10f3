#pragma once
// Vergence (thesis §4.2.3): the disparity (pixels) between the right and left wide
// images at the target turns into a corrective velocity for the left eye, so the left
// eye follows what the (dominant) right eye fixates. The eyes' differential pan then
// gives the target's distance. Disparity is found by template matching the patch
// around the target in the right image along a horizontal strip of the left image
// (cv::matchTemplate, TM_SQDIFF). The thesis runs this loop at 20 frames per second.
#include <opencv2/core.hpp>

#include "perception/gaze.hpp"

namespace cog::perception {

/// Constant parameters of the disparity measurement and vergence loop.
struct VergenceParams {
  int width = 128, height = 128;  ///< frame size (pixels)
  int patch_size = 12;            ///< side of the matched patch around the target (pixels)
  int max_disparity_px = 40;      ///< horizontal search range, each way (pixels)
  int vertical_slack_px = 2;      ///< vertical search range, each way (pixels), for small misalignment
  double max_rms_error = 30;      ///< worst acceptable match, RMS grey levels per channel
  double gain = 3.0;              ///< left-eye velocity per radian of angular disparity (1/s)
  double max_speed = 3.0;         ///< left-eye speed limit (rad/s)
  double baseline_m = 0.1;        ///< distance between the eyes' pan axes (m); our guess, set from the robot model
};

/// Result of one disparity measurement.
struct Disparity {
  bool valid = false;        ///< a good enough match was found
  cv::Point2d left_pixel;    ///< where the target appears in the left image (pixels)
  double disparity_px = 0;   ///< left x - right x (pixels); > 0 when the left eye looks too far left
  double rms_error = 0;      ///< RMS grey-level error of the best match
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const VergenceParams& p);

/// Finds the right image's patch at `target` (pixels) in the left image. Both frames
/// CV_8UC3 RGB of the configured size; bad input -> cog::InputError.
Disparity measure_disparity(const VergenceParams& p, const cv::Mat& right, const cv::Mat& left, cv::Point target);

/// Left-eye pan velocity (rad/s) that removes the angular disparity between where the
/// target appears in the left image and where it appears in the right one.
double vergence_velocity(const VergenceParams& p, const CameraModel& camera, const Disparity& d, cv::Point2d right_pixel);

/// Distance (m) from the midpoint between the eyes to the point where the two lines of
/// sight cross in the plane of the eyes: eye pans (rad, + left) plus each eye's retinal
/// offset of the target (rad). +infinity if the lines do not converge in front.
double target_distance(double baseline_m, double left_pan, double right_pan);

}  // namespace cog::perception
