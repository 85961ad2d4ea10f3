#pragma once
// The body a scenario runs on, booted into a deterministic Runtime:
//   "cog"        the simulated Cog: MuJoCo physics and the device glue (devices/modules
//                boot_body), meso's motor/msprings and motor/jlimits, perception's touch
//                (the FSR pads' channels normalised) and, for visual stimuli, the cameras,
//                eye/vision (STATE.features around the tracked target) and head/control.
//                The trainer acts in the simulated room (SimEffector): it presses the
//                hand's pads with its finger, carries toys into view, grabs and moves the
//                arm. Everything pamet senses comes from the sensors.
//   "kinematic"  pamet's stand-in (pamet/kinematic-body): 8 joints integrating the muscle
//                velocities, and the trainer's stand-in senses (tactile levels, 4-element
//                feature vectors). Fast; for the unit tests of pamet's learning.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "actors/runtime.hpp"
#include "devices/modules/sim_world.hpp"
#include "scenarios/trainer.hpp"

namespace cog::pamet {

// The body kinds a scenario can ask for: kCogBody, kKinematicBody (scenario_file.hpp).

/// Where the rest of a scenario's network connects to the body.
struct ScenarioBody {
  std::string name;              ///< kCogBody or kKinematicBody
  std::string muscles;           ///< inport for the movers' CMD.muscles (MaskedCommand, meso order)
  std::string arm, hand;         ///< outports: arm (6) and hand (2) joint angles (rad)
  std::string tactile;           ///< outport: six tactile channels, 0..1
  std::string visual;            ///< outport: the visual feature vector ("" when not booted)
  std::size_t visual_dim = 0;    ///< its length
  std::map<std::string, std::string> mover_params;  ///< what the movers need on this body (velocity_scale)
  std::map<std::string, std::string> reward_params;  ///< the action and trigger modellers' reward conditioning here (rise_threshold)
  std::map<std::string, std::string> streams;  ///< more outports worth recording, by name (tracker)
  double tick_s = 0.005;         ///< the Runtime's tick to advance with (s): the sim's control loops need 1 ms
  std::shared_ptr<TrainerEffector> effector;  ///< the trainer's hands in the sim (null: stand-in)
  std::shared_ptr<devices::SimWorld> world;   ///< the sim (null on the stand-in)
};

/// Boots body `kind` (kCogBody, kKinematicBody) and the trainer module "trainer" into rt;
/// `visual` asks for the cameras and the vision modules (cog body). `params` are the
/// scenario's "body.<param>" parameters (stand-in: relax, noise, gain; cog: complex,
/// torso_k, squeeze_n, rise_threshold, ...). Throws cog::InputError naming what failed.
ScenarioBody boot_scenario_body(actors::Runtime& rt, const std::string& kind, bool visual,
                                const std::map<std::string, std::string>& params);

/// The trainer's hands in the simulated room (devices::Trainer): a tap presses one pad
/// channel with the trainer's finger, a squeeze two at once with its finger and thumb
/// (the last two channels named), a presentation carries the toy in front of the eyes,
/// a guide grabs the right arm.
/// Robot time t is sim time t − world.robot_t0(). Refusals (the finger or the gripping
/// hand busy, a posture out of range) return false/NaN and are counted.
class SimEffector final : public TrainerEffector {
 public:
  struct Params {
    double squeeze_force_n = 10.0;  ///< force of a touch at level 1, per finger (N)
    double tap_s = 0.1;             ///< a tap (one channel) lasts at most this (s): touch normalises each pad to
                                    ///< 1, so only its brevity keeps a cue tap from feeling like the squeeze
    double move_s = 0.4;            ///< a toy's carry time into view (s)
    double pan = 0.0, tilt = 0.1;   ///< where toys are shown, relative to the head (rad)
    double distance_m = 0.15;       ///< how far in front of the head (m; perception's features experiment's:
                                    ///< at 0.3 m the 7 cm ball covers a fifth of eye/features' window)
  };
  SimEffector(std::shared_ptr<devices::SimWorld> world, Params p);
  bool touch(const std::vector<std::size_t>& channels, double level, double duration_s, double now) override;
  double present(const std::string& object, double from, double duration_s, double now) override;
  bool guide(const std::vector<double>& target, double move_s, double hold_s, double now) override;
  /// Actions the sim's trainer refused so far.
  std::size_t refused() const { return refused_; }

 private:
  double sim_start(double robot_t) const;  // a sim time not in the sim's past
  std::shared_ptr<devices::SimWorld> world_;
  Params p_;
  std::size_t refused_ = 0;
};

}  // namespace cog::pamet
