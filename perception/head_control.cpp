#include "perception/head_control.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::perception {

namespace {
double clip(double v, double limit) { return std::clamp(v, -limit, limit); }
}  // namespace

void validate(const EyeServoParams& p) {
  COG_REQUIRE(std::isfinite(p.gain) && p.gain >= 0, "EyeServoParams.gain must be finite and >= 0");
  COG_REQUIRE(std::isfinite(p.max_speed) && p.max_speed > 0, "EyeServoParams.max_speed must be > 0");
}

EyeVelocity eye_servo(const EyeServoParams& p, const CameraModel& camera, cv::Point2d pixel) {
  validate(p);
  const GazeAngles e = pixel_to_camera_angles(camera, pixel);
  return {clip(p.gain * e.pan, p.max_speed), clip(p.gain * e.tilt, p.max_speed)};
}

void validate(const CenteringParams& p) {
  COG_REQUIRE(std::isfinite(p.delay_s) && p.delay_s >= 0, "CenteringParams.delay_s must be >= 0");
  COG_REQUIRE(std::isfinite(p.gain) && p.gain >= 0, "CenteringParams.gain must be finite and >= 0");
  COG_REQUIRE(std::isfinite(p.deadband_rad) && p.deadband_rad >= 0, "CenteringParams.deadband_rad must be >= 0");
  COG_REQUIRE(std::isfinite(p.max_speed) && p.max_speed > 0, "CenteringParams.max_speed must be > 0");
  COG_REQUIRE(std::isfinite(p.range_margin_rad) && p.range_margin_rad >= 0,
              "CenteringParams.range_margin_rad must be >= 0");
  COG_REQUIRE(std::isfinite(p.neck_pan_range_rad) && p.neck_pan_range_rad > p.range_margin_rad &&
                  std::isfinite(p.neck_tilt_range_rad) && p.neck_tilt_range_rad > p.range_margin_rad,
              "CenteringParams: neck ranges must be finite and larger than range_margin_rad");
}

CenteringCommand centering_step(const CenteringParams& p, CenteringState& s, const HeadPose& pose, double dt) {
  validate(p);
  COG_REQUIRE(std::isfinite(dt) && dt > 0, "centering_step: dt must be > 0, got " << dt);
  for (std::size_t i = 0; i < kHeadJoints; ++i)
    COG_REQUIRE(std::isfinite(pose[i]), "centering_step: " << kHeadJointNames[i] << " is not finite");
  const double pan = 0.5 * (pose[static_cast<std::size_t>(HeadJoint::kEyeLeftPan)] +
                            pose[static_cast<std::size_t>(HeadJoint::kEyeRightPan)]);
  const double tilt = pose[static_cast<std::size_t>(HeadJoint::kEyeTilt)];
  CenteringCommand c;
  auto axis = [&](double offset, double& timer) {
    if (std::abs(offset) <= p.deadband_rad) {
      timer = 0;
      return 0.0;
    }
    timer += dt;
    return timer >= p.delay_s ? clip(p.gain * offset, p.max_speed) : 0.0;
  };
  // Velocity that keeps neck joint q inside +-(range - margin) after dt.
  auto in_range = [&](double v, double q, double range) {
    const double lim = range - p.range_margin_rad;
    return std::clamp(v, std::min(0.0, (-lim - q) / dt), std::max(0.0, (lim - q) / dt));
  };
  c.neck_pan = in_range(axis(pan, s.off_centre_pan_s), pose[static_cast<std::size_t>(HeadJoint::kNeckPan)],
                        p.neck_pan_range_rad);
  c.neck_tilt = in_range(axis(tilt, s.off_centre_tilt_s), pose[static_cast<std::size_t>(HeadJoint::kNeckTilt)],
                         p.neck_tilt_range_rad);
  c.eye_compensation = {-c.neck_pan, -c.neck_tilt};
  return c;
}

void validate(const VorParams& p) {
  COG_REQUIRE(std::isfinite(p.gain) && p.gain >= 0 && p.gain <= 2, "VorParams.gain must be in [0, 2]");
}

EyeVelocity vor_step(const VorParams& p, const Eigen::Vector3d& gyro, double neck_pan_velocity,
                     double neck_tilt_velocity) {
  validate(p);
  COG_REQUIRE(gyro.allFinite(), "vor_step: gyroscope angular velocity must be finite");
  COG_REQUIRE(std::isfinite(neck_pan_velocity) && std::isfinite(neck_tilt_velocity),
              "vor_step: neck velocities must be finite");
  const double external_pan = gyro.z() - neck_pan_velocity;
  const double external_tilt = -gyro.y() - neck_tilt_velocity;
  return {-p.gain * external_pan, -p.gain * external_tilt};
}

}  // namespace cog::perception
