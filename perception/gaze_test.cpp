#include "perception/gaze.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::perception {
namespace {

HeadPose zero_pose() {
  HeadPose q;
  q.fill(0.0);
  return q;
}
void set(HeadPose& q, HeadJoint j, double v) { q[static_cast<std::size_t>(j)] = v; }

TEST(Gaze, FocalLengthAndPixelAnglesMatchHandValues) {
  CameraModel c;  // 120 deg wide camera, 128 px
  EXPECT_NEAR(focal_x(c), 64.0 / std::sqrt(3.0), 1e-12);  // 36.9504
  const double f = focal_x(c);
  GazeAngles a = pixel_to_camera_angles(c, {63.5 + f, 63.5});
  EXPECT_NEAR(a.pan, -M_PI / 4, 1e-12);  // right of centre = negative pan
  EXPECT_NEAR(a.tilt, 0.0, 1e-12);
  a = pixel_to_camera_angles(c, {63.5, 63.5 - f});
  EXPECT_NEAR(a.tilt, M_PI / 4, 1e-12);  // above centre = positive tilt
  a = pixel_to_camera_angles(c, {63.5, 63.5});
  EXPECT_EQ(a.pan, 0.0);
  EXPECT_EQ(a.tilt, 0.0);
}

TEST(Gaze, JointAnglesAddUpForTheImageCentre) {
  CameraModel c;
  HeadPose q = zero_pose();
  set(q, HeadJoint::kNeckPan, 0.3);
  set(q, HeadJoint::kEyeRightPan, 0.2);
  set(q, HeadJoint::kEyeLeftPan, -0.4);
  GazeAngles g = pixel_to_gaze(c, q, Eye::kRight, {63.5, 63.5});
  EXPECT_NEAR(g.pan, 0.5, 1e-12);
  EXPECT_NEAR(g.tilt, 0.0, 1e-12);
  EXPECT_NEAR(pixel_to_gaze(c, q, Eye::kLeft, {63.5, 63.5}).pan, -0.1, 1e-12);
  q = zero_pose();
  set(q, HeadJoint::kNeckPan, 0.3);
  set(q, HeadJoint::kEyeTilt, 0.2);
  g = pixel_to_gaze(c, q, Eye::kRight, {63.5, 63.5});
  EXPECT_NEAR(g.pan, 0.3, 1e-12);
  EXPECT_NEAR(g.tilt, 0.2, 1e-12);
  q = zero_pose();
  set(q, HeadJoint::kNeckLean, 0.25);  // leaning forward looks down
  EXPECT_NEAR(pixel_to_gaze(c, q, Eye::kRight, {63.5, 63.5}).tilt, -0.25, 1e-12);
  q = zero_pose();
  set(q, HeadJoint::kNeckRoll, M_PI / 2);
  // Rolled +90 deg about x: camera -y (image right) goes to -z, so image right looks down.
  EXPECT_NEAR(pixel_to_gaze(c, q, Eye::kRight, {63.5 + focal_x(c), 63.5}).tilt, -M_PI / 4, 1e-12);
}

TEST(Gaze, GazeToPixelInvertsPixelToGaze) {
  CameraModel c;
  cog::Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    HeadPose q;
    for (double& v : q) v = rng.uniform(-0.5, 0.5);
    const cv::Point2d px(rng.uniform(0, 127), rng.uniform(0, 127));
    const GazeAngles g = pixel_to_gaze(c, q, Eye::kRight, px);
    cv::Point2d back;
    ASSERT_TRUE(gaze_to_pixel(c, q, Eye::kRight, g, back));
    EXPECT_NEAR(back.x, px.x, 1e-8);
    EXPECT_NEAR(back.y, px.y, 1e-8);
  }
  cv::Point2d behind;
  EXPECT_FALSE(gaze_to_pixel(c, zero_pose(), Eye::kRight, {M_PI, 0.0}, behind));
}

TEST(Gaze, ExpectedShiftOfAnEyePan) {
  CameraModel c;
  HeadPose a = zero_pose(), b = zero_pose();
  set(b, HeadJoint::kEyeRightPan, 0.1);  // turning left moves the scene right in the image
  const cv::Point2f s = expected_pixel_shift(c, a, b, Eye::kRight, {63.5, 63.5});
  EXPECT_NEAR(s.x, focal_x(c) * std::tan(0.1), 1e-4);  // 3.7074 px
  EXPECT_NEAR(s.y, 0.0, 1e-5);
  set(b, HeadJoint::kEyeRightPan, 0.0);
  set(b, HeadJoint::kNeckTilt, -0.1);  // looking down moves the scene up
  EXPECT_NEAR(expected_pixel_shift(c, a, b, Eye::kRight, {63.5, 63.5}).y, -focal_y(c) * std::tan(0.1), 1e-4);
  // The left eye's own pan does not move the right image.
  set(b, HeadJoint::kNeckTilt, 0.0);
  set(b, HeadJoint::kEyeLeftPan, 0.3);
  const cv::Point2f none = expected_pixel_shift(c, a, b, Eye::kRight, {20, 30});
  EXPECT_NEAR(none.x, 0.0, 1e-9);
  EXPECT_NEAR(none.y, 0.0, 1e-9);
}

TEST(Gaze, ThePoseAtAFramesMomentIsTheLastReportedBeforeIt) {
  PoseHistory h;
  EXPECT_EQ(pose_at(h, 1.0), HeadPose{});  // nothing reported: all zero
  auto pose = [](double pan) {
    HeadPose p{};
    p[0] = pan;
    return p;
  };
  for (int i = 0; i <= 30; ++i) remember_pose(h, 0.01 * i, pose(0.1 * i), 0.1);
  EXPECT_EQ(h.size(), 11u);  // 0.2 .. 0.3 s kept
  EXPECT_DOUBLE_EQ(pose_at(h, 0.3)[0], 3.0);
  EXPECT_DOUBLE_EQ(pose_at(h, 0.255)[0], 2.5);  // a frame 45 ms old: the pose at 0.25 s
  EXPECT_DOUBLE_EQ(pose_at(h, 0.25)[0], 2.5);
  EXPECT_DOUBLE_EQ(pose_at(h, 5.0)[0], 3.0);
  EXPECT_DOUBLE_EQ(pose_at(h, 0.05)[0], 2.0);  // older than kept: the earliest kept
  EXPECT_THROW(remember_pose(h, 0.2, pose(0), 0.1), InputError);
  EXPECT_EQ(h.size(), 11u);
}

TEST(Gaze, BadInputIsRefused) {
  CameraModel c;
  HeadPose q = zero_pose();
  q[3] = NAN;
  EXPECT_THROW(pixel_to_gaze(c, q, Eye::kRight, {1, 1}), InputError);
  EXPECT_THROW(pixel_to_gaze(c, zero_pose(), Eye::kRight, {NAN, 1}), InputError);
  c.fov_x = 0;
  EXPECT_THROW(pixel_to_gaze(c, zero_pose(), Eye::kRight, {1, 1}), InputError);
  c.fov_x = M_PI;
  EXPECT_THROW(focal_x(c) > 0 ? pixel_to_ray(c, {1, 1}) : Eigen::Vector3d(), InputError);
}

}  // namespace
}  // namespace cog::perception
