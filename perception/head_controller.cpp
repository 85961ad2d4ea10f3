#include "perception/head_controller.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::perception {

void validate(const HeadControllerParams& p) {
  validate(p.servo);
  validate(p.centering);
  validate(p.vor);
}

HeadVelocities head_controller_step(const HeadControllerParams& p, HeadControllerState& s, const CameraModel& camera,
                                    const HeadControllerInput& in) {
  validate(p);
  validate(camera);
  COG_REQUIRE(in.gyro.allFinite(), "head controller: gyroscope reading must be finite");
  COG_REQUIRE(std::isfinite(in.vergence_velocity), "head controller: vergence velocity must be finite");
  COG_REQUIRE(!in.target_valid || (std::isfinite(in.target_pixel.x) && std::isfinite(in.target_pixel.y)),
              "head controller: target pixel must be finite");
  // centering_step checks the pose and dt; work on a copy of the state so a refusal changes nothing.
  CenteringState next = s.centering;
  CenteringCommand c = centering_step(p.centering, next, in.pose, in.dt);
  if (!in.target_valid && p.still_without_target) {
    next = CenteringState{};
    c = CenteringCommand{};
  }
  const EyeVelocity servo = in.target_valid ? eye_servo(p.servo, camera, in.target_pixel) : EyeVelocity{};
  const EyeVelocity vor = vor_step(p.vor, in.gyro, c.neck_pan, c.neck_tilt);
  s.centering = next;
  HeadVelocities v{};
  auto at = [&](HeadJoint j) -> double& { return v[static_cast<std::size_t>(j)]; };
  at(HeadJoint::kNeckPan) = c.neck_pan;
  at(HeadJoint::kNeckTilt) = c.neck_tilt;
  const double eye_pan = servo.pan + c.eye_compensation.pan + vor.pan;
  at(HeadJoint::kEyeRightPan) = eye_pan;
  at(HeadJoint::kEyeLeftPan) = eye_pan + in.vergence_velocity;
  at(HeadJoint::kEyeTilt) = servo.tilt + c.eye_compensation.tilt + vor.tilt;
  return v;
}

}  // namespace cog::perception
