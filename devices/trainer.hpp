#pragma once
// The trainer: a scripted person who acts on the simulated robot, scheduled in robot
// time and stepped with the sim. It squeezes or taps the hand's tactile pads (free
// "finger" and "thumb" bodies pushed onto pads, so the touch sensors read a real contact
// force: a tap presses one pad with the finger, a squeeze two at once with both),
// grabs an arm (mocap bodies welded to the hand and the forearm at run time), moves it along a joint
// path to a posture and lets go, presents a toy at a place in the robot's view and
// withdraws it, and walks about the room. Pure code, no CAF; one trainer per CogSim.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "devices/cog_sim.hpp"

namespace cog::devices {

/// Constant parameters of the trainer's effectors.
struct TrainerParams {
  double press_stiffness_n_m = 200.0;  ///< finger's lateral servo toward the pad centre (N/m)
  double press_damping_n_s_m = 4.0;    ///< lateral damping of that servo (N*s/m)
  double approach_damping_n_s_m = 20.0;  ///< normal damping; limits the approach speed to F/c (N*s/m)
  double approach_gap_m = 0.004;       ///< the finger starts this far off the pad surface (m)
  double tap_duration_s = 0.1;         ///< duration of a tap (s)
  double max_force_n = 20.0;           ///< largest squeeze force accepted (N)
};

/// One point of the person's walk: be at (x, y) on the floor (m, world) at time t (s).
struct PersonWaypoint {
  double t = 0;  ///< robot time (s)
  double x = 0;  ///< m
  double y = 0;  ///< m
};

/// The trainer's two fingers, free bodies in cog.xml: a tap is the finger's, a squeeze
/// presses with the finger and the thumb at once.
inline constexpr std::array<std::string_view, 2> kTrainerFingers = {"trainer_finger", "trainer_thumb"};

/// Model ids of one of the trainer's fingers (its body and free joint).
struct TrainerFinger {
  int body = -1, qpos = -1, dof = -1;
};

/// A pending or running press of one tactile channel by one of the trainer's fingers.
struct TouchAction {
  std::size_t channel = 0;  ///< kTactileChannels index
  std::size_t finger = 0;   ///< kTrainerFingers index (0 finger, 1 thumb)
  double t_start = 0, t_end = 0;  ///< s
  double force_n = 0;  ///< pressing force (N)
  bool started = false;
};

/// A pending or running grab of an arm.
struct GrabAction {
  bool right = true;  ///< which arm
  double t_start = 0, move_s = 0, hold_s = 0;  ///< s
  std::array<double, 6> posture{};  ///< target angles of the arm's 6 joints (rad, shared order)
  std::array<double, 6> start{};    ///< angles when grabbed (rad)
  bool started = false;
};

/// A pending or running presentation of a toy. While the trainer carries it the toy
/// collides with nothing: dragged on its weld along a straight path through the table,
/// other toys or a raised arm it was launched or blew up MuJoCo's solver.
struct PresentAction {
  std::string object;  ///< toy body name
  double t_start = 0, move_s = 0, hold_s = 0;  ///< s
  double pan = 0, tilt = 0, distance = 0;  ///< place relative to the head (rad, rad, m)
  std::array<double, 3> from{}, to{};  ///< world positions (m), set when it starts
  bool fixed = false;                  ///< held at `place` (world) rather than relative to the head
  std::array<double, 3> place{};       ///< world position (m) when fixed
  std::array<double, 4> quat{1, 0, 0, 0};
  std::vector<std::array<int, 2>> collision;  ///< the toy's geoms' (contype, conaffinity) before pickup
  bool started = false;
};

/// The trainer's state: its schedule and the model ids of its effectors.
struct Trainer {
  TrainerParams params;
  std::vector<TouchAction> touches;
  std::vector<GrabAction> grabs;
  std::vector<PresentAction> presents;
  std::vector<PersonWaypoint> walk;
  // Model ids, resolved by make_trainer.
  std::array<TrainerFinger, kTrainerFingers.size()> fingers;  ///< kTrainerFingers order
  int grip_mocap = -1, forearm_grip_mocap = -1, present_mocap = -1, person_mocap = -1;
  int grab_eq_right = -1, grab_eq_left = -1;                  ///< the welds at the hand
  int grab_forearm_eq_right = -1, grab_forearm_eq_left = -1;  ///< and at the forearm
  std::array<std::array<int, 2>, 6> channel_pad_sites{};  ///< a middle pad per channel, and its side sign
  std::unique_ptr<mjData, MjDataDeleter> scratch;  ///< for forward kinematics of postures
};

/// Build a trainer for a sim (its model must have the trainer bodies of cog.xml).
/// Throws cog::InputError if they are missing or params are not positive.
Trainer make_trainer(const CogSim& sim, const TrainerParams& params = {});

/// Schedule pressing a tactile channel (kTactileChannels name) with force_n newtons
/// (0 < F <= max_force) from t_start for duration_s seconds. t_start must not be in the
/// sim's past; the finger presses it, and a touch overlapping another of that finger's
/// is refused. Bad input throws cog::InputError and schedules nothing.
void squeeze(Trainer& tr, const CogSim& sim, std::string_view channel, double t_start, double force_n,
             double duration_s);
/// The same with both fingers at once: the finger presses finger_channel and the thumb
/// thumb_channel (another channel), each with force_n; refused if either finger is busy.
void squeeze(Trainer& tr, const CogSim& sim, std::string_view finger_channel, std::string_view thumb_channel,
             double t_start, double force_n, double duration_s);
/// A one-finger squeeze lasting params.tap_duration_s.
void tap(Trainer& tr, const CogSim& sim, std::string_view channel, double t_start, double force_n);

/// Schedule grabbing an arm ("right" or "left") at t_start, moving it over move_s
/// seconds (smoothly, in joint space) from where it is to `posture` (its 6 joint
/// angles, rad, shared order, within range), holding it there hold_s seconds, and
/// letting go; the trainer holds it at the hand and the forearm. Overlapping grabs are
/// refused (one arm at a time).
void grab_arm(Trainer& tr, const CogSim& sim, std::string_view arm, double t_start,
              const std::array<double, 6>& posture, double move_s, double hold_s);

/// Schedule presenting a toy (kToys) at a place in the robot's view: pan (rad, + left),
/// tilt (rad, + up) and distance (m, 0.1..3) from the head_center point in the head's
/// frame at t_start. The toy is picked up where it lies, carried there over move_s,
/// held hold_s, carried back over move_s and put down. Overlaps are refused.
void present_object(Trainer& tr, const CogSim& sim, std::string_view object, double t_start, double pan,
                    double tilt, double distance, double move_s, double hold_s);

/// The same held at a fixed world place (m) instead of a place relative to the head:
/// refused (cog::InputError, nothing scheduled) when the place is not finite or farther
/// than kArmReachM from the right shoulder — the trainer holds it for the robot to reach.
void present_object_at(Trainer& tr, const CogSim& sim, std::string_view object, double t_start,
                       const std::array<double, 3>& place, double move_s, double hold_s);

/// The right arm's reach from its shoulder (m): upper arm 0.28 + forearm 0.26 + palm 0.04.
inline constexpr double kArmReachM = 0.58;
/// Where the right palm's centre would be (world, m) with the right arm at `posture` (its
/// 6 angles, rad, within range) and every other joint as it is now: forward kinematics on
/// the trainer's scratch data, the sim unchanged. Out-of-range angles throw InputError.
std::array<double, 3> palm_at(Trainer& tr, const CogSim& sim, const std::array<double, 6>& posture);
/// The right palm's centre to a toy's centre now (m; kToys name, else InputError): the
/// ground truth of a reach.
double palm_distance(const CogSim& sim, std::string_view object);
/// The right shoulder (the r_upper_arm body's origin, world, m) now.
std::array<double, 3> right_shoulder(const CogSim& sim);

/// Set the person's walk: waypoints with strictly increasing times; the person moves
/// linearly between them, stands at the ends, and always faces the robot. Replaces
/// any earlier walk. Bad input throws and changes nothing.
void walk_person(Trainer& tr, const std::vector<PersonWaypoint>& path);

/// Move the table, and the toys lying on it, along x so that its centre stands x_m metres
/// (0.5..3) in front of the robot (cog.xml: 0.7, where a forward-leaning Cog's babbling
/// hand reaches its top). For setting up the room: refused (cog::InputError, nothing
/// moved) while a presentation is scheduled or running.
void move_table(Trainer& tr, CogSim& sim, double x_m);

/// Step the sim n_steps physics steps, applying the trainer's actions before each.
void trainer_step(Trainer& tr, CogSim& sim, int n_steps);

/// Whether any touch, grab or presentation is scheduled or running at or after time t.
bool trainer_busy(const Trainer& tr, double t);

}  // namespace cog::devices
