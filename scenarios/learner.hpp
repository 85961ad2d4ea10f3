#pragma once
// The one learner: the robot's learning settings (movers, the proto-mover/action/trigger
// modellers, controllers, actors, triggers) for its whole life, in one table with the
// reason for each value (learner.cpp). Every robot the scenarios boot takes them
// (robot_config, `cog node --robot`); a lesson's own params override them, and the shipped
// lessons set none but the documented exceptions (scenarios/README.md, "The one learner").
// Keys are the scenario files' "<module>.<param>" (child.* go to what a proto-module spawns;
// proto-trigger-modeller's on.<modality>.* to the modellers of that sense only).
#include <map>
#include <string>
#include <vector>

namespace cog::pamet {

/// One setting: its value on a full-length life, in the fast variant (empty: the same),
/// on the simulated Cog (empty: the same; applied over either), and why.
struct LearnerSetting {
  std::string key, value, fast, cog, why;
};

/// The table, in the modules' order.
const std::vector<LearnerSetting>& learner_settings();

/// The settings as "<module>.<param>" → value for `body` ("cog" | "kinematic"), fast or full.
std::map<std::string, std::string> learner_params(const std::string& body, bool fast);

}  // namespace cog::pamet
