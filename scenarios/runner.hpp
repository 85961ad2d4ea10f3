#pragma once
// Runs a trainer's scenario (scenarios/scenario.proto) in a deterministic Runtime
// (virtual robot time): boots the robot (scenarios/robot_plan.hpp: the body, the learner)
// and the trainer module with the lesson, lets robot time pass until the trainer has
// played it, and returns what the trainer measured. Namespace cog::pamet.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "actors/module_kind.hpp"
#include "scenarios/scenario.pb.h"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {

struct ScenarioOptions {
  std::uint64_t seed = 1;
  bool fast = false;           // use fast_duration_s and fast_params
  std::string report_html;     // write the HTML report here (empty: none)
  std::string db;              // checkpoint sok space into this CheckpointStore dir at the end (empty: none)
  std::ostream* progress = nullptr;  // a progress line per 10 % of robot time
  std::string body;            // "cog" | "kinematic"; empty: the file's body (default "cog")
  std::string restore;         // start from the latest checkpoint in this CheckpointStore dir (the robot
                               // that learned before, robot time and age going on) instead of a new robot
  std::vector<std::string> groups, stimuli;  // the robot's movers groups and stimuli instead of the file's (a life's
                                             // robot has every group and sense from birth); empty: the file's
};

/// Runs the scenario. Returns the trainer's result (Lesson::result: "scenario", "body",
/// "seed", "fast", "robot_time_s", "measurements": {name: value, ...}, "learned": {...},
/// "phases": [...], ...) with "module_status", "spawn_errors" (refused requests), "db",
/// "report".
nlohmann::json run_scenario(const scenario::Scenario& s, const ScenarioOptions& opts);

/// Every module kind a scenario's network uses: generic, pamet, the simulated body
/// (devices + meso), perception and the trainer.
const actors::KindRegistry& scenario_kinds();

}  // namespace cog::pamet
