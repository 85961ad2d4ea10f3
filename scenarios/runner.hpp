#pragma once
// Runs a trainer's scenario (scenarios/scenario.proto) on pamet's modules in a
// deterministic Runtime (virtual robot time): boots the body stand-in, the trainer, the
// movers, emo/happy, age and the proto-modules, plays the phases, and computes the
// measurements the file names. Namespace cog::pamet (the scenarios are pamet's).
#include <cstdint>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "actors/module_kind.hpp"
#include "scenarios/scenario.pb.h"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {

struct ScenarioOptions {
  std::uint64_t seed = 1;
  bool fast = false;           // use fast_duration_s and fast_params
  std::string report_html;     // write the HTML report here (empty: none)
  std::string db;              // save the model registry to this CheckpointStore dir (empty: none)
  std::ostream* progress = nullptr;  // a progress line per 10 % of robot time
  std::string body;            // "cog" | "kinematic"; empty: the file's body (default "cog")
};

/// Runs the scenario. Returns {"scenario", "body": "cog"|"kinematic", "seed", "fast",
/// "robot_time_s", "measurements": {name: value, ...}, "learned": {...}, "phases": [...],
/// "spawn_errors": [...]}.
nlohmann::json run_scenario(const scenario::Scenario& s, const ScenarioOptions& opts);

/// Every module kind a scenario's network uses: generic, pamet, the simulated body
/// (devices + meso) and perception.
const actors::KindRegistry& scenario_kinds();

/// The source tree's scenarios folder ($COG_SOURCE_DIR/scenarios, else the compiled-in path).
std::string scenarios_dir();

}  // namespace cog::pamet
