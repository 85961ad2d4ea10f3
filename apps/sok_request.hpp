#pragma once
// What `cog sok VERB ...` asks of a node, built from its command line alone (no node, no
// network): bad input is refused before anything is reached.
#include <optional>
#include <set>
#include <string>

#include "apps/cli_args.hpp"
#include "messages/control.pb.h"

namespace cog::apps {

/// The control request of a parsed `cog sok` command line (positionals VERB ...; options
/// those of `sok` in apps/help_catalog.cpp); nullopt for `echo`, which taps a port instead. Throws
/// cog::InputError with a usage line for an unknown verb, missing or extra operands,
/// malformed MODULE:PORT or key=value, or options that do not fit the verb.
std::optional<msg::ControlRequest> sok_request(const Args& args);

}  // namespace cog::apps
