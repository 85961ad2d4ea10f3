#pragma once
// A lesson's file (scenarios/scenario.proto as Protobuf text): parsing, validation, and
// the scenario as one body is taught on. Namespace cog::pamet (the scenarios are pamet's).
#include <string>
#include <vector>

#include "scenarios/scenario.pb.h"

namespace cog::pamet {

/// The body kinds a scenario can ask for.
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
/// The movers groups it uses ("arm", "hand"; both when it names none).
std::vector<std::string> groups_of(const scenario::Scenario& s);
/// The body it runs on: `asked` if set, else the file's (default "cog").
std::string body_kind(const scenario::Scenario& s, const std::string& asked = "");
/// Its phases' total robot time (s), fast or full.
double total_duration(const scenario::Scenario& s, bool fast);
/// A phase's robot time (s), fast or full.
double phase_duration(const scenario::Phase& p, bool fast);

/// The tactile channel (0..5) of a touch cue "tap:<channel name>", −1 for any other
/// object; throws cog::InputError for "tap:" with an unknown channel.
int touch_cue_channel(const std::string& object);
/// Stand-in visual features (redness, greenness, elongation, size) of a named object;
/// throws cog::InputError for an unknown one ("none" = nothing in view).
std::vector<double> object_features(const std::string& object);

/// The right arm's reach from its shoulder (m): upper arm 0.28 + forearm 0.26 + palm 0.04 (cog.xml).
inline constexpr double kArmReachM = 0.58;
/// Throws cog::InputError unless a Place is usable: in_reach, or a fixed place with a
/// finite pan in [−π, π], tilt in [−π/2, π/2], distance in [0.1, 3] m within kArmReachM of
/// the right shoulder (with the head at rest).
void validate_place(const scenario::Place& p, const std::string& where);

/// The source tree's scenarios folder ($COG_SOURCE_DIR/scenarios, else the compiled-in path).
std::string scenarios_dir();

}  // namespace cog::pamet
