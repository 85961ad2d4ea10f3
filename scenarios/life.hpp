#pragma once
// A life (scenarios/life.proto): its file, the retention test after each lesson (every
// skill learned so far, replayed from each lesson's own test), and the per-lesson,
// per-skill table. Pure: `cog life` (apps/life_cmd.cpp) runs the processes.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/life.pb.h"
#include "scenarios/scenario.pb.h"

namespace cog::pamet {

/// One lesson of a life, its scenario loaded.
struct LifeStep {
  scenario::LifeLesson lesson;
  std::string path;          ///< the scenario file
  std::string skill;         ///< lesson.skill, else the scenario's name
  scenario::Scenario scenario;
};

/// A life file loaded: its lessons' scenarios read relative to the file's folder. Throws
/// cog::InputError for a parse error, no lessons, an unreadable or invalid lesson, two
/// lessons of one skill, a test_from that names no phase, or a criterion on a measurement
/// the lesson does not make or with an op other than >=, <=, >, <.
struct LoadedLife {
  scenario::Life life;
  std::vector<LifeStep> steps;
};
LoadedLife parse_life(const std::string& text, const std::string& folder, const std::string& origin = "<text>");
LoadedLife load_life(const std::string& path);

/// The test of every skill in `learned` (in order): each skill's phases from test_from on
/// (named "<skill>/<phase>", durations fixed as fast or full), its measurements of those
/// phases and its registry measurements (named "<skill>/<name>"; goal_shift, reward and presentation
/// counts left out: nothing is rewarded). Its groups and stimuli are the life's.
scenario::Scenario retention_scenario(const scenario::Life& life, const std::vector<LifeStep>& learned, bool fast);

/// Whether value meets a criterion (false for a non-number).
bool criterion_met(const scenario::Criterion& c, const nlohmann::json& value);

/// One skill's row from a measurements object: {"skill", "measurements": {name: value},
/// "criteria": {"<m> <op> <v>": bool}, "pass"}; `prefix` is "" for the lesson itself,
/// "<skill>/" in a retention test (criteria on measurements it lacks, or that have no value
/// there, are left out).
nlohmann::json skill_row(const LifeStep& step, const nlohmann::json& measurements, const std::string& prefix);

/// The life's report as a text table: per lesson its robot time, rewards and learning,
/// then per skill learned so far the retention test's figures and criteria.
std::string life_table(const nlohmann::json& life);

}  // namespace cog::pamet
