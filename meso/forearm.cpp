#include "meso/forearm.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::meso {

double forearm_gravity_torque(const ForearmParams& p, double theta) {
  return -p.mass_kg * p.gravity * p.com_m * std::sin(theta);
}

void forearm_step(const ForearmParams& p, ForearmState& s, double tau, double dt) {
  COG_REQUIRE(std::isfinite(tau), "forearm_step: torque must be finite");
  COG_REQUIRE(std::isfinite(dt) && dt > 0, "forearm_step: dt must be > 0");
  const double acc = (tau + forearm_gravity_torque(p, s.theta) - p.damping * s.theta_dot) / p.inertia;
  s.theta_dot += acc * dt;
  s.theta += s.theta_dot * dt;
  if (s.theta < p.theta_min) {
    s.theta = p.theta_min;
    if (s.theta_dot < 0) s.theta_dot = 0;
  } else if (s.theta > p.theta_max) {
    s.theta = p.theta_max;
    if (s.theta_dot > 0) s.theta_dot = 0;
  }
}

}  // namespace cog::meso
