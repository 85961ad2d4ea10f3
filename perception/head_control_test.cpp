#include "perception/head_control.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::perception {
namespace {

HeadPose eyes_at(double pan, double tilt) {
  HeadPose q;
  q.fill(0.0);
  q[static_cast<std::size_t>(HeadJoint::kEyeLeftPan)] = pan;
  q[static_cast<std::size_t>(HeadJoint::kEyeRightPan)] = pan;
  q[static_cast<std::size_t>(HeadJoint::kEyeTilt)] = tilt;
  return q;
}

TEST(EyeServo, VelocityIsGainTimesRetinalAngle) {
  EyeServoParams p;  // gain 4 /s
  CameraModel c;
  const double f = focal_x(c);
  EyeVelocity v = eye_servo(p, c, {63.5 + f, 63.5});  // 45 deg right
  EXPECT_NEAR(v.pan, -M_PI, 1e-12);
  EXPECT_NEAR(v.tilt, 0.0, 1e-12);
  v = eye_servo(p, c, {63.5, 63.5 + f * std::tan(0.1)});  // 0.1 rad below
  EXPECT_NEAR(v.tilt, -0.4, 1e-12);
  p.gain = 100;
  EXPECT_DOUBLE_EQ(eye_servo(p, c, {0, 0}).pan, p.max_speed);  // clipped, toward the left
  p.gain = -1;
  EXPECT_THROW(eye_servo(p, c, {0, 0}), InputError);
}

TEST(Centering, HeadFollowsAfterTheDelayWhileEyesCounterRotate) {
  CenteringParams p;  // delay 0.3 s, gain 2 /s
  CenteringState s;
  const HeadPose q = eyes_at(0.2, -0.1);
  CenteringCommand c = centering_step(p, s, q, 0.1);
  EXPECT_EQ(c.neck_pan, 0.0);
  c = centering_step(p, s, q, 0.1);
  EXPECT_EQ(c.neck_pan, 0.0);
  c = centering_step(p, s, q, 0.1);  // 0.3 s off-centre
  EXPECT_NEAR(c.neck_pan, 0.4, 1e-12);
  EXPECT_NEAR(c.neck_tilt, -0.2, 1e-12);
  EXPECT_NEAR(c.eye_compensation.pan, -0.4, 1e-12);  // gaze = neck + eye stays fixed
  EXPECT_NEAR(c.eye_compensation.tilt, 0.2, 1e-12);
  // Centred (inside the deadband): stop and reset the timer.
  c = centering_step(p, s, eyes_at(0.01, 0.0), 0.1);
  EXPECT_EQ(c.neck_pan, 0.0);
  EXPECT_EQ(s.off_centre_pan_s, 0.0);
}

TEST(Centering, SimulatedLoopCentresTheEyesWithGazeFixed) {
  CenteringParams p;
  CenteringState s;
  HeadPose q = eyes_at(0.5, 0.2);
  const double gaze_pan = 0.5, gaze_tilt = 0.2;
  for (int i = 0; i < 500; ++i) {  // 10 s at 50 Hz
    const CenteringCommand c = centering_step(p, s, q, 0.02);
    q[0] += c.neck_pan * 0.02;
    q[1] += c.neck_tilt * 0.02;
    q[4] += c.eye_compensation.tilt * 0.02;
    q[5] += c.eye_compensation.pan * 0.02;
    q[6] += c.eye_compensation.pan * 0.02;
    ASSERT_NEAR(q[0] + q[6], gaze_pan, 1e-12);
    ASSERT_NEAR(q[1] + q[4], gaze_tilt, 1e-12);
  }
  EXPECT_LE(std::abs(q[6]), p.deadband_rad + 1e-9);
  EXPECT_NEAR(q[0], gaze_pan, p.deadband_rad + 1e-9);
}

TEST(Centering, NeckStopsAtItsRangeAndTheEyesStopCounterRotating) {
  CenteringParams p;
  p.delay_s = 0;
  CenteringState s;
  HeadPose q = eyes_at(0.0, -0.3);  // eyes looking down
  q[1] = -0.5;                     // neck tilted down; it may go to -0.6 + 0.02 margin = -0.58
  CenteringCommand c = centering_step(p, s, q, 0.1);
  EXPECT_NEAR(c.neck_tilt, -0.6, 1e-12);  // 2 /s x -0.3 rad: 0.06 rad in 0.1 s, inside the range
  q[1] = -0.55;  // 0.03 rad left: at most -0.3 rad/s for 0.1 s
  c = centering_step(p, s, q, 0.1);
  EXPECT_NEAR(c.neck_tilt, -0.3, 1e-12);
  EXPECT_NEAR(c.eye_compensation.tilt, 0.3, 1e-12);
  q[1] = -0.58;  // at the stop: no neck motion, no counter-rotation
  c = centering_step(p, s, q, 0.1);
  EXPECT_EQ(c.neck_tilt, 0.0);
  EXPECT_EQ(c.eye_compensation.tilt, 0.0);
  q = eyes_at(0.0, 0.3);  // past the stop (pushed from outside) with the eyes up:
  q[1] = -0.59;           // the reflex may move the neck back up, away from the stop
  c = centering_step(p, s, q, 0.1);
  EXPECT_NEAR(c.neck_tilt, 0.6, 1e-12);
  p.neck_tilt_range_rad = 0.01;  // not larger than the margin
  EXPECT_THROW(centering_step(p, s, q, 0.1), InputError);
}

TEST(Centering, BadInputIsRefused) {
  CenteringParams p;
  CenteringState s;
  EXPECT_THROW(centering_step(p, s, eyes_at(0.2, 0), 0.0), InputError);
  EXPECT_THROW(centering_step(p, s, eyes_at(NAN, 0), 0.1), InputError);
  EXPECT_EQ(s.off_centre_pan_s, 0.0);
}

TEST(Vor, CancelsExternalRotationOnly) {
  VorParams p;
  // Torso turns the head left at 0.5 rad/s: eyes turn right at 0.5 rad/s.
  EyeVelocity v = vor_step(p, {0, 0, 0.5}, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(v.pan, -0.5);
  EXPECT_DOUBLE_EQ(v.tilt, 0.0);
  // Same rotation caused by the neck itself: nothing to cancel here.
  v = vor_step(p, {0, 0, 0.5}, 0.5, 0.0);
  EXPECT_DOUBLE_EQ(v.pan, 0.0);
  // Pitching down (+w_y) is tilt rate -0.3: eyes tilt up at 0.3.
  v = vor_step(p, {0, 0.3, 0}, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(v.tilt, 0.3);
  p.gain = 0.5;
  EXPECT_DOUBLE_EQ(vor_step(p, {0, 0, 1.0}, 0.2, 0.0).pan, -0.4);
  EXPECT_THROW(vor_step(p, {NAN, 0, 0}, 0, 0), InputError);
  p.gain = -1;
  EXPECT_THROW(vor_step(p, {0, 0, 0}, 0, 0), InputError);
}

}  // namespace
}  // namespace cog::perception
