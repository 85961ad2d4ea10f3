#include "actors/node.hpp"

#include <caf/io/all.hpp>

#include "actors/atoms.hpp"
#include "actors/checkpointing.hpp"
#include "actors/locator.hpp"
#include "actors/node_impl.hpp"
#include "common/check.hpp"

namespace cog::actors {
namespace {

using namespace node_impl;

// CLOCK: the robot's time scale and pause at run time (in a deterministic runtime against
// virtual time); a rack's nodes keep one robot time, so a rack node's is not changed.
std::string do_clock(node_actor* self, const msg::ControlRequest& req) {
  auto& st = self->state;
  const bool change = req.time_scale() != 0 || req.clock_run() != msg::ControlRequest::CLOCK_KEEP;
  if (change && st.opts.rack)
    return reply_error("a rack's nodes keep one robot time: the clock of a rack node is not changed at run time");
  const double wall = st.ctx->clock_s(self->clock().now());
  auto& clock = st.ctx->clock;
  try {
    if (req.time_scale() != 0) clock.set_scale(req.time_scale(), wall);
  } catch (const InputError& e) {
    return reply_error(e.what());
  }
  if (req.clock_run() == msg::ControlRequest::CLOCK_PAUSE) clock.pause(wall);
  if (req.clock_run() == msg::ControlRequest::CLOCK_RUN) clock.run(wall);
  msg::ControlReply r;
  r.set_ok(true);
  r.set_text(describe_clock(clock, wall));
  r.set_robot_time_s(clock.robot_time(wall));
  r.set_time_scale(clock.scale());
  r.set_paused(clock.paused());
  return r.SerializeAsString();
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
    case Op::CHECKPOINTS:
      rp.deliver(do_checkpoints(self, req));
      return;
    case Op::CLOCK:
      rp.deliver(do_clock(self, req));
      return;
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
  self->state.schedule.last_robot_time_s = self->state.ctx->robot_time(self->clock().now());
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
      [=](ckpt_atom) { periodic_checkpoint(self); },
  };
}

}  // namespace

caf::actor spawn_node(caf::actor_system& sys, NodeContextPtr ctx, NodeOptions opts) {
  return sys.spawn(node_fun, std::move(ctx), opts);
}

}  // namespace cog::actors
