#pragma once
// The whole robot as one plan of modules and connections, built the same way by the
// deterministic runner (cog scenario run, cog experiment), `cog node --robot` and `cog
// boot --rack --robot`:
//   body     "cog": the simulated Cog — sim/world and the glue (devices/modules/robot.hpp),
//            meso's motor/msprings and motor/jlimits, perception's touch on the FSR pads
//            and, with vision, the wide cameras, eye/vision and head/control;
//            "kinematic": pamet's stand-in (pamet/kinematic-body, which also relays the
//            trainer's touch and what it shows as its senses)
//   learner  age, emo/happy, the movers per group and the four proto-modules (which spawn
//            the rest at run time through the node's control plane); with vision also the
//            proto-transform-modeller (the arm × the tracker's gaze, §5.3.5)
//   trainer  with a lesson: the `trainer` module playing it (scenarios/trainer_module.hpp)
// Placement (racks): the trainer on the Cog body acts through the node's SimWorld, so it
// is placed beside sim/world, as the glue is (the node refuses it elsewhere).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "actors/requests.hpp"
#include "actors/runtime.hpp"
#include "devices/modules/sim_world.hpp"
#include "scenarios/scenario_file.hpp"
#include "scenarios/sim_effector.hpp"

namespace cog::pamet {

/// Where the rest of the robot connects to its body.
struct BodyPorts {
  std::string name;              ///< kCogBody or kKinematicBody
  std::string muscles;           ///< inport for the movers' CMD.muscles (MaskedCommand, meso order)
  std::string arm, hand;         ///< outports: arm (6) and hand (2) joint angles (rad)
  std::string tactile;           ///< outport: six tactile channels, 0..1
  std::string visual;            ///< outport: the visual feature vector ("" without vision)
  std::size_t visual_dim = 0;    ///< its length
  std::string gaze;              ///< outport: where the eyes look (pan, tilt rad; distance m), "" without vision
  std::map<std::string, std::string> mover_params;   ///< what the movers need on this body (velocity_scale)
  std::map<std::string, std::string> reward_params;  ///< the modellers' reward conditioning here (rise_threshold)
  std::map<std::string, std::string> streams;        ///< more outports worth recording, by name (torso, tracker)
  double tick_s = 0.005;         ///< the deterministic Runtime's tick (s): the sim's control loops need 1 ms
};

/// What a robot is booted with.
struct RobotConfig {
  std::string body = kCogBody;               ///< kCogBody | kKinematicBody
  bool vision = false;                       ///< cog: cameras, eye/vision, head/control (visual stimuli)
  std::vector<std::string> groups = {"arm", "hand"};  ///< movers groups
  std::vector<std::string> stimuli;          ///< "tactile", "visual": what the trigger modellers watch (none: no proto-trigger-modeller)
  std::map<std::string, std::string> params;  ///< "<module>.<param>" settings ("body.<param>" for the body)
  double age_rate = 1;                       ///< robot days per day
  bool real_time = false;                    ///< real mode: sim/world on its own thread, slipping when behind
  std::uint64_t seed = 1;                    ///< the run's seed (the sim's noise)
};

struct RobotPlan {
  actors::Plan plan;
  BodyPorts ports;
};

/// The robot's modules and connections (no trainer). Throws cog::InputError for a bad
/// config (unknown body or body parameter, a non-number, a group or stimulus unknown).
RobotPlan plan_robot(const RobotConfig& c);

/// The `trainer` module that plays `lesson_text` (a scenario file's text) on a robot
/// planned with `c`, and its connections to `ports`.
actors::Plan trainer_plan(const RobotConfig& c, const BodyPorts& ports, const std::string& lesson_text, bool fast);

/// The robot a scenario asks for: its groups, stimuli, age rate and parameters (fast and
/// body variants merged), on `body`.
RobotConfig robot_config(const scenario::Scenario& s, const std::string& body, bool fast, std::uint64_t seed);

/// The body alone, built in rt, with the trainer's hands in the room (harnesses and
/// tests of the body). Throws cog::InputError naming what failed.
struct BootedBody {
  BodyPorts ports;
  std::shared_ptr<devices::SimWorld> world;     ///< null on the stand-in
  std::shared_ptr<SimEffector> effector;        ///< null on the stand-in
};
BootedBody boot_scenario_body(actors::Runtime& rt, const std::string& kind, bool vision,
                              const std::map<std::string, std::string>& body_params);

/// SimEffector's settings from body parameters (squeeze_n, distance_m, tilt, tap_s).
SimEffector::Params effector_params(const std::map<std::string, std::string>& body_params);

}  // namespace cog::pamet
