#include "perception/head_controller.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::perception {
namespace {

constexpr std::size_t idx(HeadJoint j) { return static_cast<std::size_t>(j); }

TEST(HeadController, ComposesServoCenteringVorAndVergence) {
  HeadControllerParams p;  // servo gain 4, centering delay 0.3 s gain 2, VOR gain 1
  p.centering.delay_s = 0.0;
  HeadControllerState s;
  CameraModel cam;
  HeadControllerInput in;
  in.pose.fill(0.0);
  in.pose[idx(HeadJoint::kEyeLeftPan)] = 0.3;
  in.pose[idx(HeadJoint::kEyeRightPan)] = 0.1;  // conjugate pan 0.2
  in.target_valid = true;
  in.target_pixel = {63.5 + focal_x(cam) * std::tan(0.05), 63.5};  // 0.05 rad to the right
  in.gyro = {0, 0, 0.7};  // head turning left at 0.7 rad/s; the neck commands 0.4 of it
  in.vergence_velocity = -0.1;
  const HeadVelocities v = head_controller_step(p, s, cam, in);
  EXPECT_NEAR(v[idx(HeadJoint::kNeckPan)], 0.4, 1e-12);  // 2 /s x 0.2 rad
  // Eyes: servo -0.2, counter-rotation -0.4, VOR -(0.7 - 0.4) = -0.3.
  EXPECT_NEAR(v[idx(HeadJoint::kEyeRightPan)], -0.9, 1e-12);
  EXPECT_NEAR(v[idx(HeadJoint::kEyeLeftPan)], -1.0, 1e-12);
  EXPECT_NEAR(v[idx(HeadJoint::kEyeTilt)], 0.0, 1e-12);
  EXPECT_EQ(v[idx(HeadJoint::kNeckRoll)], 0.0);
  EXPECT_EQ(v[idx(HeadJoint::kNeckLean)], 0.0);
}

TEST(HeadController, ClosedLoopFixatesAndCentres) {
  // A distant target at gaze (0.4, 0.1): servo, centering and kinematics in a loop.
  HeadControllerParams p;
  HeadControllerState s;
  CameraModel cam;
  HeadControllerInput in;
  in.pose.fill(0.0);
  const GazeAngles target{0.4, 0.1};
  for (int i = 0; i < 500; ++i) {  // 10 s at 50 Hz
    cv::Point2d px;
    in.target_valid = gaze_to_pixel(cam, in.pose, Eye::kRight, target, px);
    in.target_pixel = px;
    const HeadVelocities v = head_controller_step(p, s, cam, in);
    for (std::size_t j = 0; j < kHeadJoints; ++j) in.pose[j] += v[j] * in.dt;
  }
  const GazeAngles g = pixel_to_gaze(cam, in.pose, Eye::kRight, {63.5, 63.5});
  EXPECT_NEAR(g.pan, target.pan, 0.01);
  EXPECT_NEAR(g.tilt, target.tilt, 0.01);
  EXPECT_NEAR(in.pose[idx(HeadJoint::kNeckPan)], 0.4, 0.03);  // the head did the turning
  EXPECT_LT(std::abs(in.pose[idx(HeadJoint::kEyeRightPan)]), 0.03);
}

/// Both eyes panned by `eye_pan` (rad), a target at the image centre, nothing else moving.
HeadControllerInput eyes_off_centre(double eye_pan) {
  HeadControllerInput in;
  in.pose.fill(0.0);
  in.pose[idx(HeadJoint::kEyeLeftPan)] = in.pose[idx(HeadJoint::kEyeRightPan)] = eye_pan;
  in.target_valid = true;
  in.target_pixel = {63.5, 63.5};
  return in;
}

TEST(HeadController, WithoutATargetTheHeadHoldsStill) {
  // Thesis §4.2.4: the eyes and head are stationary before a new target is acquired.
  HeadControllerParams p;
  p.centering.delay_s = 0.0;
  HeadControllerState s;
  HeadControllerInput in = eyes_off_centre(0.3);
  HeadVelocities v = head_controller_step(p, s, CameraModel{}, in);
  EXPECT_NEAR(v[idx(HeadJoint::kNeckPan)], 0.6, 1e-12);  // centering (2 /s x 0.3 rad) with a target
  in.target_valid = false;
  v = head_controller_step(p, s, CameraModel{}, in);
  for (std::size_t j = 0; j < kHeadJoints; ++j) EXPECT_EQ(v[j], 0.0) << kHeadJointNames[j];
  EXPECT_EQ(s.centering.off_centre_pan_s, 0.0);  // the reflex starts over with the next target
  in.gyro = {0, 0, 0.5};  // the VOR still works
  v = head_controller_step(p, s, CameraModel{}, in);
  EXPECT_NEAR(v[idx(HeadJoint::kEyeRightPan)], -0.5, 1e-12);
  EXPECT_EQ(v[idx(HeadJoint::kNeckPan)], 0.0);
  p.still_without_target = false;  // the other reading: centering goes on without a target
  in.gyro = {0, 0, 0};
  v = head_controller_step(p, s, CameraModel{}, in);
  EXPECT_NEAR(v[idx(HeadJoint::kNeckPan)], 0.6, 1e-12);
}

TEST(HeadController, BadInputIsRefusedAndStateKept) {
  HeadControllerParams p;
  p.still_without_target = false;  // let the centering timer run without a target
  HeadControllerState s;
  CameraModel cam;
  HeadControllerInput in;
  in.pose.fill(0.0);
  in.pose[idx(HeadJoint::kEyeRightPan)] = 0.5;
  in.pose[idx(HeadJoint::kEyeLeftPan)] = 0.5;
  head_controller_step(p, s, cam, in);
  const double timer = s.centering.off_centre_pan_s;
  EXPECT_GT(timer, 0.0);
  in.gyro.x() = NAN;
  EXPECT_THROW(head_controller_step(p, s, cam, in), InputError);
  in.gyro.x() = 0;
  in.dt = -1;
  EXPECT_THROW(head_controller_step(p, s, cam, in), InputError);
  in.dt = 0.02;
  in.target_valid = true;
  in.target_pixel = {NAN, 0};
  EXPECT_THROW(head_controller_step(p, s, cam, in), InputError);
  EXPECT_EQ(s.centering.off_centre_pan_s, timer);
}

}  // namespace
}  // namespace cog::perception
