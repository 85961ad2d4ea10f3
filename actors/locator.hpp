#pragma once
// The locator (thesis: soklocate): a registry of sok space — module names, nodes, ports
// and their types — answering queries for modules and compatible ports. Data never
// flows through it. Modules keep running while it is down; nodes register their
// modules again when it returns.
//
// Protocol:
//   (register, ModuleInfo bytes, shell actor) → ok     add or replace a module's record
//   (unreg, name)                            → ok
//   (lookup, name)                           → (ModuleInfo bytes, shell actor) | error
//   (list)                                   → vector<string> of ModuleInfo bytes, by name
//   (list, prefix)                           → the same for names under a prefix ("motor/")
//   (compat, PortType bytes, want_inport)    → vector<string> "module:port" that can connect
#include <caf/all.hpp>

namespace cog::actors {

caf::behavior locator_fun(caf::event_based_actor* self);

}  // namespace cog::actors
