#pragma once
// What the benchmarks of the simulated body share (library cog_devices_bench_support,
// not part of the robot): the load the physics is stepped under when nothing else drives
// it, and a physics-only run to measure other loops against in the same process.
#include "devices/cog_sim.hpp"
#include "devices/trainer.hpp"

namespace cog::devices {

/// A postural PD torque on every torque joint, as meso would send: stiff on the torso
/// (800 N·m/rad, 80 N·m·s/rad), soft on the arms and hand (30, 2).
void hold_posture(CogSim& sim);

/// Robot-seconds simulated per second of wall and of process CPU time.
struct SimRate {
  double robot_s = 0;
  double per_wall_s = 0;
  double per_cpu_s = 0;
};

/// Steps the physics alone (MuJoCo through trainer_step at 1 ms, hold_posture every step)
/// for robot_s seconds (> 0) from where the sim is, and says how fast it went.
SimRate physics_only(CogSim& sim, Trainer& trainer, double robot_s);

}  // namespace cog::devices
