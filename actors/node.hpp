#pragma once
// The node actor: one per process. Spawns module shells by kind, keeps the node's
// table of modules, makes and breaks connections (refusing mismatched types with an
// error naming both), forwards lifecycle commands, and keeps the locator informed.
// It answers the control plane:
//   (control, ControlRequest bytes) → ControlReply bytes
//   (tap, module, port, actor)      → ControlReply bytes (used by `cog sok echo`)
//   (locator, actor)                           attach to another node's locator
//   (locator, query)                → actor    the locator in use (invalid while down)
#include <caf/all.hpp>

#include "actors/node_context.hpp"

namespace cog::actors {

struct NodeOptions {
  bool own_locator = true;          // spawn and supervise a locator on this node
  double locator_restart_s = 1.0;   // respawn delay of an own locator that died
};

/// Spawns the node actor.
caf::actor spawn_node(caf::actor_system& sys, NodeContextPtr ctx, NodeOptions opts = {});

}  // namespace cog::actors
