#pragma once
// CogSim: the MuJoCo simulation of Cog and its room (model devices/models/cog.xml).
// Params (constant) + the sim state (owns mjModel/mjData, SEA states, noise generator)
// + free functions to step it and read its sensors. Stepping uses mj_step1 / set ctrl /
// mj_step2, never MuJoCo's global callbacks. Not thread-safe: one thread per CogSim.
// Deterministic: two sims built with the same params and driven by the same calls are
// bit-for-bit identical (noise comes from cog::Rng, drawn once per sensor read).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/rng.hpp"
#include "devices/interfaces.hpp"
#include "devices/sea.hpp"
#include "devices/sensors.hpp"
#include "devices/vocabulary.hpp"

namespace cog::devices {

/// The path of the shipped model: $COG_SOURCE_DIR/devices/models/cog.xml when that
/// variable is set, else the source tree this library was built from.
std::string default_model_path();

/// Constant parameters of a simulation.
struct CogSimParams {
  std::string model_path;              ///< MJCF file; empty = default_model_path()
  std::uint64_t seed = 1;              ///< run seed for all sensor noise
  double timestep_s = 0.001;           ///< physics timestep (s); overrides the model's
  double pot_noise_rad = 0.002;        ///< s.d. of potentiometer noise (rad)
  double encoder_resolution_rad = 1e-4;  ///< quantum of the optical encoders (rad); 0 = exact
  double tactile_noise_v = 0.005;      ///< s.d. of tactile-channel noise (V)
  double gyro_rate_noise_rad_s = 0.002;  ///< s.d. of gyro angular-velocity noise (rad/s)
  double gyro_incl_noise_rad = 0.001;  ///< s.d. of gyro inclination noise (rad)
  SeaParams sea;                       ///< series-elastic actuator lag
  FsrParams fsr;                       ///< tactile transfer curve
  bool toys_sleep = true;              ///< a toy lying still sleeps (see ToySleep)
  double sleep_after_s = 0.5;          ///< still this long (s) before it sleeps
  double sleep_drift_m = 1e-3;         ///< "still": its centre stays this close to where it was (m)
  double sleep_turn_rad = 0.02;        ///< and it turns less than this (rad)
};

/// A toy's sleep (kToys). Resting on the table, the four toys cost MuJoCo about a third of
/// each step (~9 contacts, ~45 of its ~53 constraint rows), and the standing tube never
/// comes to rest (its contact chatters at ~3 mm/s; it walks 0.25 mm a minute). Once a toy
/// has stayed within sleep_drift_m and sleep_turn_rad of where it was for sleep_after_s,
/// nothing holds it (no active equality names its body) and it holds nothing up (nothing
/// awake lies on it), it sleeps: its pose is kept
/// exactly and its velocity zero, and its geoms touch only the robot and the awake toys
/// (cog.xml's collision bits), not what it lies on. It wakes, and moves by the physics
/// again, as soon as anything touches it (but an awake toy that has itself stayed put for
/// half the sleep time: toys on each other settle together), an equality holds it (the
/// trainer picks it up), or its pose or velocity is set from outside (move_table, a
/// MuJoCo reset).
struct ToySleep {
  int body = -1, qpos_adr = -1, dof_adr = -1;
  std::vector<int> geoms, holding_eqs;  ///< its geoms; the equalities that name its body
  std::vector<int> contype, conaffinity;  ///< its geoms' bits awake (the model's)
  bool asleep = false;
  double still_s = 0;                  ///< how long it has stayed near `pose` (s)
  std::array<double, 7> pose{};        ///< where it has stayed (qpos: position, quaternion); kept while asleep
};

/// Deleters so the sim owns MuJoCo's C objects.
struct MjModelDeleter { void operator()(mjModel* m) const { mj_deleteModel(m); } };
struct MjDataDeleter { void operator()(mjData* d) const { mj_deleteData(d); } };

/// The state of one simulation. Fields are public for the renderer and the trainer;
/// callers should use the free functions below. (In MuJoCo 2.2 eq_active lives in
/// mjModel, so each CogSim owns its own model and treats eq_active as state.)
struct CogSim {
  CogSimParams params;
  std::unique_ptr<mjModel, MjModelDeleter> model;
  std::unique_ptr<mjData, MjDataDeleter> data;
  Rng rng{1};
  std::array<double, kTorqueJoints.size()> commanded_nm{};  ///< last torque commands (N*m)
  std::array<double, kTorqueJoints.size()> delivered_nm{};  ///< SEA output torques (N*m)
  std::array<double, kHeadJoints.size()> head_target_rad{};   ///< head position targets
  std::array<double, kHeadJoints.size()> head_velocity_rad_s{};  ///< head target rates
  // Model ids, resolved at load.
  std::array<int, kTorqueJoints.size()> torque_joint_id{}, torque_actuator_id{};
  std::array<int, kHeadJoints.size()> head_joint_id{}, head_actuator_id{};
  std::array<std::vector<int>, kTactileChannels.size()> pad_sensor_adr;  ///< per channel
  int gyro_sensor_adr = -1;
  int gyro_site_id = -1;
  int head_center_site_id = -1;
  std::array<ToySleep, kToys.size()> toys;  ///< kToys order
};

/// Load the model and build a sim at the model's initial posture, time 0. Throws
/// cog::InputError for a bad path, a model that fails to load, a model lacking Cog's
/// joints, actuators, pads or gyro, or bad params (negative noise, timestep <= 0).
std::unique_ptr<CogSim> make_cog_sim(const CogSimParams& params);

/// Advance n_steps physics steps (n_steps >= 0) with the current commands: per step the
/// head targets move at their commanded rates, the SEA lags move delivered toward
/// commanded torque, then mj_step1, ctrl, mj_step2, then the toys sleep or wake.
void step(CogSim& sim, int n_steps);

/// Robot time (s) since the sim was built.
double sim_time(const CogSim& sim);

/// Whether a toy (kToys name, else cog::InputError) sleeps now.
bool toy_asleep(const CogSim& sim, std::string_view toy);
/// Wakes a toy (kToys name, else cog::InputError): its geoms take their awake bits again
/// and it moves by the physics from the next step. Nothing happens to an awake toy.
void wake_toy(CogSim& sim, std::string_view toy);

// ---- Torque boards (arms, hand, torso) ----

/// Command a torque (N*m) on a joint of kTorqueJoints; saturates at the limit.
/// NaN/inf or an unknown joint throws cog::InputError and changes nothing.
void set_torque(CogSim& sim, std::string_view joint, double torque_nm);
/// Command all 17 torques (kTorqueJoints order); all-or-nothing like set_torque.
void set_torques(CogSim& sim, const std::vector<double>& torques_nm);
/// Torque limit (N*m) of a torque joint (the actuator's ctrlrange).
double torque_limit(const CogSim& sim, std::string_view joint);
/// Torque (N*m) now reaching the joint through the series-elastic element.
double delivered_torque(const CogSim& sim, std::string_view joint);

// ---- True joint state (any of the 24 robot joints) ----

/// Joint angle (rad), exact. Unknown names throw cog::InputError.
double joint_angle(const CogSim& sim, std::string_view joint);
/// Joint velocity (rad/s), exact.
double joint_velocity(const CogSim& sim, std::string_view joint);
/// Joint range {lower, upper} (rad), the mechanical stops.
std::array<double, 2> joint_range(const CogSim& sim, std::string_view joint);
/// Put a joint at an angle (rad, within its range) at rest and recompute kinematics;
/// for setting up scenes. Out-of-range, NaN or unknown names throw and change nothing.
/// A head joint's target follows, so the servo holds it there.
void set_joint_angle(CogSim& sim, std::string_view joint, double angle_rad);

// ---- Sensors as the boards see them (these draw noise from the sim's Rng) ----

/// Potentiometer angle (rad) of an arm/hand joint: true angle + N(0, pot_noise).
double pot_angle(CogSim& sim, std::string_view joint);
/// Encoder angle (rad) of a torso or head joint, quantized to encoder_resolution.
double encoder_angle(const CogSim& sim, std::string_view joint);
/// Total normal force (N) on a tactile channel's pads (kTactileChannels index), exact.
double tactile_force(const CogSim& sim, std::size_t channel);
/// Tactile signal (V) of a channel: fsr_voltage(force) + noise, clipped to [0, v_max].
double tactile_voltage(CogSim& sim, std::size_t channel);
/// The head gyroscope: inclination and angular velocity, with noise.
GyroReading read_gyro(CogSim& sim);

// ---- Head board (position servos) ----

/// Set a head joint's position target (rad), clamped to its range; stops any rate.
void set_head_position(CogSim& sim, std::string_view joint, double angle_rad);
/// Move a head joint's target at a rate (rad/s); it stops at the range ends.
void set_head_velocity(CogSim& sim, std::string_view joint, double velocity_rad_s);

// ---- In-memory snapshots (for experiments that branch from one moment) ----

/// Everything that determines a sim's future: a full copy of its mjData, eq_active, the
/// SEA and head-servo states, the toys' sleep and the noise generator. In memory only.
struct CogSimSnapshot {
  std::unique_ptr<mjData, MjDataDeleter> data;
  std::vector<mjtByte> eq_active;
  std::array<double, kTorqueJoints.size()> commanded_nm{}, delivered_nm{};
  std::array<double, kHeadJoints.size()> head_target_rad{}, head_velocity_rad_s{};
  Rng rng{1};
  std::array<ToySleep, kToys.size()> toys;
};

/// Take a snapshot of the sim.
CogSimSnapshot snapshot(const CogSim& sim);
/// Put the sim back to a snapshot taken from it (or from a sim of the same model);
/// stepping on from there repeats the original bit for bit. A snapshot of another
/// model throws cog::InputError and changes nothing.
void restore(CogSim& sim, const CogSimSnapshot& snap);

// ---- Lookups for the renderer and trainer ----

/// MuJoCo id of a named object of the given mjtObj type; throws cog::InputError if absent.
int require_id(const CogSim& sim, int mjobj_type, std::string_view name);

}  // namespace cog::devices
