#include "actors/node.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <set>

#include "actors/arbitrator.hpp"
#include "actors/atoms.hpp"
#include "actors/checkpointing.hpp"
#include "actors/cluster.hpp"
#include <caf/io/all.hpp>
#include <iostream>
#include "actors/locator.hpp"
#include "actors/shell.hpp"
#include "actors/sup_tree.hpp"
#include "common/check.hpp"
#include "messages/control.pb.h"
#include "persistence/checkpoint_store.hpp"

namespace cog::actors {
namespace {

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

// In a rack: is `module` placed on another node?
bool elsewhere(const NodeState& st, const std::string& module) {
  return st.opts.rack && place(*st.opts.rack, module) != st.ctx->node_name;
}

std::size_t peers_expected(const NodeState& st) {
  return st.opts.rack ? static_cast<std::size_t>(st.opts.rack->nodes_size() - 1) : 0;
}

void note_remote(NodeState& st, const std::string& module) {
  auto& m = st.remote[module];
  m.mutable_spec()->set_name(module);
  m.mutable_spec()->set_node(place(*st.opts.rack, module));
  m.set_state("remote");
}

bool same(const msg::Connection& a, const msg::Connection& b) {
  return a.src_module() == b.src_module() && a.src_port() == b.src_port() && a.dst_module() == b.dst_module() &&
         a.dst_port() == b.dst_port();
}
void note_conn(NodeState& st, const msg::Connection& c) {
  for (const auto& x : st.conns)
    if (same(x, c)) return;
  st.conns.push_back(c);
}
void forget_conn(NodeState& st, const msg::Connection& c) {
  st.conns.erase(std::remove_if(st.conns.begin(), st.conns.end(), [&](auto& x) { return same(x, c); }),
                 st.conns.end());
}
using node_actor = caf::stateful_actor<NodeState>;

std::string reply_error(const std::string& what) {
  msg::ControlReply r;
  r.set_ok(false);
  r.set_error(what);
  return r.SerializeAsString();
}
std::string reply_ok(const std::string& text = {}) {
  msg::ControlReply r;
  r.set_ok(true);
  r.set_text(text);
  return r.SerializeAsString();
}

std::string err_text(const caf::error& e) {
  // CAF errors made by cog carry the message as their context.
  auto s = caf::to_string(e.context());
  // to_string of a message with one string is ("text"); strip the wrapping.
  if (s.size() >= 4 && s.front() == '(' && s.back() == ')') s = s.substr(1, s.size() - 2);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s.empty() ? caf::to_string(e) : s;
}

const msg::PortDecl* find_decl(const ModuleDecl& d, const std::string& port, bool inport) {
  for (const auto& p : d.ports)
    if (p.name() == port && p.inport() == inport) return &p;
  return nullptr;
}

std::string port_list(const ModuleDecl& d, bool inport) {
  std::string s;
  for (const auto& p : d.ports)
    if (p.inport() == inport) s += (s.empty() ? "" : ", ") + p.name();
  return s.empty() ? "none" : s;
}

void register_module(node_actor* self, const std::string& name) {
  auto& st = self->state;
  auto it = st.modules.find(name);
  if (it == st.modules.end() || !st.locator) return;
  auto shell = it->second.shell;
  if (!shell) return;
  self->request(shell, std::chrono::seconds(10), info_atom::value)
      .then(
          [=](const std::string& info) {
            if (self->state.locator) self->send(self->state.locator, register_atom::value, info, shell);
          },
          [](const caf::error&) {});
}

void attach_locator(node_actor* self, caf::actor loc) {
  auto& st = self->state;
  st.locator = std::move(loc);
  self->monitor(st.locator);
  for (auto& [name, e] : st.modules) register_module(self, name);
}

void spawn_own_locator(node_actor* self) { attach_locator(self, self->spawn(locator_fun)); }

// The placement rule of kinds that share a node-local device (ModuleKind::needs): "" when
// `spec` may run here — the service is there, or a module that provides it runs here or
// is among `coming` (a restore's modules) — else the error line.
std::string missing_service(const NodeState& st, const msg::ModuleSpec& spec, const std::vector<msg::ModuleSpec>& coming) {
  const auto& kind = st.ctx->kinds->get(spec.kind());
  std::string svc;
  try {
    svc = kind.needs ? kind.needs(spec) : std::string{};
  } catch (const std::exception& e) {
    return e.what();
  }
  if (svc.empty() || st.ctx->services->has(svc)) return {};
  auto provides = [&](const msg::ModuleSpec& m) {
    return st.ctx->kinds->has(m.kind()) && st.ctx->kinds->get(m.kind()).provides == svc;
  };
  for (const auto& [n, e] : st.modules)
    if (provides(e.spec)) return {};
  for (const auto& m : coming)
    if (provides(m)) return {};
  std::string who;
  for (const auto& k : st.ctx->kinds->names())
    if (st.ctx->kinds->get(k).provides == svc) who += (who.empty() ? "" : " or ") + k;
  return spec.name() + " (" + spec.kind() + ") must run on the node of " + (who.empty() ? "the module" : who) +
         ": it uses the node-local service '" + svc + "' that module provides, and node " + st.ctx->node_name +
         " has none (place it with the rack's placements beside " + (who.empty() ? "it" : who) + ")";
}

// Validates and spawns one module; returns "" or an error line.
std::string do_spawn(node_actor* self, msg::ModuleSpec spec, const std::string& params, std::uint32_t restarts) {
  auto& st = self->state;
  if (spec.name().empty()) return "a module needs a name";
  if (st.modules.count(spec.name())) return "a module named '" + spec.name() + "' already exists";
  if (!st.ctx->kinds->has(spec.kind())) {
    std::string known;
    for (auto& k : st.ctx->kinds->names()) known += (known.empty() ? "" : ", ") + k;
    return "unknown module kind '" + spec.kind() + "' (known: " + known + ")";
  }
  if (const auto missing = missing_service(st, spec, {}); !missing.empty()) return missing;
  ModuleDecl decl;
  try {
    decl = st.ctx->kinds->get(spec.kind()).declare(spec);
    for (const auto& p : decl.ports)
      if (p.inport()) {
        ParamMap ap(p.arbitrator_params().begin(), p.arbitrator_params().end());
        make_arbitrator(p.arbitrator(), ap);
      }
  } catch (const std::exception& e) {
    return e.what();
  }
  if (spec.node().empty()) spec.set_node(st.ctx->node_name);
  if (spec.start_time() == 0) spec.set_start_time(st.ctx->robot_time(self->clock().now()));
  auto cell = std::make_shared<ParamCell>(params, restarts);
  auto shell = spawn_shell(self, st.ctx, spec, cell);
  self->monitor(shell);
  const auto sub = subsystem_of(spec.kind());
  st.modules[spec.name()] = ModuleEntry{shell, spec, std::move(decl), cell, sub};
  // Hand the shell to its subsystem supervisor, which restarts it if it crashes or is
  // killed; a supervisor still starting (just after the node) adopts it itself.
  if (auto sup = st.shared->place(spec.name(), SupShared::Module{spec, cell, sub, {}}, shell)) {
    const auto name = spec.name();
    self->request(sup, std::chrono::seconds(10), supervision::start_child_atom::value,
                  module_child(st.ctx, self->address(), spec, cell, shell))
        .then([](const std::string&, const caf::actor&) {},
              [=](const caf::error& e) {
                std::fprintf(stderr, "cog node: %s is not supervised: %s\n", name.c_str(),
                             supervision::error_text(e).c_str());
              });
  }
  register_module(self, spec.name());
  return {};
}

// The type check of a connection: "" or an error line naming both types.
std::string check_connection(const NodeState& st, const msg::Connection& c) {
  auto s = st.modules.find(c.src_module());
  if (s == st.modules.end()) return "unknown module '" + c.src_module() + "'";
  auto d = st.modules.find(c.dst_module());
  if (d == st.modules.end()) return "unknown module '" + c.dst_module() + "'";
  const auto* out = find_decl(s->second.decl, c.src_port(), false);
  if (!out)
    return c.src_module() + " has no outport '" + c.src_port() + "' (outports: " + port_list(s->second.decl, false) + ")";
  const auto* in = find_decl(d->second.decl, c.dst_port(), true);
  if (!in)
    return c.dst_module() + " has no inport '" + c.dst_port() + "' (inports: " + port_list(d->second.decl, true) + ")";
  if (!types_compatible(out->type(), in->type()))
    return "type mismatch: " + c.src_module() + ":" + c.src_port() + " is " + describe_type(out->type()) + " but " +
           c.dst_module() + ":" + c.dst_port() + " is " + describe_type(in->type());
  return {};
}

// Makes one connection; done("") on success, done(error line) otherwise.
using Done = std::function<void(const std::string&)>;

void do_connect(node_actor* self, const msg::Connection& c, Done done) {
  auto& st = self->state;
  if (st.opts.rack && (!st.modules.count(c.src_module()) || !st.modules.count(c.dst_module()))) {
    const bool src_here = st.modules.count(c.src_module()) != 0;
    const auto far = place(*st.opts.rack, src_here ? c.dst_module() : c.src_module());
    auto peer = st.peers.find(far);
    if (far == st.ctx->node_name || peer == st.peers.end()) {
      done(far == st.ctx->node_name ? "unknown module '" + (src_here ? c.dst_module() : c.src_module()) + "'"
                                    : "node " + far + " is not reachable");
      return;
    }
    if (!src_here) {  // the source's node makes the connection
      msg::ControlRequest fwd;
      fwd.set_op(msg::ControlRequest::CONNECT);
      *fwd.mutable_connection() = c;
      self->request(peer->second, std::chrono::seconds(10), control_atom::value, fwd.SerializeAsString())
          .then(
              [=](const std::string& bytes) {
                msg::ControlReply r;
                r.ParseFromString(bytes);
                done(r.ok() ? std::string{} : r.error());
              },
              [=](const caf::error& e) { done("node " + far + ": " + err_text(e)); });
      return;
    }
    const auto& e = st.modules[c.src_module()];
    const auto* out = find_decl(e.decl, c.src_port(), false);
    if (!out) {
      done(c.src_module() + " has no outport '" + c.src_port() + "' (outports: " + port_list(e.decl, false) + ")");
      return;
    }
    auto src = e.shell;
    if (!src) {
      done(c.src_module() + "'s shell is being restarted");
      return;
    }
    const auto bytes = c.SerializeAsString();
    self->request(peer->second, std::chrono::seconds(10), rconnect_atom::value, bytes, out->type().SerializeAsString())
        .then(
            [=](std::uint32_t dst_port, caf::actor dst) {
              self->request(src, std::chrono::seconds(10), add_out_atom::value, bytes, dst, dst_port)
                  .then(
                      [=]() {
                        note_conn(self->state, c);
                        note_remote(self->state, c.dst_module());
                        register_module(self, c.src_module());
                        done({});
                      },
                      [=](const caf::error& err) { done(err_text(err)); });
            },
            [=](const caf::error& err) { done(err_text(err)); });
    return;
  }
  const auto problem = check_connection(st, c);
  if (!problem.empty()) {
    done(problem);
    return;
  }
  auto src = st.modules[c.src_module()].shell;
  auto dst = st.modules[c.dst_module()].shell;
  if (!src || !dst) {
    done((src ? c.dst_module() : c.src_module()) + "'s shell is being restarted");
    return;
  }
  const auto bytes = c.SerializeAsString();
  self->request(dst, std::chrono::seconds(10), add_in_atom::value, bytes)
      .then(
          [=](std::uint32_t dst_port) {
            self->request(src, std::chrono::seconds(10), add_out_atom::value, bytes, dst, dst_port)
                .then(
                    [=]() {
                      note_conn(self->state, c);
                      register_module(self, c.src_module());
                      register_module(self, c.dst_module());
                      done({});
                    },
                    [=](const caf::error& e) {
                      self->send(dst, del_in_atom::value, bytes);
                      done(err_text(e));
                    });
          },
          [=](const caf::error& e) { done(err_text(e)); });
}

void do_connect(node_actor* self, const msg::Connection& c, caf::response_promise rp) {
  do_connect(self, c, Done([=](const std::string& err) mutable {
               rp.deliver(err.empty() ? reply_ok("connected " + describe(c)) : reply_error(err));
             }));
}

void do_disconnect(node_actor* self, const msg::Connection& c, caf::response_promise rp) {
  auto& st = self->state;
  auto s = st.modules.find(c.src_module());
  auto d = st.modules.find(c.dst_module());
  if (s == st.modules.end() || d == st.modules.end()) {
    rp.deliver(reply_error("no such connection: " + describe(c)));
    return;
  }
  auto src = s->second.shell, dst = d->second.shell;
  if (!src || !dst) {
    rp.deliver(reply_error((src ? c.dst_module() : c.src_module()) + "'s shell is being restarted"));
    return;
  }
  const auto bytes = c.SerializeAsString();
  self->request(src, std::chrono::seconds(10), del_out_atom::value, bytes)
      .then(
          [=]() mutable {
            self->request(dst, std::chrono::seconds(10), del_in_atom::value, bytes)
                .then(
                    [=]() mutable {
                      forget_conn(self->state, c);
                      register_module(self, c.src_module());
                      register_module(self, c.dst_module());
                      rp.deliver(reply_ok("disconnected " + describe(c)));
                    },
                    [=](const caf::error& e) mutable { rp.deliver(reply_error(err_text(e))); });
          },
          [=](const caf::error& e) mutable { rp.deliver(reply_error(err_text(e))); });
}

void do_ls(node_actor* self, caf::response_promise rp) {
  auto& st = self->state;
  struct Gather {
    msg::ControlReply reply;
    size_t pending = 0;
  };
  auto g = std::make_shared<Gather>();
  g->reply.set_ok(true);
  g->pending = st.modules.size();
  if (g->pending == 0) {
    for (const auto& [n, m] : st.remote) *g->reply.add_modules() = m;
    rp.deliver(g->reply.SerializeAsString());
    return;
  }
  auto finish = [=]() mutable {
    if (--g->pending > 0) return;
    auto* mods = g->reply.mutable_modules();
    for (const auto& [n, m] : self->state.remote) *mods->Add() = m;
    std::sort(mods->begin(), mods->end(),
              [](const msg::ModuleInfo& a, const msg::ModuleInfo& b) { return a.spec().name() < b.spec().name(); });
    rp.deliver(g->reply.SerializeAsString());
  };
  for (auto& [name, e] : st.modules) {
    auto spec = e.spec;
    if (!e.shell) {
      auto* m = g->reply.add_modules();
      *m->mutable_spec() = spec;
      m->set_state("restarting");
      finish();
      continue;
    }
    self->request(e.shell, std::chrono::seconds(10), info_atom::value)
        .then(
            [=](const std::string& bytes) mutable {
              g->reply.add_modules()->ParseFromString(bytes);
              finish();
            },
            [=](const caf::error& err) mutable {
              auto* m = g->reply.add_modules();
              *m->mutable_spec() = spec;
              m->set_state("unreachable");
              finish();
            });
  }
}


// FIND: the modules whose names start with req.module(), from the node's own table (no
// shell is asked, so it is cheap enough for pamet's modules to poll): spec, restarts,
// connections and, with_params, parameter memory. On a rack node (unless local_only) the peers are asked
// too and the answers merged by name; a peer that does not answer is named in `text`.
void do_find(node_actor* self, const msg::ControlRequest& req, caf::response_promise rp) {
  auto& st = self->state;
  auto reply = std::make_shared<msg::ControlReply>();
  reply->set_ok(true);
  const auto& prefix = req.module();
  for (auto it = st.modules.lower_bound(prefix); it != st.modules.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it) {
    auto* m = reply->add_modules();
    *m->mutable_spec() = it->second.spec;
    m->set_state(it->second.shell ? "running" : "restarting");
    m->set_restarts(it->second.cell->restarts());
    const auto params = it->second.cell->params();
    m->set_param_bytes(params.size());
    if (req.with_params()) m->set_param_memory(params);
    for (const auto& c : st.conns)
      if (c.src_module() == it->first || c.dst_module() == it->first) *m->add_connections() = c;
  }
  if (!st.opts.rack || req.local_only() || st.peers.empty()) {
    rp.deliver(reply->SerializeAsString());
    return;
  }
  auto fwd = req;
  fwd.set_local_only(true);
  const auto bytes = fwd.SerializeAsString();
  auto left = std::make_shared<std::size_t>(st.peers.size());
  auto finish = [=]() mutable {
    if (--*left > 0) return;
    auto* mods = reply->mutable_modules();
    std::sort(mods->begin(), mods->end(),
              [](const msg::ModuleInfo& a, const msg::ModuleInfo& b) { return a.spec().name() < b.spec().name(); });
    rp.deliver(reply->SerializeAsString());
  };
  for (const auto& [name, peer] : st.peers) {
    const auto pname = name;
    self->request(peer, std::chrono::seconds(10), control_atom::value, bytes)
        .then(
            [=](const std::string& b) mutable {
              msg::ControlReply r;
              if (r.ParseFromString(b) && r.ok())
                for (auto& m : *r.mutable_modules()) *reply->add_modules() = std::move(m);
              else
                reply->set_text(reply->text() + "node " + pname + " did not answer; ");
              finish();
            },
            [=](const caf::error&) mutable {
              reply->set_text(reply->text() + "node " + pname + " did not answer; ");
              finish();
            });
  }
}

// A request for a module that a placement of the rack puts on another node goes to that
// node (pamet on n3 spawning its actor, a tool asking any node). A module no placement
// names stays where it was asked for. Returns false when it is this node's.
bool forward_to_placement(node_actor* self, const msg::ControlRequest& req, const std::string& module,
                          caf::response_promise& rp) {
  auto& st = self->state;
  if (!st.opts.rack || st.modules.count(module) || module.empty()) return false;
  const auto where = placement(*st.opts.rack, module);
  if (where.empty() || where == st.ctx->node_name) return false;
  auto peer = st.peers.find(where);
  if (peer == st.peers.end()) {
    rp.deliver(reply_error(module + " belongs on node " + where + " (the rack's placements), which is not reachable"));
    return true;
  }
  self->request(peer->second, std::chrono::seconds(30), control_atom::value, req.SerializeAsString())
      .then([=](const std::string& bytes) mutable { rp.deliver(bytes); },
            [=](const caf::error& e) mutable { rp.deliver(reply_error("node " + where + ": " + err_text(e))); });
  return true;
}

// ----------------------------------------------------------- checkpoints ----

std::string db_of(const NodeState& st, const msg::ControlRequest& req) {
  return req.db().empty() ? st.opts.db_dir : req.db();
}

std::string names_line(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Gathers one record per shell and commits them as one checkpoint into db; done(reply bytes).
void do_dump(node_actor* self, const std::string& db, const std::string& note,
             std::function<void(std::string)> done) {
  auto& st = self->state;
  if (st.dumping) return done(reply_error("a checkpoint is already being taken"));
  struct Gather {
    std::shared_ptr<persistence::CheckpointStore> store;
    std::unique_ptr<persistence::CheckpointBuilder> builder;
    std::size_t pending = 0;
    std::string error;
  };
  auto g = std::make_shared<Gather>();
  try {
    persistence::OpenOptions oo;
    oo.verify_all = false;  // seals are verified when a checkpoint is loaded
    g->store = std::make_shared<persistence::CheckpointStore>(persistence::CheckpointStore::open(db, oo));
  } catch (const std::exception& e) {
    return done(reply_error(std::string("cannot take a checkpoint: ") + e.what()));
  }
  const double now = st.ctx->robot_time(self->clock().now());
  // The robot's age: the last parameter memory of this node's `age` module (one double,
  // days; see actors/generic_kinds.cpp), 0 when it runs elsewhere or not at all.
  double age_days = 0;
  for (const auto& [name, e] : st.modules)
    if (e.spec.kind() == "age" && e.cell) {
      const auto bytes = e.cell->params();
      double v = 0;
      if (bytes.size() == sizeof v) std::memcpy(&v, bytes.data(), sizeof v);
      if (std::isfinite(v) && v > 0) age_days = v;
    }
  const auto wall_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                           .count();
  g->builder = std::make_unique<persistence::CheckpointBuilder>(now, wall_ms, age_days, note);
  std::vector<std::string> names;
  for (auto& [name, e] : st.modules) names.push_back(name);
  g->builder->expect(names);
  g->pending = names.size();
  st.dumping = true;
  auto finish = [=]() {
    self->state.dumping = false;
    if (!g->error.empty()) return done(reply_error("checkpoint not taken: " + g->error));
    try {
      const auto id = g->store->commit(*g->builder);
      g->store.reset();
      msg::ControlReply r;
      r.set_ok(true);
      r.set_checkpoint_id(id);
      r.set_text("checkpoint " + std::to_string(id) + ": " + std::to_string(g->builder->module_count()) +
                 " modules in " + db);
      done(r.SerializeAsString());
    } catch (const std::exception& e) {
      done(reply_error(std::string("checkpoint not taken: ") + e.what()));
    }
  };
  if (g->pending == 0) return finish();
  for (auto& [name, e] : st.modules) {
    const std::string n = name;
    if (!e.shell) {  // being restarted: what the node knows is what the shell will start with
      msg::ModuleRecord rec;
      *rec.mutable_spec() = e.spec;
      for (const auto& c : st.conns)
        if (c.src_module() == n) *rec.add_connections() = c;
      rec.set_param_memory(e.cell->params());
      rec.set_restarts(e.cell->restarts());
      try {
        g->builder->add_module(rec);
      } catch (const std::exception& ex) {
        if (g->error.empty()) g->error = ex.what();
      }
      if (--g->pending == 0) finish();
      continue;
    }
    auto shell = e.shell;
    auto add = [=](msg::ModuleRecord rec) {
      try {
        g->builder->add_module(rec);
      } catch (const std::exception& ex) {
        if (g->error.empty()) g->error = ex.what();
      }
      if (--g->pending == 0) finish();
    };
    self->request(shell, std::chrono::seconds(10), record_atom::value)
        .then(
            [=](const std::string& bytes) {
              msg::ModuleRecord rec;
              if (!rec.ParseFromString(bytes)) {
                if (g->error.empty()) g->error = "malformed record from " + n;
                if (--g->pending == 0) finish();
                return;
              }
              // Its state (suspended or not) from the shell's info.
              self->request(shell, std::chrono::seconds(10), info_atom::value)
                  .then(
                      [=](const std::string& info) mutable {
                        msg::ModuleInfo mi;
                        if (mi.ParseFromString(info)) rec.set_suspended(mi.state() == "suspended");
                        add(rec);
                      },
                      [=](const caf::error&) { add(rec); });
            },
            [=](const caf::error& err) {
              if (g->error.empty()) g->error = n + " did not report (" + err_text(err) + ")";
              if (--g->pending == 0) finish();
            });
  }
}

// Everything a restore would do wrong, as one line ("" when it can go ahead).
std::string check_restore(const NodeState& st, const persistence::Checkpoint& cp,
                          std::map<std::string, ModuleDecl>& decls) {
  try {
    persistence::require_restorable(
        cp, [&](const std::string& k) { return st.ctx->kinds->has(k); },
        [&](const std::string& n) { return st.modules.count(n) != 0 || elsewhere(st, n); });
  } catch (const std::exception& e) {
    return e.what();
  }
  std::vector<std::string> clash;
  for (const auto& r : cp.modules)
    if (st.modules.count(r.spec().name())) clash.push_back(r.spec().name());
  if (!clash.empty()) return "modules already running here: " + names_line(clash);
  std::vector<msg::ModuleSpec> coming;
  for (const auto& r : cp.modules) coming.push_back(r.spec());
  for (const auto& r : cp.modules)
    if (const auto missing = missing_service(st, r.spec(), coming); !missing.empty()) return missing;
  for (const auto& r : cp.modules) {
    try {
      decls[r.spec().name()] = st.ctx->kinds->get(r.spec().kind()).declare(r.spec());
    } catch (const std::exception& e) {
      return r.spec().name() + ": " + e.what();
    }
  }
  auto decl_of = [&](const std::string& n) -> const ModuleDecl* {
    auto d = decls.find(n);
    if (d != decls.end()) return &d->second;
    auto m = st.modules.find(n);
    return m == st.modules.end() ? nullptr : &m->second.decl;
  };
  for (const auto& r : cp.modules)
    for (const auto& c : r.connections()) {
      const auto* sd = decl_of(c.src_module());
      const auto* dd = decl_of(c.dst_module());
      if (!dd && elsewhere(st, c.dst_module())) continue;  // checked by the far node when connecting
      const auto* out = sd ? find_decl(*sd, c.src_port(), false) : nullptr;
      const auto* in = dd ? find_decl(*dd, c.dst_port(), true) : nullptr;
      if (!out || !in) return "checkpoint connection " + describe(c) + " names a port that does not exist";
      if (!types_compatible(out->type(), in->type()))
        return "checkpoint connection " + describe(c) + ": " + describe_type(out->type()) + " does not fit " +
               describe_type(in->type());
    }
  return {};
}

void do_restore(node_actor* self, const msg::ControlRequest& req, caf::response_promise rp) {
  auto& st = self->state;
  const auto db = db_of(st, req);
  persistence::Checkpoint cp;
  try {
    persistence::OpenOptions oo;
    oo.create_if_missing = false;
    oo.read_only = true;
    auto store = persistence::CheckpointStore::open(db, oo);
    cp = req.checkpoint_id() ? store.load(req.checkpoint_id()) : store.load_latest();
  } catch (const std::exception& e) {
    rp.deliver(reply_error("cannot restore from " + db + ": " + e.what()));
    return;
  }
  std::map<std::string, ModuleDecl> decls;
  const auto problem = check_restore(st, cp, decls);
  if (!problem.empty()) {
    rp.deliver(reply_error("restore refused, nothing spawned: " + problem));
    return;
  }
  // The robot's time goes on from the checkpoint's (before anything restored starts).
  st.ctx->continue_robot_time(cp.meta.robot_time_s(), self->clock().now());
  std::vector<msg::Connection> conns;
  // Modules that provide a node service first (sim/world before the glue that uses it).
  auto order = cp.modules;
  std::stable_partition(order.begin(), order.end(),
                        [&](const msg::ModuleRecord& r) { return !st.ctx->kinds->get(r.spec().kind()).provides.empty(); });
  for (const auto& r : order) {
    auto spec = r.spec();
    spec.set_node(st.ctx->node_name);
    const auto err = do_spawn(self, spec, r.param_memory(), r.restarts());
    COG_CHECK(err.empty(), "restore: validated module failed to spawn: " << err);
    if (r.suspended()) self->send(st.modules[spec.name()].shell, suspend_atom::value);
    for (const auto& c : r.connections()) conns.push_back(c);
  }
  struct Pending {
    std::size_t left;
    std::vector<std::string> errors;
  };
  auto p = std::make_shared<Pending>(Pending{conns.size(), {}});
  const std::string done_text = "restored checkpoint " + std::to_string(cp.meta.id()) + ": " +
                                std::to_string(cp.modules.size()) + " modules, " + std::to_string(conns.size()) +
                                " connections";
  if (conns.empty()) {
    rp.deliver(reply_ok(done_text));
    return;
  }
  for (const auto& c : conns) {
    if (elsewhere(st, c.dst_module()) && !st.peers.count(place(*st.opts.rack, c.dst_module()))) {
      st.pending.push_back(c);  // made when that node is reached (try_peer)
      if (--p->left == 0) rp.deliver(reply_ok(done_text));
      continue;
    }
    do_connect(self, c, Done([=](const std::string& err) mutable {
                 if (!err.empty()) p->errors.push_back(describe(c) + ": " + err);
                 if (--p->left > 0) return;
                 if (p->errors.empty())
                   rp.deliver(reply_ok(done_text));
                 else
                   rp.deliver(reply_error("restored modules but not every connection: " + names_line(p->errors)));
               }));
  }
}

void schedule_checkpoint(node_actor* self) {
  const double s = self->state.opts.checkpoint_every_min * 60.0;
  if (s <= 0) return;
  self->delayed_send(self, self->state.ctx->clock_duration(s), ckpt_atom::value);
}

// ------------------------------------------------------- supervision ----

void kill_shell(node_actor* self, const std::string& module, caf::response_promise rp) {
  auto it = self->state.modules.find(module);
  if (it == self->state.modules.end()) {
    rp.deliver(reply_error("unknown module '" + module + "'"));
    return;
  }
  if (!it->second.shell) {
    rp.deliver(reply_error(module + "'s shell is being restarted"));
    return;
  }
  if (!self->state.tree || self->state.pending_kill.count(module)) {
    rp.deliver(reply_error(self->state.tree ? module + "'s shell is being killed already"
                                            : "this node has no supervision tree to restart " + module));
    return;
  }
  // Answered when the supervisor's new shell is back with its connections (adopt_shell).
  self->state.pending_kill.emplace(module, rp);
  self->send_exit(it->second.shell, caf::exit_reason::kill);
}

void do_tree(node_actor* self, caf::response_promise rp) {
  if (!self->state.tree) {
    rp.deliver(reply_error("this node has no supervision tree"));
    return;
  }
  self->request(self->state.tree, std::chrono::seconds(10), supervision::tree_atom::value)
      .then([=](const supervision::TreeNode& t) mutable { rp.deliver(reply_ok(supervision::render_tree(t))); },
            [=](const caf::error& e) mutable { rp.deliver(reply_error("no tree: " + err_text(e))); });
}

// A supervisor started a new shell for `name`: adopt it and re-make its connections
// (the other ends drop their half of the old connection first; the node sends both in
// order, so the removal reaches each shell before the new half).
void adopt_shell(node_actor* self, const std::string& name, caf::actor shell) {
  auto& st = self->state;
  auto it = st.modules.find(name);
  if (it == st.modules.end()) return;  // left sok space meanwhile
  it->second.shell = shell;
  self->monitor(shell);
  register_module(self, name);
  std::vector<msg::Connection> mine;
  for (const auto& c : st.conns)
    if (c.src_module() == name || c.dst_module() == name) mine.push_back(c);
  auto left = std::make_shared<std::size_t>(mine.size());
  auto answer = [=]() {
    auto p = self->state.pending_kill.find(name);
    if (p == self->state.pending_kill.end()) return;
    p->second.deliver(reply_ok("killed " + name + "'s shell; its supervisor restarted it with " +
                               std::to_string(mine.size()) + " connections"));
    self->state.pending_kill.erase(p);
  };
  if (mine.empty()) answer();
  for (const auto& c : mine) {
    const auto bytes = c.SerializeAsString();
    if (c.src_module() == name && c.dst_module() != name) {
      auto d = st.modules.find(c.dst_module());
      if (d != st.modules.end() && d->second.shell) self->send(d->second.shell, del_in_atom::value, bytes);
    } else if (c.dst_module() == name && c.src_module() != name) {
      auto s = st.modules.find(c.src_module());
      if (s != st.modules.end() && s->second.shell) self->send(s->second.shell, del_out_atom::value, bytes);
      auto peer = s == st.modules.end() && st.opts.rack ? st.peers.find(place(*st.opts.rack, c.src_module()))
                                                          : st.peers.end();
      if (peer != st.peers.end()) {  // the source is on another node: it re-routes to the new shell
        self->request(peer->second, std::chrono::seconds(10), remake_atom::value, bytes)
            .then([=](const std::string&) {
                    if (--*left == 0) answer();
                  },
                  [=](const caf::error&) {
                    if (--*left == 0) answer();
                  });
        continue;
      }
    }
    do_connect(self, c, Done([=](const std::string& err) {
                 // A far end that is itself restarting re-makes this connection when it returns.
                 (void)err;
                 if (--*left == 0) answer();
               }));
  }
}

// A module left sok space: forget it everywhere, including its supervisor's spec.
void forget_module(node_actor* self, const std::string name) {  // a copy: callers pass keys of st.modules, erased here
  auto& st = self->state;
  auto it = st.modules.find(name);
  if (it == st.modules.end()) return;
  const auto sub = it->second.subsystem;
  if (st.locator) self->send(st.locator, unreg_atom::value, name);
  st.modules.erase(it);
  // The other ends forget their half too (else a checkpoint lists a connection to a module
  // that is gone, and RESTORE refuses it).
  for (const auto& c : st.conns) {
    const auto other = st.modules.find(c.src_module() == name ? c.dst_module() : c.src_module());
    if ((c.src_module() == name) == (c.dst_module() == name) || other == st.modules.end() || !other->second.shell) continue;
    if (c.src_module() == name) self->send(other->second.shell, del_in_atom::value, c.SerializeAsString());
    else self->send(other->second.shell, del_out_atom::value, c.SerializeAsString());
  }
  st.conns.erase(std::remove_if(st.conns.begin(), st.conns.end(),
                                [&](auto& c) { return c.src_module() == name || c.dst_module() == name; }),
                 st.conns.end());
  {
    std::lock_guard<std::mutex> g(st.shared->m);
    st.shared->modules.erase(name);
  }
  if (auto sup = st.shared->subsystem(sub)) {
    self->request(sup, std::chrono::seconds(10), supervision::terminate_child_atom::value, name)
        .then(
            [=](caf::ok_atom) {
              self->request(sup, std::chrono::seconds(10), supervision::delete_child_atom::value, name)
                  .then([](caf::ok_atom) {}, [](const caf::error&) {});
            },
            [](const caf::error&) {});
  }
}

// Forwards a lifecycle command to one module's shell.
template <class... Ts>
void to_shell(node_actor* self, const std::string& module, caf::response_promise rp, std::string done, Ts... xs) {
  auto it = self->state.modules.find(module);
  if (it == self->state.modules.end()) {
    rp.deliver(reply_error("unknown module '" + module + "'"));
    return;
  }
  if (!it->second.shell) {
    rp.deliver(reply_error(module + "'s shell is being restarted"));
    return;
  }
  self->request(it->second.shell, std::chrono::seconds(10), xs...)
      .then([=]() mutable { rp.deliver(reply_ok(done)); },
            [=](const caf::error& e) mutable { rp.deliver(reply_error(err_text(e))); });
}

void quit_node(node_actor* self, const caf::error& reason) {
  // The tree stops every shell it supervises, in order; the node leaves once the tree is
  // down (its down message), so nothing of it outlives the node.
  if (self->state.tree) {
    if (self->state.quit_reason) return;  // already leaving
    self->state.quit_reason = reason ? reason : caf::error{caf::exit_reason::user_shutdown};
    self->send_exit(self->state.tree, self->state.quit_reason);
    if (self->state.locator && self->state.opts.own_locator) self->send_exit(self->state.locator, reason);
    return;
  }
  for (auto& [name, e] : self->state.modules)
    if (e.shell) self->send_exit(e.shell, reason);
  if (self->state.locator && self->state.opts.own_locator) self->send_exit(self->state.locator, reason);
  self->quit(reason);
}

// ---------------------------------------------------------------- racks ----

void peer_up(node_actor* self, const std::string& name, caf::actor a) {
  auto& st = self->state;
  if (st.peers.count(name)) return;
  st.peers[name] = a;
  self->monitor(a);
  for (auto& [n, m] : st.remote)
    if (m.spec().node() == name && m.state() == "lost") m.set_state("remote");
  std::cout << "peer " << name << " connected" << std::endl;
  // Connections into the peer: restored ones waiting for it, and those it lost
  // when it went down (drop the stale route to its old shell first).
  std::vector<msg::Connection> redo;
  for (auto it = st.pending.begin(); it != st.pending.end();)
    if (place(*st.opts.rack, it->dst_module()) == name) {
      redo.push_back(*it);
      it = st.pending.erase(it);
    } else {
      ++it;
    }
  for (const auto& c : st.conns)
    if (st.modules.count(c.src_module()) && place(*st.opts.rack, c.dst_module()) == name) {
      if (auto src = st.modules[c.src_module()].shell) self->send(src, del_out_atom::value, c.SerializeAsString());
      redo.push_back(c);
    }
  for (const auto& c : redo)
    do_connect(self, c, Done([=](const std::string& err) {
                 if (!err.empty()) std::cerr << "cog node: " << describe(c) << ": " << err << std::endl;
               }));
  if (st.peers.size() >= peers_expected(st)) {
    for (auto& w : st.peer_waiters) w.deliver(reply_ok("all peers connected"));
    st.peer_waiters.clear();
  }
}

// One TCP connection per pair of nodes (two would race, and CAF drops one): the node
// whose name sorts first connects and introduces itself; the other waits to be called.
void try_peer(node_actor* self, const std::string& name) {
  auto& st = self->state;
  if (!st.opts.rack || st.peers.count(name) || !(st.ctx->node_name < name)) return;
  const auto& rn = rack_node(*st.opts.rack, name);
  auto mm = connector(self->home_system());  // TLS when the node has certificates
  self->request(mm, std::chrono::seconds(5), caf::connect_atom::value, rn.host(), static_cast<std::uint16_t>(rn.port()))
      .then(
          [=](const caf::node_id&, caf::strong_actor_ptr& p, const std::set<std::string>&) {
            auto a = caf::actor_cast<caf::actor>(p);
            if (!a) {
              self->delayed_send(self, std::chrono::seconds(1), peer_atom::value, name);
              return;
            }
            self->send(a, peer_atom::value, self->state.ctx->node_name, caf::actor_cast<caf::actor>(self));
            peer_up(self, name, a);
          },
          [=](const caf::error&) { self->delayed_send(self, std::chrono::seconds(1), peer_atom::value, name); });
}

// A peer node went away: its modules are lost here; keep trying to reach it again.
bool peer_down(node_actor* self, const caf::actor_addr& who) {
  auto& st = self->state;
  for (auto it = st.peers.begin(); it != st.peers.end(); ++it)
    if (it->second.address() == who) {
      const auto name = it->first;
      st.peers.erase(it);
      for (auto& [n, m] : st.remote)
        if (m.spec().node() == name) m.set_state("lost");
      std::cout << "peer " << name << " lost" << std::endl;
      self->delayed_send(self, std::chrono::seconds(1), peer_atom::value, name);
      return true;
    }
  return false;
}

void handle_control(node_actor* self, const msg::ControlRequest& req, caf::response_promise rp) {
  using Op = msg::ControlRequest;
  auto& st = self->state;
  switch (req.op()) {
    case Op::LS:
      return do_ls(self, rp);
    case Op::FIND:
      return do_find(self, req, rp);
    case Op::SPAWN: {
      const auto& name = req.spec().name();
      if (st.opts.rack && !req.spec().node().empty() && !placement(*st.opts.rack, name).empty() &&
          req.spec().node() != placement(*st.opts.rack, name)) {
        rp.deliver(reply_error("the rack places " + name + " on node " + placement(*st.opts.rack, name) + ", not " +
                               req.spec().node()));
        return;
      }
      if (forward_to_placement(self, req, name, rp)) return;
      const auto err = do_spawn(self, req.spec(), {}, 0);
      rp.deliver(err.empty() ? reply_ok("spawned " + name) : reply_error(err));
      return;
    }
    case Op::CONNECT:
      return do_connect(self, req.connection(), rp);
    case Op::DISCONNECT:
      return do_disconnect(self, req.connection(), rp);
    case Op::KILL:
      if (forward_to_placement(self, req, req.module(), rp)) return;
      if (req.shell()) return kill_shell(self, req.module(), rp);
      if (req.hold() && !(req.hold_for_s() >= 0 && req.hold_for_s() <= kMaxDelayS)) {  // NaN fails too
        rp.deliver(reply_error("a hold's length must be 0 (until resumed) to " + std::to_string(kMaxDelayS) +
                               " s, not " + std::to_string(req.hold_for_s())));
        return;
      }
      return to_shell(self, req.module(), rp, "killed " + req.module() + "'s body", kill_atom::value, req.hold(),
                      req.hold_for_s());
    case Op::SUSPEND:
      if (forward_to_placement(self, req, req.module(), rp)) return;
      return to_shell(self, req.module(), rp, "suspended " + req.module(), suspend_atom::value);
    case Op::RESUME:
      if (forward_to_placement(self, req, req.module(), rp)) return;
      return to_shell(self, req.module(), rp, "resumed " + req.module(), resume_atom::value);
    case Op::EXIT:
      if (forward_to_placement(self, req, req.module(), rp)) return;
      return to_shell(self, req.module(), rp, req.module() + " exited", exit_atom::value);
    case Op::TREE:
      return do_tree(self, rp);
    case Op::DUMP:
      return do_dump(self, db_of(st, req), "dump", [=](std::string r) mutable { rp.deliver(r); });
    case Op::RESTORE:
      return do_restore(self, req, rp);
    case Op::SHUTDOWN:
      rp.deliver(reply_ok("node shutting down"));
      quit_node(self, caf::exit_reason::user_shutdown);
      return;
    default:
      rp.deliver(reply_error("operation not supported by this node: " + Op::Op_Name(req.op())));
  }
}

caf::behavior node_fun(node_actor* self, NodeContextPtr ctx, NodeOptions opts) {
  ctx->node = self->address();  // before any shell: bodies send their control requests here
  self->state.ctx = std::move(ctx);
  self->state.opts = opts;
  self->set_down_handler([=](caf::down_msg& dm) {
    auto& st = self->state;
    if (peer_down(self, dm.source)) return;
    if (st.tree && dm.source == st.tree.address() && st.quit_reason) {
      st.tree = caf::actor{};
      self->quit(st.quit_reason);
      return;
    }
    if (st.tree && dm.source == st.tree.address()) {
      std::fprintf(stderr, "cog node: the supervision tree gave up (%s); modules are no longer restarted\n",
                   caf::to_string(dm.reason).c_str());
      st.tree = caf::actor{};
      for (auto& [name, rp] : st.pending_kill)
        rp.deliver(reply_error(name + "'s shell was killed and its supervisors gave up restarting it"));
      st.pending_kill.clear();
      return;
    }
    if (st.locator && dm.source == st.locator.address()) {
      st.locator = caf::actor{};  // modules run on; register again when it returns
      if (st.opts.own_locator)
        self->delayed_send(self,
                           std::chrono::duration_cast<caf::actor_clock::duration_type>(
                               std::chrono::duration<double>(st.opts.locator_restart_s)),
                           locator_atom::value);
      return;
    }
    for (auto it = st.modules.begin(); it != st.modules.end(); ++it)
      if (it->second.shell && it->second.shell.address() == dm.source) {
        if (dm.reason == caf::exit_reason::normal || !st.tree) {
          forget_module(self, it->first);  // `sok exit`: the module leaves sok space
        } else {
          it->second.shell = caf::actor{};  // its supervisor restarts it (shell_up)
        }
        return;
      }
  });
  // Shells answer the node's fire-and-forget clean-ups (del_in/del_out of a half that
  // is gone already) with an error message; the node must not quit on those.
  self->set_error_handler([](caf::scheduled_actor*, caf::error&) {});
  if (opts.own_locator) spawn_own_locator(self);
  self->state.tree = spawn_node_tree(self, self->state.ctx, self->state.shared);
  self->monitor(self->state.tree);
  schedule_checkpoint(self);
  if (opts.restore_on_start) {
    msg::ControlRequest r;
    r.set_op(msg::ControlRequest::RESTORE);
    self->request(caf::actor_cast<caf::actor>(self), caf::infinite, control_atom::value, r.SerializeAsString()).then([](const std::string& bytes) {
      msg::ControlReply rep;
      rep.ParseFromString(bytes);
      if (rep.ok())
        std::cout << rep.text() << std::endl;
      else
        std::cerr << "cog node: " << rep.error() << std::endl;
    });
  }
  if (opts.rack)
    for (const auto& n : opts.rack->nodes())
      if (n.name() != self->state.ctx->node_name) self->send(self, peer_atom::value, n.name());
  // Modules and the locator leave with the node.
  self->set_exit_handler([=](caf::exit_msg& em) { quit_node(self, em.reason); });
  return {
      [=](control_atom, const std::string& bytes) -> caf::result<std::string> {
        msg::ControlRequest req;
        if (!req.ParseFromString(bytes)) return reply_error("malformed control request");
        auto rp = self->make_response_promise();
        handle_control(self, req, rp);
        return caf::delegated<std::string>{};
      },
      [=](tap_atom, const std::string& module, const std::string& port, caf::actor who) -> caf::result<std::string> {
        auto it = self->state.modules.find(module);
        if (it == self->state.modules.end()) return reply_error("unknown module '" + module + "'");
        if (!it->second.shell) return reply_error(module + "'s shell is being restarted");
        auto rp = self->make_response_promise();
        self->request(it->second.shell, std::chrono::seconds(10), tap_atom::value, port, who)
            .then([=]() mutable { rp.deliver(reply_ok("tapped " + module + ":" + port)); },
                  [=](const caf::error& e) mutable { rp.deliver(reply_error(err_text(e))); });
        return caf::delegated<std::string>{};
      },
      [=](locator_atom) {
        if (!self->state.locator) spawn_own_locator(self);
      },
      [=](locator_atom, caf::actor loc) { attach_locator(self, std::move(loc)); },
      [=](locator_atom, query_atom) { return self->state.locator; },
      [=](peer_atom, const std::string& name) { try_peer(self, name); },
      [=](peer_atom, const std::string& name, caf::actor a) {
        if (self->state.opts.rack && rack_node(*self->state.opts.rack, name).name() == name) peer_up(self, name, a);
      },
      [=](peer_atom, query_atom) -> caf::result<std::string> {
        auto& st = self->state;
        if (st.peers.size() >= peers_expected(st)) return reply_ok("all peers connected");
        st.peer_waiters.push_back(self->make_response_promise());
        return caf::delegated<std::string>{};
      },
      [=](rconnect_atom, const std::string& cbytes, const std::string& type_bytes) -> caf::result<std::uint32_t, caf::actor> {
        auto& st = self->state;
        msg::Connection c;
        msg::PortType src_type;
        if (!c.ParseFromString(cbytes) || !src_type.ParseFromString(type_bytes))
          return caf::make_error(caf::sec::invalid_argument, "malformed remote connection");
        auto d = st.modules.find(c.dst_module());
        if (d == st.modules.end() || !d->second.shell)
          return caf::make_error(caf::sec::invalid_argument, "unknown module '" + c.dst_module() + "' on node " + st.ctx->node_name);
        const auto* in = find_decl(d->second.decl, c.dst_port(), true);
        if (!in)
          return caf::make_error(caf::sec::invalid_argument, c.dst_module() + " has no inport '" + c.dst_port() +
                                 "' (inports: " + port_list(d->second.decl, true) + ")");
        if (!types_compatible(src_type, in->type()))
          return caf::make_error(caf::sec::invalid_argument, "type mismatch: " + c.src_module() + ":" + c.src_port() +
                                 " is " + describe_type(src_type) + " but " + c.dst_module() + ":" + c.dst_port() +
                                 " is " + describe_type(in->type()));
        auto rp = self->make_response_promise<std::uint32_t, caf::actor>();
        auto dst = d->second.shell;
        self->send(dst, del_in_atom::value, cbytes);  // a returning source: forget its old half
        self->request(dst, std::chrono::seconds(10), add_in_atom::value, cbytes)
            .then(
                [=](std::uint32_t port) mutable {
                  note_conn(self->state, c);  // to re-make it if this shell is restarted
                  note_remote(self->state, c.src_module());
                  register_module(self, c.dst_module());
                  rp.deliver(port, dst);
                },
                [=](const caf::error& e) mutable { rp.deliver(e); });
        return rp;
      },
      [=](remake_atom, const std::string& cbytes) -> caf::result<std::string> {
        msg::Connection c;
        if (!c.ParseFromString(cbytes)) return reply_error("malformed connection");
        auto s = self->state.modules.find(c.src_module());
        if (s == self->state.modules.end() || !s->second.shell)
          return reply_error("unknown module '" + c.src_module() + "' on node " + self->state.ctx->node_name);
        self->send(s->second.shell, del_out_atom::value, cbytes);  // the route to the old shell
        auto rp = self->make_response_promise<std::string>();
        do_connect(self, c, Done([=](const std::string& err) mutable {
                     rp.deliver(err.empty() ? reply_ok("re-made " + describe(c)) : reply_error(err));
                   }));
        return rp;
      },
      [=](shell_up_atom, const std::string& name, caf::actor shell) { adopt_shell(self, name, std::move(shell)); },
      [=](ckpt_atom) {
        schedule_checkpoint(self);
        if (self->state.dumping || self->state.modules.empty()) return;
        do_dump(self, self->state.opts.db_dir, "periodic", [=](std::string r) {
          msg::ControlReply rep;
          rep.ParseFromString(r);
          if (!rep.ok()) std::fprintf(stderr, "cog node: periodic %s\n", rep.error().c_str());
        });
      },
  };
}

}  // namespace

caf::actor spawn_node(caf::actor_system& sys, NodeContextPtr ctx, NodeOptions opts) {
  return sys.spawn(node_fun, std::move(ctx), opts);
}

}  // namespace cog::actors
