#pragma once
// The node actor's insides, shared by its files (private to actors/): its state, and the
// functions of each part — modules and connections (node_modules.cpp), checkpoints
// (node_checkpoints.cpp), supervision (node_supervision.cpp), the rack's peers
// (node_rack.cpp) — that the dispatch in node.cpp calls.
#include <caf/all.hpp>

#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "actors/cluster.hpp"
#include "actors/node.hpp"
#include "actors/restore_check.hpp"
#include "actors/shell.hpp"
#include "actors/sup_tree.hpp"
#include "messages/control.pb.h"
#include "persistence/checkpoint_schedule.hpp"

namespace cog::actors::node_impl {

struct ModuleEntry {
  caf::actor shell;  // invalid while its supervisor restarts it
  msg::ModuleSpec spec;
  ModuleDecl decl;
  ParamCellPtr cell;
  std::string subsystem;
};

struct NodeState {
  static inline const char* name = "cog.node";
  NodeContextPtr ctx;
  NodeOptions opts;
  std::map<std::string, ModuleEntry> modules;
  caf::actor locator;
  bool dumping = false;  // a checkpoint is being gathered
  persistence::CheckpointScheduleState schedule;  // the last checkpoint into opts.db_dir
  caf::error quit_reason;  // set while the node waits for its tree to stop
  caf::actor tree;       // the root supervisor
  SupSharedPtr shared = std::make_shared<SupShared>();
  std::vector<msg::Connection> conns;  // every connection made, to re-make after a shell restart
  std::map<std::string, caf::response_promise> pending_kill;  // kill --shell answered once back
  std::map<std::string, caf::actor> peers;                    // rack nodes reached, by name
  std::map<std::string, msg::ModuleInfo> remote;              // modules on peers this node is connected with
  std::vector<caf::response_promise> peer_waiters;            // (peer, query): answered when all are up
  std::vector<msg::Connection> pending;                       // restored connections to peers not yet reached
};

// A checkpoint was taken into the node's db at robot time `now` (s).
inline void note_taken(NodeState& st, double now) {
  if (now < st.schedule.last_robot_time_s) st.schedule.last_robot_time_s = now;
  persistence::note_checkpoint(st.schedule, now);
}

// In a rack: is `module` placed on another node?
inline bool elsewhere(const NodeState& st, const std::string& module) {
  return st.opts.rack && place(*st.opts.rack, module) != st.ctx->node_name;
}

inline std::size_t peers_expected(const NodeState& st) {
  return st.opts.rack ? static_cast<std::size_t>(st.opts.rack->nodes_size() - 1) : 0;
}

inline void note_remote(NodeState& st, const std::string& module) {
  auto& m = st.remote[module];
  m.mutable_spec()->set_name(module);
  m.mutable_spec()->set_node(place(*st.opts.rack, module));
  m.set_state("remote");
}

inline bool same(const msg::Connection& a, const msg::Connection& b) {
  return a.src_module() == b.src_module() && a.src_port() == b.src_port() && a.dst_module() == b.dst_module() &&
         a.dst_port() == b.dst_port();
}
inline void note_conn(NodeState& st, const msg::Connection& c) {
  for (const auto& x : st.conns)
    if (same(x, c)) return;
  st.conns.push_back(c);
}
inline void forget_conn(NodeState& st, const msg::Connection& c) {
  st.conns.erase(std::remove_if(st.conns.begin(), st.conns.end(), [&](auto& x) { return same(x, c); }),
                 st.conns.end());
}

using node_actor = caf::stateful_actor<NodeState>;
using Done = std::function<void(const std::string&)>;

/// A ControlReply's bytes: refused with `what`, or done with `text`.
std::string reply_error(const std::string& what);
std::string reply_ok(const std::string& text = {});
std::string err_text(const caf::error& e);
std::string port_list(const ModuleDecl& d, bool inport);
void register_module(node_actor* self, const std::string& name);
void attach_locator(node_actor* self, caf::actor loc);
void spawn_own_locator(node_actor* self);
RestoreView view_of(const NodeState& st);
std::string do_spawn(node_actor* self, msg::ModuleSpec spec, const std::string& params, std::uint32_t restarts);
std::string check_connection(const NodeState& st, const msg::Connection& c);
void do_connect(node_actor* self, const msg::Connection& c, Done done);
void do_connect(node_actor* self, const msg::Connection& c, caf::response_promise rp);
void do_disconnect(node_actor* self, const msg::Connection& c, caf::response_promise rp);
void do_ls(node_actor* self, caf::response_promise rp);
void do_find(node_actor* self, const msg::ControlRequest& req, caf::response_promise rp);
bool forward_to_placement(node_actor* self, const msg::ControlRequest& req, const std::string& module,
                          caf::response_promise& rp);
std::string db_of(const NodeState& st, const msg::ControlRequest& req);
std::string names_line(const std::vector<std::string>& v);
void do_dump(node_actor* self, const std::string& db, const std::string& note,
             std::function<void(std::string)> done);
void do_restore(node_actor* self, const msg::ControlRequest& req, caf::response_promise rp);
/// CHECKPOINTS: the reply listing the checkpoints in the node's db (or the request's).
std::string do_checkpoints(node_actor* self, const msg::ControlRequest& req);
persistence::CheckpointScheduleParams schedule_params(const NodeState& st);
void sync_schedule(NodeState& st, double now);
void schedule_checkpoint(node_actor* self);
void periodic_checkpoint(node_actor* self);
void kill_shell(node_actor* self, const std::string& module, caf::response_promise rp);
void do_tree(node_actor* self, caf::response_promise rp);
void adopt_shell(node_actor* self, const std::string& name, caf::actor shell);
void forget_module(node_actor* self, std::string name);
void quit_node(node_actor* self, const caf::error& reason);
void peer_up(node_actor* self, const std::string& name, caf::actor a);
void try_peer(node_actor* self, const std::string& name);
bool peer_down(node_actor* self, const caf::actor_addr& who);

/// The entry of `module` with its shell up, or nullptr once `rp` has the refusal (an
/// unknown module, or its shell being restarted).
inline const ModuleEntry* live_shell(node_actor* self, const std::string& module, caf::response_promise& rp) {
  auto it = self->state.modules.find(module);
  if (it == self->state.modules.end()) {
    rp.deliver(reply_error("unknown module '" + module + "'"));
    return nullptr;
  }
  if (!it->second.shell) {
    rp.deliver(reply_error(module + "'s shell is being restarted"));
    return nullptr;
  }
  return &it->second;
}

// Forwards a lifecycle command to one module's shell.
template <class... Ts>
void to_shell(node_actor* self, const std::string& module, caf::response_promise rp, std::string done, Ts... xs) {
  const ModuleEntry* e = live_shell(self, module, rp);
  if (!e) return;
  self->request(e->shell, std::chrono::seconds(10), xs...)
      .then([=]() mutable { rp.deliver(reply_ok(done)); },
            [=](const caf::error& e) mutable { rp.deliver(reply_error(err_text(e))); });
}


}  // namespace cog::actors::node_impl
