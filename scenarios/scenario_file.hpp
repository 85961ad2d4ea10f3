#pragma once
// Scenario files (scenarios/scenario.proto as textproto): parsing and validation, and the
// names a file may use (objects, touch cues, bodies). Pure: no runtime, no robot; what
// `cog scenario run` reads before anything starts (and what fuzz/scenario_fuzz feeds).
#include <string>
#include <vector>

#include "scenarios/scenario.pb.h"

namespace cog::pamet {

/// The bodies a scenario runs on.
inline constexpr const char* kCogBody = "cog";
inline constexpr const char* kKinematicBody = "kinematic";

/// Parses a scenario from Protobuf text; throws cog::InputError naming the file and the
/// parser's complaint, or the first inconsistency (unknown group, empty posture, ...).
scenario::Scenario parse_scenario(const std::string& text, const std::string& origin = "<text>");
/// Reads and parses a file (InputError when unreadable).
scenario::Scenario load_scenario(const std::string& path);
/// Throws cog::InputError unless the scenario is usable.
void validate(const scenario::Scenario& s);
/// The scenario as `body` is taught and tested on it: on "cog" each posture with cog_joints takes them.
scenario::Scenario for_body(const scenario::Scenario& s, const std::string& body);
/// The groups the scenario trains (its `groups`, default arm and hand).
std::vector<std::string> scenario_groups(const scenario::Scenario& s);

/// The tactile channel (0..5) of a touch cue "tap:<channel name>", −1 for any other
/// object; throws cog::InputError for "tap:" with an unknown channel.
int touch_cue_channel(const std::string& object);
/// Stand-in visual features (redness, greenness, elongation, size) of a named object;
/// throws cog::InputError for an unknown one ("none" = nothing in view).
std::vector<double> object_features(const std::string& object);

}  // namespace cog::pamet
