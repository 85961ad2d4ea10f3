#pragma once
// Pure helpers for perception experiments (e.g. the MuJoCo-rendered tracking and touch
// runs done elsewhere): scoring a gaze trace against the true target direction, pixel
// tracking error, target hold times, and the time constant of a decaying response.
#include <vector>

#include <opencv2/core.hpp>

#include "perception/gaze.hpp"

namespace cog::perception {

/// One sample of a gaze-tracking run.
struct GazeSample {
  double time_s = 0;   ///< robot time (s); samples must be in increasing time
  GazeAngles target;   ///< true direction of the target (rad, shoulder frame)
  GazeAngles gaze;     ///< where the robot looked (rad, shoulder frame)
};

/// Scores of a gaze-tracking run.
struct GazeScore {
  double rms_error_rad = 0;      ///< RMS over samples of the angle between gaze and target (rad)
  double max_error_rad = 0;      ///< largest such angle (rad)
  double time_on_target_s = 0;   ///< time with error <= tolerance (s): sample i counts for t[i+1]-t[i]
  double fraction_on_target = 0; ///< time_on_target_s / (t_last - t_first); 0 if the span is 0
  double first_on_target_s = -1; ///< time of the first sample on target (s); -1 if never
};

/// Angle between two gaze directions (rad, 0..pi).
double angle_between(GazeAngles a, GazeAngles b);

/// Scores a trace; on target means angle_between <= tolerance_rad. Throws
/// cog::InputError on an empty trace, non-finite values or decreasing times.
GazeScore score_gaze_trace(const std::vector<GazeSample>& trace, double tolerance_rad);

/// RMS distance (pixels) between tracked and true pixel positions (same length, non-empty).
double rms_pixel_error(const std::vector<cv::Point2f>& tracked, const std::vector<cv::Point2f>& truth);

/// Mean number of frames a target was held, from per-frame "acquired" flags: the run is
/// cut at each acquisition; frames before the first acquisition are ignored. 0 if none.
double mean_hold_frames(const std::vector<bool>& acquired_per_frame);

/// Time constant tau (s) of an exponential decay v = v0 exp(-t/tau), by least squares on
/// log(v) over the samples with v > floor. Throws cog::InputError with fewer than two
/// such samples, mismatched lengths, or a non-decaying fit.
double decay_time_constant(const std::vector<double>& times_s, const std::vector<double>& values, double floor = 1e-6);

}  // namespace cog::perception
