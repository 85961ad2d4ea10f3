#pragma once
// The node's supervision tree (DESIGN: root → node → subsystem → module shells → bodies):
//
//   node <name> [one_for_one]
//     devices | meso | perception | pamet | generic [one_for_one]   (permanent supervisors)
//       <module name>   worker, transient: a shell that crashes or is killed is restarted
//                       with its spec and the parameter memory it last reported; a shell
//                       that exits normally (`sok exit`) leaves sok space.
//
// The subsystem is chosen from the kind's name prefix (subsystem_of). A restarted shell
// tells the node (shell_up) so the node re-makes its connections. A restarted subsystem
// supervisor starts again every module the node has placed in it, from the shared table.
#include <caf/all.hpp>

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "actors/shell.hpp"
#include "supervision/supervisor.hpp"

namespace cog::actors {

/// (shell_up, module name, shell): a supervisor started a new shell for a module.
using shell_up_atom = caf::atom_constant<caf::atom("shell_up")>;

/// The subsystems, in start order.
const std::vector<std::string>& subsystems();

/// Subsystem of a kind by its name prefix: "pamet/", "emo/" → pamet; "motor/", "meso/" →
/// meso; "devices/", "device/", "sim/", "glue/", "body/" → devices; "perception/", "eye/", "head/",
/// "vision/", "touch", "saliency", "attention" → perception; anything else → generic.
std::string subsystem_of(const std::string& kind);

/// What the node and the start functions running inside supervisors share.
struct SupShared {
  struct Module {
    msg::ModuleSpec spec;
    ParamCellPtr cell;
    std::string subsystem;
    /// A shell the node spawned before this module's subsystem supervisor existed: the
    /// supervisor adopts it when it starts (instead of spawning a second shell).
    caf::actor unadopted;
  };
  std::mutex m;
  std::map<std::string, Module> modules;          // modules placed in the tree
  std::map<std::string, caf::actor_addr> subsystems;  // current subsystem supervisors (weak: no cycle)
  caf::actor subsystem(const std::string& name);
  /// Places a module and says who supervises its node-spawned `shell`: the current
  /// subsystem supervisor (returned; the caller hands the shell over with start_child),
  /// or, while that supervisor has not started yet, nobody yet (null returned; the
  /// supervisor adopts the shell when it starts). One lock, so exactly one of the two.
  caf::actor place(const std::string& name, Module m, caf::actor shell);
};
using SupSharedPtr = std::shared_ptr<SupShared>;

/// A module shell as a transient worker. `first` (may be null) is a shell already
/// spawned by the node, handed over on the first start; restarts spawn a new shell from
/// the cell and send (shell_up, name, shell) to the node.
supervision::ChildSpec module_child(NodeContextPtr ctx, caf::actor_addr node, const msg::ModuleSpec& spec,
                                    ParamCellPtr cell, caf::actor first = {});

/// Spawns the node's root supervisor with one supervisor per subsystem.
caf::actor spawn_node_tree(caf::local_actor* node, NodeContextPtr ctx, SupSharedPtr shared);

}  // namespace cog::actors

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(cog::actors::SupSharedPtr)
