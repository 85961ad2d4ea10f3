#pragma once
// Tracker (thesis §4.2.5): records a 6x6 patch around the target given by attention and
// finds it again in each new frame by correlation within a 10x10 region of candidate
// positions around its anticipated place (last place + the image shift expected from
// head and eye motion). The matching region becomes the new patch. When the best match
// is poor the target is lost and a new one is taken from the attention maximum.
//
// Match measure: sum of squared RGB differences (cv::matchTemplate TM_SQDIFF), reported
// as an RMS error in grey levels per channel, rms = sqrt(SSD / (6*6*3)). The target is
// lost when rms > max_rms_error (default 30 grey levels, about 12% of full scale: a
// patch that has merely moved or dimmed a little still matches; a patch that has left
// for a plain background does not). Equally good matches (a uniform patch inside a
// uniform object) go to the candidate nearest the prediction, so the target does not drift.
// The 10x10 candidates are displacements -5..+4 from the prediction in x and y.
#include <opencv2/core.hpp>

namespace cog::perception {

/// Constant parameters of the tracker.
struct TrackerParams {
  int width = 128, height = 128;  ///< frame size (pixels)
  int patch_size = 6;             ///< side of the target patch (pixels); thesis: 6
  int search_size = 10;           ///< side of the square of candidate positions (pixels); thesis: 10
  double max_rms_error = 30;      ///< worst acceptable match, RMS grey levels per channel (0..255)
  /// Longest a target is held before a new one is taken from attention (frames; 0 = no
  /// limit). Our choice, 3 s at 30 Hz, after the thesis' "a new target will usually get
  /// its attention every few seconds"; it keeps the tracker from holding a blank patch forever.
  long max_frames_tracked = 90;
  /// Texture floor (grey levels, 0..255): a patch whose standard deviation, averaged over
  /// its three channels, is below this is textureless. Such a patch is not acquired, and a
  /// match onto one counts as a loss: a blank patch matches itself anywhere on a blank
  /// surface, so it does not locate anything. 0 = off (the thesis' tracker has no such
  /// test; ours, for noise-free rendered frames with large flat floors and walls).
  double min_patch_std = 0;
  /// Contrast-relative loss threshold: a match is also good enough when its RMS error is at
  /// most this times the old patch's standard deviation (patch_std). A small high-contrast
  /// target (a red ball on the blue floor) that moves by a fraction of a pixel changes its
  /// edge pixels by half its contrast, far above max_rms_error, while a patch that lands on
  /// a plain background errs by more than its whole contrast. 0 = off (absolute test only).
  double max_relative_error = 0;
};

/// The current target.
struct TrackerState {
  bool tracking = false;
  cv::Point position{-1, -1};  ///< target pixel; the patch covers position - patch_size/2 .. + patch_size/2 - 1
  cv::Mat patch;               ///< CV_8UC3 target patch (RGB), patch_size x patch_size
  long frames_tracked = 0;     ///< frames since the target was acquired
  long acquisitions = 0;       ///< targets acquired so far
  cv::Mat result;              ///< scratch
};

/// Output of one tracker step.
struct TrackerOutput {
  bool tracking = false;       ///< a target is held after this step
  cv::Point position{-1, -1};  ///< target pixel (valid when tracking)
  bool lost = false;           ///< the previous target was lost this step
  bool acquired = false;       ///< a new target was taken from attention this step
  bool expired = false;        ///< the previous target was dropped after max_frames_tracked
  bool refused = false;        ///< attention's centre was textureless (see min_patch_std), nothing acquired
  double rms_error = 0;        ///< RMS error of this step's match (grey levels); 0 on acquisition
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const TrackerParams& p);

/// The patch rectangle for a target at `position`, shifted to lie inside the frame.
cv::Rect patch_rect(const TrackerParams& p, cv::Point position);

/// One frame: search for the patch around position + expected_shift (pixels, from head
/// and eye motion; use (0,0) when still); if lost or idle, acquire at `attention_centre`
/// when `attention_valid`. Bad frame or non-finite shift -> cog::InputError, state unchanged.
TrackerOutput tracker_step(const TrackerParams& p, TrackerState& s, const cv::Mat& rgb, cv::Point attention_centre,
                           bool attention_valid, cv::Point2f expected_shift);

/// Mean over the channels of the standard deviation of a CV_8UC3 patch (grey levels).
double patch_std(const cv::Mat& patch);

/// Drops the current target (e.g. when higher levels want a new one).
void tracker_release(TrackerState& s);

}  // namespace cog::perception
