#pragma once
// Whether a node may restore a checkpoint — everything it would do wrong, as one line —
// and the placement rule of node-local services. Pure (no CAF): the node passes what it
// has through RestoreView; unit-tested in restore_check_test.cpp.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "actors/module_kind.hpp"
#include "actors/requests.hpp"
#include "persistence/checkpoint.hpp"

namespace cog::actors {

/// What a node has, as the checks see it.
struct RestoreView {
  const KindRegistry* kinds = nullptr;
  std::string node_name;
  /// The declaration of a module running on this node, or nullptr.
  std::function<const ModuleDecl*(const std::string&)> running;
  /// The specs of the modules running on this node.
  std::function<std::vector<msg::ModuleSpec>()> running_specs;
  /// Whether a rack's placement puts `module` on another node.
  std::function<bool(const std::string&)> elsewhere;
  /// Whether the node has the node-local service `name` (actors/services.hpp).
  std::function<bool(const std::string&)> has_service;
};

/// "" when `spec` may run here: its kind needs no service, or the service is there, or a
/// module providing it runs here or is among `coming` (a restore's modules); else the
/// error line naming the module that must be beside it.
std::string missing_service(const RestoreView& v, const msg::ModuleSpec& spec, const std::vector<msg::ModuleSpec>& coming);

/// "" when `cp` can be restored here: every kind known, no module running already (here
/// or placed elsewhere), every needed service there or coming, every spec declaring,
/// every connection naming existing ports of compatible types (a connection to a module
/// placed elsewhere is left to that node). Fills `decls` with the checkpoint's
/// declarations by module name.
std::string check_restore(const RestoreView& v, const persistence::Checkpoint& cp, std::map<std::string, ModuleDecl>& decls);

/// "" when every module of `plan` declares with `kinds` (known kind, good parameters) and
/// every connection between two of its modules joins existing ports of compatible types;
/// else the first problem as one line (what a tool checks before it spawns anything).
std::string check_network(const KindRegistry& kinds, const Plan& plan);

/// The port `port` of `d` (an inport if `inport`), or nullptr.
const msg::PortDecl* find_decl(const ModuleDecl& d, const std::string& port, bool inport);

}  // namespace cog::actors
