// The node: checkpoints of sok space (dump, restore, the periodic schedule).
#include "actors/node_impl.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include "actors/atoms.hpp"
#include "actors/checkpointing.hpp"
#include "common/check.hpp"
#include "persistence/checkpoint_store.hpp"

namespace cog::actors::node_impl {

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
      if (db == self->state.opts.db_dir) note_taken(self->state, now);  // the periodic clock restarts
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
      // Only connections to modules that exist (here, or placed on another rack node). The
      // cause of such stale halves (a module exiting while a connection to it was being
      // made: pamet's modellers that give up at once) is closed in do_connect; this stays
      // as a net, since RESTORE refuses a checkpoint that holds one.
      auto& known = self->state;
      auto* conns = rec.mutable_connections();
      conns->erase(std::remove_if(conns->begin(), conns->end(),
                                  [&](const msg::Connection& c) {
                                    return !known.modules.count(c.dst_module()) && !elsewhere(known, c.dst_module());
                                  }),
                   conns->end());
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

std::string do_checkpoints(node_actor* self, const msg::ControlRequest& req) {
  const auto db = db_of(self->state, req);
  msg::ControlReply r;
  try {
    persistence::OpenOptions oo;
    oo.create_if_missing = false;
    oo.read_only = true;
    const auto store = persistence::CheckpointStore::open(db, oo);
    for (const auto& m : store.list()) *r.add_checkpoints() = m;
  } catch (const std::exception& e) {
    return reply_error("cannot list the checkpoints in " + db + ": " + e.what());
  }
  r.set_ok(true);
  r.set_text(std::to_string(r.checkpoints_size()) + " checkpoints in " + db);
  return r.SerializeAsString();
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
  const auto problem = check_restore(view_of(st), cp, decls);
  if (!problem.empty()) {
    rp.deliver(reply_error("restore refused, nothing spawned: " + problem));
    return;
  }
  // The robot's time goes on from the checkpoint's (before anything restored starts).
  st.ctx->continue_robot_time(cp.meta.robot_time_s(), self->clock().now());
  st.schedule.last_robot_time_s = st.ctx->robot_time(self->clock().now());  // the next periodic one a period on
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

// Periodic checkpoints (persistence/checkpoint_schedule.hpp): every N robot-minutes from
// the last checkpoint into the node's db, a `sok dump` there included.
persistence::CheckpointScheduleParams schedule_params(const NodeState& st) {
  return {st.opts.checkpoint_every_min};
}

// Robot time goes back after a restore: the schedule starts again from there.
void sync_schedule(NodeState& st, double now) {
  if (now < st.schedule.last_robot_time_s) st.schedule.last_robot_time_s = now;
}

void schedule_checkpoint(node_actor* self) {
  auto& st = self->state;
  if (st.opts.checkpoint_every_min <= 0) return;
  const double now = st.ctx->robot_time(self->clock().now());
  sync_schedule(st, now);
  const double wait = std::max(persistence::seconds_until_due(schedule_params(st), st.schedule, now), 1e-3);
  self->delayed_send(self, st.ctx->clock_duration(wait), ckpt_atom::value);
}

void periodic_checkpoint(node_actor* self) {
  auto& st = self->state;
  const double now = st.ctx->robot_time(self->clock().now());
  sync_schedule(st, now);
  if (!persistence::checkpoint_due(schedule_params(st), st.schedule, now)) return schedule_checkpoint(self);
  if (st.dumping || st.modules.empty()) {  // nothing to take, or one under way: skip this period
    note_taken(st, now);
    return schedule_checkpoint(self);
  }
  do_dump(self, st.opts.db_dir, "periodic", [=](std::string r) {
    msg::ControlReply rep;
    rep.ParseFromString(r);
    if (!rep.ok()) {
      std::fprintf(stderr, "cog node: periodic %s\n", rep.error().c_str());
      note_taken(self->state, now);  // try again a period later, not at once
    }
    schedule_checkpoint(self);
  });
}

}  // namespace cog::actors::node_impl
