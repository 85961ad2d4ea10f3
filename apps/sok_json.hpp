#pragma once
// sok space as JSON: what `cog sok ls --json` and `cog sok registry --json` print, and
// what the page's API (web/) answers — one encoding for the tools and the page.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "messages/control.pb.h"

namespace cog::apps {

/// One module of an LS or FIND answer: name, kind, node, state, restarts, status,
/// parameter bytes, refused messages, last exit, spawn params, ports (name, direction,
/// type, arbitrator) and connections ("MOD:PORT" pairs).
nlohmann::json module_json(const msg::ModuleInfo& m);

/// pamet's model registry decoded from a FIND-with-params answer (movers, controllers,
/// actors, triggers, and "problems": modules whose records did not decode).
nlohmann::json registry_json(const msg::ControlReply& find_reply);

/// One checkpoint's index entry: id, robot_time_s, wall_time_unix_ms, modules, age_days, note.
nlohmann::json checkpoint_json(const msg::CheckpointMeta& m);
/// The same as `cog checkpoint ls` prints it, one line.
std::string checkpoint_line(const msg::CheckpointMeta& m);

}  // namespace cog::apps
