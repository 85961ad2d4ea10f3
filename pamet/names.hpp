#pragma once
// Module-name prefixes of thesis Table 5.1, for run-time modules named
// "_ABC/0xNNNNNNNN" with cog::hashed_name(prefix, description) (common/hash.hpp), and
// the canonical descriptions pamet hashes so the same function gets the same name.
#include <string>

namespace cog::pamet {

/// Table 5.1 prefixes: instance modules and their modellers.
namespace prefix {
inline constexpr const char* kMover = "MV";                        // _MV/  mover
inline constexpr const char* kMoverModeller = "MvMOD";             // _MvMOD/
inline constexpr const char* kController = "CTRL";                 // _CTRL/
inline constexpr const char* kPositionConstantActor = "PCA";       // _PCA/
inline constexpr const char* kPositionConstantModeller = "PCMod";  // _PCMod/
inline constexpr const char* kPositionParameterActor = "PPA";      // _PPA/
inline constexpr const char* kPositionParameterModeller = "PPMod"; // _PPMod/
inline constexpr const char* kPositionTrigger = "PTG";             // _PTG/
inline constexpr const char* kPositionTriggerModeller = "PTMod";   // _PTMod/
inline constexpr const char* kTransformer = "XFM";                 // _XFM/
inline constexpr const char* kTransformModeller = "XFMMod";        // _XFMMod/
}  // namespace prefix

/// Description of a mover modeller: "mover-modeller <mover> on <state>".
std::string mover_modeller_description(const std::string& mover, const std::string& state);
/// Description of a controller: "controller <state> of <sorted mover ids joined by ','>".
std::string controller_description(const std::string& state, std::string movers_csv);
/// Description of an action modeller or actor: "<kind> <state> [<goal_state>] #<model id>".
std::string action_description(const std::string& kind, const std::string& state, const std::string& goal_state,
                               unsigned model_id);
/// Description of a trigger modeller or trigger: "trigger <stimulus> -> <actor> #<model id>".
std::string trigger_description(const std::string& stimulus, const std::string& actor, unsigned model_id);

/// Description of a transform modeller: "transform-modeller <x> -> <y>".
std::string transform_modeller_description(const std::string& x, const std::string& y);
/// Description of a transformer: "transformer <x> -> <y>".
std::string transformer_description(const std::string& x, const std::string& y);

}  // namespace cog::pamet
