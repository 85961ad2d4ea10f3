#pragma once
// A lesson's measurements (scenario.proto's Measurement kinds), computed from what the
// lesson left: the trainer's log (its events and 10 Hz samples), the model registry as
// sok space held it over the lesson, and the phases' spans. One function per question.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pamet/modules/registry.hpp"
#include "scenarios/scenario.pb.h"
#include "scenarios/trainer.hpp"

namespace cog::pamet {

/// What a lesson leaves to be measured.
struct LessonLog {
  const scenario::Scenario& s;                          // as taught (for_body applied)
  const ScenarioTrainer& trainer;                       // events, samples, goals
  const ModelRegistry& reg;                             // kept over the lesson (observe)
  std::vector<std::pair<double, double>> phase_spans;   // [start, end) of each phase played (robot s)
  std::string arm_port, hand_port;                      // the body's STATE.arm / STATE.hand outports
  const std::string& state_port(const std::string& group) const { return group == "hand" ? hand_port : arm_port; }
};

/// Whether a phase's `until` ("mover_modellers_done", "actors>=2", ...) holds for reg;
/// false for "". The counts are of what came after `before` (the robot as the lesson
/// found it: a restored robot's earlier models do not count). Throws cog::InputError for
/// an unknown one.
bool until_met(const std::string& until, const ModelRegistry& reg, const ModelRegistry& before = {});

/// One measurement's value (NaN when it has none); its by-products (counts per phase,
/// hits and n, baselines) go into `extra` as "<name>_<what>".
double measure(const LessonLog& log, const scenario::Measurement& m, nlohmann::json& extra);

}  // namespace cog::pamet
