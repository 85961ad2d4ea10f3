#pragma once
// The whole vision front end for one frame of the right wide camera (thesis Fig. 4-5):
// vividness, skin and motion filters -> attention map -> tracker (anticipating the image
// shift caused by the head's motion since the last frame) -> target features and gaze
// angles in the shoulder frame. A module wrapper only has to feed frames and head poses
// and publish the output. Frames are CV_8UC3 RGB (see region.hpp).
#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/attention.hpp"
#include "perception/features.hpp"
#include "perception/gaze.hpp"
#include "perception/log_polar.hpp"
#include "perception/motion.hpp"
#include "perception/skin_tone.hpp"
#include "perception/tracker.hpp"
#include "perception/vergence.hpp"
#include "perception/vividness.hpp"

namespace cog::perception {

/// Constant parameters of the pipeline (each stage's own, plus the camera).
struct VisionParams {
  int width = 128, height = 128;  ///< frame size (pixels); copied into the stages by make_vision_params
  VividnessParams vividness;
  SkinParams skin;
  MotionParams motion;
  AttentionParams attention;
  TrackerParams tracker;
  FeatureParams features;
  VergenceParams vergence;        ///< used when a left wide frame is given
  CameraModel camera;             ///< the right (and left) wide camera
  /// A held target whose saliency (target_saliency) has fallen below this fraction of the
  /// attention maximum is dropped and a new one taken (0 = never). Our addition: without it the tracker can
  /// hold a blank patch where an object used to be (a blank patch always matches itself).
  double switch_saliency_ratio = 0.1;
  /// The head counts as still in a frame when its motion since the last frame shifted the
  /// image centre by at most this (pixels, from the two head poses; see expected_pixel_shift).
  double still_shift_px = 0.5;
  /// Thesis §4.2.4: "the motion detection algorithm is useless when the eyes are moving".
  /// When true, in a frame where the head was not still the motion filter's regions are
  /// dropped (not added to attention, not reported); the filter still sees the frame.
  bool gate_motion = true;
  /// Thesis §4.2.4: "the eyes and head are stationary for a few moments before a new target
  /// is acquired". A new target is taken from attention only once the head has been still
  /// for this many consecutive frames (0 = at once). 3 frames = 0.1 s at 30 Hz, our choice.
  int acquire_still_frames = 3;
  bool log_polar_fovea = false;   ///< also produce a log-polar view around the target
  LogPolarParams log_polar;
};

/// Default parameters for frames of the given size (every stage set to that size).
VisionParams make_vision_params(int width = 128, int height = 128);

/// A salient region as the eye/saliency module forwards it: gaze angles (shoulder frame).
struct GazeRegion {
  GazeAngles centre;      ///< gaze direction of the region's centre (rad)
  double width_rad = 0;   ///< angular width: between the box's left and right edges (rad)
  double height_rad = 0;  ///< angular height: between its top and bottom edges (rad)
  double strength = 0;    ///< the filter's strength (see Region)
};

/// A region's gaze angles and angular size seen by the right camera at `pose`.
GazeRegion region_to_gaze(const CameraModel& camera, const HeadPose& pose, const Region& r);

/// All stage states, plus the head pose of the previous frame.
struct VisionState {
  VividnessState vividness;
  SkinState skin;
  MotionState motion;
  AttentionState attention;
  TrackerState tracker;
  bool has_pose = false;
  HeadPose last_pose{};
  long still_frames = 0;  ///< consecutive frames, up to this one, in which the head was still (before the first frame it counts as having been still long enough)
  long frames = 0;
};

/// Everything one frame yields.
struct VisionOutput {
  FilterRegions regions;                                ///< per filter (Filter order), strongest first
  std::array<std::vector<GazeRegion>, kFilterCount> region_gaze;  ///< regions as shoulder-frame gaze, same order
  bool motion_suppressed = false;                       ///< the motion filter saw too much motion
  bool head_still = true;                               ///< the head was still since the last frame (see still_shift_px)
  bool motion_gated = false;                            ///< motion regions were dropped: the head moved (gate_motion)
  bool may_acquire = true;                              ///< the head was still long enough to take a new target
  AttentionOutput attention;                            ///< the centre of attention (pixels)
  TrackerOutput tracker;                                ///< the tracked target (pixels)
  bool switched = false;                                ///< the held target was dropped as no longer salient
  cv::Point2f expected_shift;                           ///< image shift anticipated from head motion (pixels)
  bool target_valid = false;                            ///< tracker holds a target
  GazeAngles target_gaze;                               ///< target as shoulder-frame gaze (rad), if valid
  FeatureVector features{};                             ///< features of the target window (0..1), if valid
  cv::Mat fovea;                                        ///< log-polar view around the target, if enabled and valid
  Disparity disparity;                                  ///< target disparity, if a left frame was given and a target is held
  double left_eye_vergence_velocity = 0;                ///< left-eye correction (rad/s), 0 without a valid disparity
  double target_distance_m = 0;                         ///< from the eyes' lines of sight (m); +inf if not converging; 0 if unknown
};

/// Checks every stage's parameters and that their frame sizes agree; throws cog::InputError.
void validate(const VisionParams& p);

/// Saliency of the held target: the attention map's maximum over the target's patch
/// (saliency units). The patch, not its centre pixel: the tracker often sits on the edge of
/// a small object, just outside the object's box. Throws cog::InputError without a target.
double target_saliency(const VisionParams& p, const VisionState& s);

/// Processes one right wide RGB frame seen at head pose `pose` (rad); with a left wide
/// frame (same size) also the target's disparity, the left eye's vergence velocity and
/// the target distance. Bad frames, pose or params -> cog::InputError before any state changes.
VisionOutput vision_step(const VisionParams& p, VisionState& s, const cv::Mat& rgb, const HeadPose& pose,
                         const cv::Mat& left = cv::Mat());

}  // namespace cog::perception
