#pragma once
// The node actor: one per process. Spawns module shells by kind, keeps the node's
// table of modules, makes and breaks connections (refusing mismatched types with an
// error naming both), forwards lifecycle commands, and keeps the locator informed.
// It answers the control plane:
//   (control, ControlRequest bytes) → ControlReply bytes
//   (tap, module, port, actor)      → ControlReply bytes (used by `cog sok echo`)
//   (locator, actor)                           attach to another node's locator
//   (locator, query)                → actor    the locator in use (invalid while down)
// DUMP gathers a ModuleRecord from every shell (each answers from its own state, so no
// control loop waits), stages them in one CheckpointBuilder and commits one checkpoint
// to the RocksDB store in ControlRequest::db (or NodeOptions::db_dir). RESTORE loads the
// latest (or checkpoint_id) checkpoint, validates all of it first (unknown kinds named in
// one error, dangling connections, names already running, bad parameters, mismatched
// port types: nothing is spawned), then spawns every module by kind with its parameter
// memory and restart count and re-makes every connection.
// Supervision (actors/sup_tree.hpp): every shell is a transient worker of its subsystem's
// supervisor under the node's root supervisor. KILL with shell=true kills the shell
// outright; the reply comes once the supervisor's new shell is back with its parameter
// memory (the last the shell reported) and its connections (the node's records). TREE
// answers the rendered supervision tree with restart counts. The node leaves after its
// tree has stopped every shell.
// Racks (actors/cluster.hpp): with NodeOptions::rack set, connections whose ends are on
// different nodes are made by the source's node (rconnect to the destination's node);
// peers are watched and their modules listed as "remote" or "lost"; restore_on_start
// brings a returning node's modules back from its latest checkpoint and reconnects them.
#include <caf/all.hpp>

#include "actors/node_context.hpp"
#include "messages/rack.pb.h"

namespace cog::actors {

struct NodeOptions {
  bool own_locator = true;          // spawn and supervise a locator on this node
  double locator_restart_s = 1.0;   // respawn delay of an own locator that died
  std::string db_dir = "build/sok-db";  // checkpoint store used when a request names none
  std::shared_ptr<const msg::Rack> rack;  // set: this node is one of a rack (see actors/cluster.hpp)
  bool restore_on_start = false;    // restore the latest checkpoint of db_dir at start (a node that returns)
  double checkpoint_every_min = 0;  // periodic checkpoints every N robot-minutes into db_dir (0: off)
};

/// Spawns the node actor.
caf::actor spawn_node(caf::actor_system& sys, NodeContextPtr ctx, NodeOptions opts = {});

}  // namespace cog::actors
