#pragma once
// Camera model and head kinematics (rotation only): retinotopic pixel <-> gaze angle in
// the shoulder frame (thesis §4.2.6: "everything visual is expressed as 2-d gaze angle
// relative to the coordinate frame of the shoulders").
//
// Frames are right-handed, x forward, y left, z up. Gaze angles: pan positive to the
// left (about +z), tilt positive up. A pinhole camera looks along its +x; image x grows
// to the right (-y), image y grows down (-z); the optical centre is the middle of the
// frame ((W-1)/2, (H-1)/2). Joint chain from shoulders to the camera (angles in rad):
//   R = Ry(lean) Rz(neck_pan) Ry(-neck_tilt) Rx(neck_roll) Ry(-eye_tilt) Rz(eye_pan)
// so neck_lean > 0 leans forward (gaze pitches down), neck_tilt and eye_tilt > 0 look
// up, pans > 0 turn left, neck_roll > 0 rolls the head toward its right (about +x).
// Translations (neck length, eye offsets) are ignored: angles are exact for distant
// targets and, as in the thesis, increasingly approximate off-centre for near ones.
#include <array>
#include <cstddef>
#include <deque>
#include <utility>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace cog::perception {

/// pi, for degree conversions in defaults.
inline constexpr double kPi = 3.14159265358979323846;

/// Head joints in the shared order; index into HeadPose.
enum class HeadJoint : std::size_t {
  kNeckPan = 0, kNeckTilt, kNeckRoll, kNeckLean, kEyeTilt, kEyeLeftPan, kEyeRightPan
};
inline constexpr std::size_t kHeadJoints = 7;
/// Joint names: neck_pan, neck_tilt, neck_roll, neck_lean, eye_tilt, eye_l_pan, eye_r_pan.
extern const std::array<const char*, kHeadJoints> kHeadJointNames;

/// Head joint angles (rad), indexed by HeadJoint.
using HeadPose = std::array<double, kHeadJoints>;
/// Which eye's camera.
enum class Eye { kLeft, kRight };

/// Pinhole camera: size and field of view. Thesis: wide 120 deg, narrow 15 deg.
struct CameraModel {
  int width = 128, height = 128;         ///< image size (pixels)
  double fov_x = 120.0 * kPi / 180.0;     ///< horizontal field of view (rad), in (0, pi)
  double fov_y = 120.0 * kPi / 180.0;     ///< vertical field of view (rad), in (0, pi)
};

/// A gaze direction: pan (rad, + left) and tilt (rad, + up).
struct GazeAngles {
  double pan = 0, tilt = 0;
};

/// Checks the camera model; throws cog::InputError naming the bad field.
void validate(const CameraModel& c);
/// Focal lengths (pixels): (W/2)/tan(fov_x/2) and (H/2)/tan(fov_y/2).
double focal_x(const CameraModel& c);
double focal_y(const CameraModel& c);

/// Unit ray in the camera frame through a pixel (may lie outside the image).
Eigen::Vector3d pixel_to_ray(const CameraModel& c, cv::Point2d pixel);
/// Pixel where a camera-frame direction lands; false if it points behind the camera.
bool ray_to_pixel(const CameraModel& c, const Eigen::Vector3d& dir, cv::Point2d& pixel);
/// Pan/tilt of a pixel relative to the camera axis (rad; pan + left, tilt + up).
GazeAngles pixel_to_camera_angles(const CameraModel& c, cv::Point2d pixel);

/// Rotation from the given eye's camera frame to the shoulder frame for a head pose.
/// Throws cog::InputError on a non-finite angle.
Eigen::Matrix3d camera_to_shoulder(const HeadPose& pose, Eye eye);
/// Gaze angles in the shoulder frame of a pixel seen by `eye` at `pose`.
GazeAngles pixel_to_gaze(const CameraModel& c, const HeadPose& pose, Eye eye, cv::Point2d pixel);
/// Pixel at which `eye` at `pose` sees gaze direction g; false if it lies behind the camera.
bool gaze_to_pixel(const CameraModel& c, const HeadPose& pose, Eye eye, GazeAngles g, cv::Point2d& pixel);

/// Expected image motion (pixels) of a distant point seen at `pixel` when the head moves
/// from `before` to `after`: the tracker's anticipation. (0,0) if it leaves the half-space ahead.
cv::Point2f expected_pixel_shift(const CameraModel& c, const HeadPose& before, const HeadPose& after, Eye eye,
                                 cv::Point2d pixel);

/// Head poses as they were reported, (robot time s, pose), oldest first.
using PoseHistory = std::deque<std::pair<double, HeadPose>>;
/// Adds a reported pose (times must not decrease, else cog::InputError) and forgets those
/// older than keep_s before it, always keeping at least one.
void remember_pose(PoseHistory& h, double t, const HeadPose& pose, double keep_s);
/// The head pose at robot time t (a frame's moment, which may be before the latest
/// report): the last reported at or before t, else the earliest kept, else all zero.
HeadPose pose_at(const PoseHistory& h, double t);

}  // namespace cog::perception
