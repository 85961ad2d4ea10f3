#pragma once
// The robot options (declared in apps/help_catalog.cpp) of `cog node --robot` and `cog boot --rack FILE --robot`:
//   --body cog|kinematic   the simulated Cog (default) or pamet's stand-in
//   --vision               cameras, eye/vision and head/control (Cog)
//   --groups arm,hand      the movers groups (default both)
//   --stimuli tactile,visual  what the trigger modellers watch (default tactile)
//   --lesson FILE          boot the robot a lesson asks for (its groups, stimuli and
//                          settings) and a trainer that plays it; --fast its fast variant
#include <set>
#include <string>

#include "apps/cli_args.hpp"
#include "scenarios/robot_plan.hpp"

namespace cog::apps {

struct RobotArgs {
  pamet::RobotConfig config;
  std::string lesson_text;  // "" without --lesson
  bool fast = false;
};

/// The robot the options ask for (real time, the run's seed); throws cog::InputError with
/// one line for a bad option (unknown body, group or stimulus, an unreadable lesson,
/// --lesson with --groups or --stimuli).
RobotArgs robot_args(const Args& args, std::uint64_t seed);

/// Splits a comma-separated option value (empty items dropped).
std::vector<std::string> split_list(const std::string& s);

}  // namespace cog::apps
