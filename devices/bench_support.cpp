#include "devices/bench_support.hpp"

#include <chrono>
#include <cmath>

#include "common/check.hpp"
#include "common/cpu_time.hpp"

namespace cog::devices {

void hold_posture(CogSim& sim) {
  for (std::size_t i = 0; i < kTorqueJoints.size(); ++i) {
    const auto j = kTorqueJoints[i];
    const double kp = i >= kFirstEncoderJoint ? 800.0 : 30.0, kd = i >= kFirstEncoderJoint ? 80.0 : 2.0;
    set_torque(sim, j, -kp * joint_angle(sim, j) - kd * joint_velocity(sim, j));
  }
}

SimRate physics_only(CogSim& sim, Trainer& trainer, double robot_s) {
  COG_REQUIRE(std::isfinite(robot_s) && robot_s > 0, "physics_only: robot_s must be > 0");
  const auto steps = static_cast<long>(std::llround(robot_s / sim.params.timestep_s));
  const double cpu0 = process_cpu_s();
  const auto wall0 = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) {
    hold_posture(sim);
    trainer_step(trainer, sim, 1);
  }
  SimRate r;
  r.robot_s = steps * sim.params.timestep_s;
  r.per_wall_s = r.robot_s / std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.per_cpu_s = r.robot_s / (process_cpu_s() - cpu0);
  return r;
}

}  // namespace cog::devices
