#include "perception/gaze.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "common/check.hpp"

namespace cog::perception {

const std::array<const char*, kHeadJoints> kHeadJointNames = {"neck_pan", "neck_tilt", "neck_roll", "neck_lean",
                                                              "eye_tilt", "eye_l_pan", "eye_r_pan"};

void validate(const CameraModel& c) {
  COG_REQUIRE(c.width > 0 && c.height > 0, "CameraModel: image size must be positive");
  COG_REQUIRE(std::isfinite(c.fov_x) && c.fov_x > 0 && c.fov_x < M_PI, "CameraModel.fov_x must be in (0, pi) rad");
  COG_REQUIRE(std::isfinite(c.fov_y) && c.fov_y > 0 && c.fov_y < M_PI, "CameraModel.fov_y must be in (0, pi) rad");
}

double focal_x(const CameraModel& c) { return 0.5 * c.width / std::tan(0.5 * c.fov_x); }
double focal_y(const CameraModel& c) { return 0.5 * c.height / std::tan(0.5 * c.fov_y); }

Eigen::Vector3d pixel_to_ray(const CameraModel& c, cv::Point2d p) {
  validate(c);
  COG_REQUIRE(std::isfinite(p.x) && std::isfinite(p.y), "pixel_to_ray: pixel must be finite");
  const double cx = 0.5 * (c.width - 1), cy = 0.5 * (c.height - 1);
  return Eigen::Vector3d(1.0, -(p.x - cx) / focal_x(c), -(p.y - cy) / focal_y(c)).normalized();
}

bool ray_to_pixel(const CameraModel& c, const Eigen::Vector3d& d, cv::Point2d& p) {
  validate(c);
  COG_REQUIRE(d.allFinite(), "ray_to_pixel: direction must be finite");
  if (d.x() <= 1e-12) return false;
  const double cx = 0.5 * (c.width - 1), cy = 0.5 * (c.height - 1);
  p.x = cx - focal_x(c) * d.y() / d.x();
  p.y = cy - focal_y(c) * d.z() / d.x();
  return true;
}

namespace {
GazeAngles angles_of(const Eigen::Vector3d& d) {
  return {std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y()))};
}
Eigen::Vector3d direction_of(GazeAngles g) {
  return {std::cos(g.tilt) * std::cos(g.pan), std::cos(g.tilt) * std::sin(g.pan), std::sin(g.tilt)};
}
}  // namespace

GazeAngles pixel_to_camera_angles(const CameraModel& c, cv::Point2d pixel) {
  return angles_of(pixel_to_ray(c, pixel));
}

Eigen::Matrix3d camera_to_shoulder(const HeadPose& q, Eye eye) {
  for (std::size_t i = 0; i < kHeadJoints; ++i)
    COG_REQUIRE(std::isfinite(q[i]), "head pose: " << kHeadJointNames[i] << " is not finite");
  using Eigen::AngleAxisd;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  auto at = [&](HeadJoint j) { return q[static_cast<std::size_t>(j)]; };
  const double eye_pan = at(eye == Eye::kLeft ? HeadJoint::kEyeLeftPan : HeadJoint::kEyeRightPan);
  const Eigen::Matrix3d r = (AngleAxisd(at(HeadJoint::kNeckLean), Y) * AngleAxisd(at(HeadJoint::kNeckPan), Z) *
                             AngleAxisd(-at(HeadJoint::kNeckTilt), Y) * AngleAxisd(at(HeadJoint::kNeckRoll), X) *
                             AngleAxisd(-at(HeadJoint::kEyeTilt), Y) * AngleAxisd(eye_pan, Z))
                                .toRotationMatrix();
  return r;
}

GazeAngles pixel_to_gaze(const CameraModel& c, const HeadPose& pose, Eye eye, cv::Point2d pixel) {
  return angles_of(camera_to_shoulder(pose, eye) * pixel_to_ray(c, pixel));
}

bool gaze_to_pixel(const CameraModel& c, const HeadPose& pose, Eye eye, GazeAngles g, cv::Point2d& pixel) {
  COG_REQUIRE(std::isfinite(g.pan) && std::isfinite(g.tilt), "gaze_to_pixel: gaze angles must be finite");
  return ray_to_pixel(c, camera_to_shoulder(pose, eye).transpose() * direction_of(g), pixel);
}

cv::Point2f expected_pixel_shift(const CameraModel& c, const HeadPose& before, const HeadPose& after, Eye eye,
                                 cv::Point2d pixel) {
  const Eigen::Vector3d world = camera_to_shoulder(before, eye) * pixel_to_ray(c, pixel);
  cv::Point2d now;
  if (!ray_to_pixel(c, camera_to_shoulder(after, eye).transpose() * world, now)) return {0.f, 0.f};
  return cv::Point2f(static_cast<float>(now.x - pixel.x), static_cast<float>(now.y - pixel.y));
}

void remember_pose(PoseHistory& h, double t, const HeadPose& pose, double keep_s) {
  COG_REQUIRE(std::isfinite(t) && (h.empty() || t >= h.back().first),
              "remember_pose: time " << t << " is before the last pose's " << (h.empty() ? 0.0 : h.back().first));
  h.emplace_back(t, pose);
  while (h.size() > 1 && h.front().first < t - keep_s) h.pop_front();
}

HeadPose pose_at(const PoseHistory& h, double t) {
  HeadPose pose{};
  for (std::size_t i = 0; i < h.size() && (i == 0 || h[i].first <= t + 1e-9); ++i) pose = h[i].second;
  return pose;
}

}  // namespace cog::perception
