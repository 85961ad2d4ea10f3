#include "actors/shell.hpp"

#include <atomic>
#include <cstdio>
#include <deque>
#include <random>

#include "actors/arbitrator.hpp"
#include "actors/body_core.hpp"
#include "actors/atoms.hpp"
#include "actors/checkpointing.hpp"
#include "actors/payload_inspect.hpp"
#include "common/check.hpp"
#include "common/hash.hpp"
#include "supervision/supervisor.hpp"

namespace cog::actors {

std::uint64_t ParamCell::next_param_version() {
  // The base keeps a FIND asker that outlives this process (a tool, a peer's trainer) from
  // taking a restarted node's versions for ones it holds; nothing else depends on it.
  static std::atomic<std::uint64_t> counter{std::uint64_t{std::random_device{}()} << 32};
  return ++counter;
}


std::uint64_t connection_id(const msg::Connection& c) {
  return fnv1a64(c.src_module() + ":" + c.src_port() + "->" + c.dst_module() + ":" + c.dst_port());
}

namespace {

// --------------------------------------------------------------- shell ----

struct OutConn {
  msg::Connection c;
  std::uint64_t id;
  caf::actor dst;
  std::uint32_t dst_port;
};

struct Tap {
  std::uint32_t port;
  caf::actor who;
};

struct ShellState {
  static inline const char* name = "cog.shell";
  NodeContextPtr ctx;
  msg::ModuleSpec spec;
  std::shared_ptr<const ModuleDecl> decl;
  std::vector<std::unique_ptr<Arbitrator>> arbs;  // per port; null for outports
  std::vector<Payload> last_in;
  std::vector<OutConn> outs;
  std::vector<std::pair<msg::Connection, std::uint64_t>> ins;
  std::vector<Tap> taps;
  std::string params;
  std::string status;
  caf::actor body;                  // a detached body's own actor (real time), or null
  std::unique_ptr<BodyCore> core;   // a body running inside the shell, or null
  std::uint64_t incarnation = 0;    // of the body in `core` (tells its timers from earlier ones')
  std::string state = "running";
  std::string last_exit;
  std::uint32_t restarts = 0;
  std::deque<double> restart_times;
  bool suspended = false;
  bool held = false;
  std::uint64_t hold_gen = 0;
  bool exiting = false;
  ParamCellPtr cell;  // where parameter memory and restarts are mirrored (may be null)
};

using shell_actor = caf::stateful_actor<ShellState>;

RouteTablePtr build_routes(const ShellState& st) {
  auto r = std::make_shared<RouteTable>(st.decl->ports.size());
  for (const auto& o : st.outs) {
    for (std::uint32_t i = 0; i < st.decl->ports.size(); ++i)
      if (st.decl->ports[i].name() == o.c.src_port()) (*r)[i].push_back(Route{o.dst, o.dst_port, o.id});
  }
  return r;
}

bool has_outport_taps(const ShellState& st) {
  for (const auto& t : st.taps)
    if (!st.decl->ports[t.port].inport()) return true;
  return false;
}

bool has_body(const ShellState& st) { return st.body || st.core; }

void push_routes(shell_actor* self) {
  auto& st = self->state;
  if (st.body) self->send(st.body, routes_atom::value, build_routes(st));
  if (st.core) st.core->set_routes(build_routes(st));
}

void set_copy_to_shell(shell_actor* self, bool on) {
  auto& st = self->state;
  if (st.body) self->send(st.body, tap_atom::value, on);
  if (st.core) st.core->set_copy_to_shell(on);
}

void body_down(shell_actor* self, const caf::error& reason);

// Runs `f` on the body inside the shell; an exception from the user's code is a crash
// of the body (the shell lives on and respawns it).
template <class F>
void run_body(shell_actor* self, F f) {
  try {
    f();
  } catch (...) {
    const auto reason = crash_reason(std::current_exception());
    body_down(self, reason);
  }
}

// Copies outport traffic of the body to the shell's taps on that port.
void tap_outport(shell_actor* self, std::uint32_t port, const Payload& p) {
  for (const auto& t : self->state.taps)
    if (t.port == port) self->send(t.who, data_atom::value, port, std::uint64_t{0}, p);
}

void spawn_body(shell_actor* self) {
  auto& st = self->state;
  auto routes = build_routes(st);
  st.state = st.suspended ? "suspended" : "running";
  if (st.decl->detached && !st.ctx->deterministic) {  // its own thread
    st.body = spawn_body_actor(self, st.ctx, st.spec, st.decl, st.params, routes, st.last_in, st.suspended);
    if (has_outport_taps(st)) self->send(st.body, tap_atom::value, true);
    return;
  }
  // Inside the shell: inputs reach the body without a message (one hop less per port
  // message than a body actor of its own; docs/cluster.md "Round trip").
  const auto inc = ++st.incarnation;
  BodyHooks hooks{[self](const std::string& p) {
                    if (self->state.cell) self->state.cell->set_params(p);
                    self->state.params = p;
                  },
                  [self](const std::string& s) { self->state.status = s; },
                  [self](std::uint32_t port, const Payload& p) { tap_outport(self, port, p); }};
  run_body(self, [&] {
    st.core = std::make_unique<BodyCore>(self, st.ctx, st.spec, st.decl, st.params, routes, st.last_in,
                                         st.suspended, std::move(hooks), inc);
    if (has_outport_taps(st)) st.core->set_copy_to_shell(true);
    st.core->start();
  });
}

// An exit reason as a person reads it: the crash's own message ("body crashed: ...").
std::string exit_text(const caf::error& reason) {
  const auto s = supervision::error_text(reason);
  return s.empty() ? caf::to_string(reason) : s;
}

// The body is gone (`reason`): respawn it unless the module is leaving, held or has
// used up its restart intensity.
void body_down(shell_actor* self, const caf::error& reason) {
  auto& st = self->state;
  st.body = caf::actor{};
  st.core.reset();
  st.last_exit = caf::to_string(reason);
  if (st.exiting) return;
  if (st.held) {
    st.state = "held";
    return;
  }
  // Restart intensity: at most restart_max restarts within restart_window_s.
  const double now = st.ctx->robot_time(self->clock().now());
  while (!st.restart_times.empty() && now - st.restart_times.front() > st.ctx->restart_window_s)
    st.restart_times.pop_front();
  if (static_cast<int>(st.restart_times.size()) >= st.ctx->restart_max) {
    // Says why, where a person looks: the status line (sok ls, sok tree) and the node's log.
    st.state = "failed";
    st.status = "failed after " + std::to_string(st.restart_times.size()) + " restarts in " +
                std::to_string(static_cast<int>(st.ctx->restart_window_s)) + " s: " + exit_text(reason);
    std::fprintf(stderr, "cog node %s: module %s %s\n", st.ctx->node_name.c_str(), st.spec.name().c_str(),
                 st.status.c_str());
    return;
  }
  st.restart_times.push_back(now);
  ++st.restarts;
  if (st.cell) st.cell->set_restarts(st.restarts);
  spawn_body(self);
}

std::string info_bytes(shell_actor* self) {
  const auto& st = self->state;
  msg::ModuleInfo info;
  *info.mutable_spec() = st.spec;
  info.set_state(st.state);
  info.set_restarts(st.restarts);
  for (const auto& p : st.decl->ports) *info.add_ports() = p;
  for (const auto& o : st.outs) *info.add_connections() = o.c;
  for (const auto& i : st.ins) *info.add_connections() = i.first;
  info.set_status(st.status);
  info.set_param_bytes(st.params.size());
  std::uint64_t refused = 0;
  for (const auto& a : st.arbs)
    if (a) refused += a->refused();
  info.set_refused(refused);
  info.set_last_exit(st.last_exit);
  return info.SerializeAsString();
}

int find_port(const ShellState& st, const std::string& name, bool inport) {
  for (std::size_t i = 0; i < st.decl->ports.size(); ++i)
    if (st.decl->ports[i].name() == name && st.decl->ports[i].inport() == inport) return static_cast<int>(i);
  return -1;
}

caf::error input_error(const std::string& what) { return caf::make_error(caf::sec::invalid_argument, what); }

bool parse_conn(const std::string& bytes, msg::Connection& c) { return c.ParseFromString(bytes); }

// One message for port `port` from connection `conn`: taps, arbitration, digest and
// the pigeonhole copy kept for a respawned body. Returns whether the body should see
// `out`.
bool accept(shell_actor* self, std::uint32_t port, std::uint64_t conn, Payload& p, Payload& out) {
  auto& st = self->state;
  if (port >= st.decl->ports.size()) return false;
  const auto& decl = st.decl->ports[port];
  if (!decl.inport()) {  // copy of the body's own outport traffic, for taps
    for (const auto& t : st.taps)
      if (t.port == port) self->send(t.who, data_atom::value, port, conn, p);
    return false;
  }
  const double now = st.ctx->robot_time(self->clock().now());
  auto offered = st.arbs[port]->offer(conn, p, now);
  if (!offered) return false;
  if (st.ctx->digest)
    st.ctx->digest->add(
        st.spec.name(), decl.name(),
        std::chrono::duration_cast<std::chrono::nanoseconds>(self->clock().now() - st.ctx->epoch).count(), *offered);
  st.last_in[port] = *offered;
  for (const auto& t : st.taps)
    if (t.port == port) self->send(t.who, data_atom::value, port, conn, *offered);
  out = std::move(*offered);
  return true;
}

caf::behavior shell_fun(shell_actor* self, NodeContextPtr ctx, msg::ModuleSpec spec, std::string params,
                        std::uint32_t restarts, ParamCellPtr cell) {
  auto& st = self->state;
  st.cell = std::move(cell);
  st.ctx = ctx;
  st.spec = spec;
  st.params = std::move(params);
  st.restarts = restarts;
  const ModuleKind& kind = ctx->kinds->get(spec.kind());
  st.decl = std::make_shared<const ModuleDecl>(kind.declare(spec));
  for (const auto& p : st.decl->ports) {
    if (p.inport()) {
      ParamMap ap(p.arbitrator_params().begin(), p.arbitrator_params().end());
      st.arbs.push_back(make_arbitrator(p.arbitrator(), ap));
    } else {
      st.arbs.emplace_back();
    }
  }
  st.last_in.resize(st.decl->ports.size());
  self->set_down_handler([=](caf::down_msg& dm) {
    auto& st = self->state;
    if (st.body && dm.source == st.body.address()) {
      body_down(self, dm.reason);
      return;
    }
    // A tap went away.
    auto& taps = st.taps;
    taps.erase(std::remove_if(taps.begin(), taps.end(), [&](const Tap& t) { return t.who.address() == dm.source; }),
               taps.end());
    if (!has_outport_taps(st)) set_copy_to_shell(self, false);
  });
  self->set_exit_handler([=](caf::exit_msg& em) {
    auto& st = self->state;
    st.exiting = true;
    if (st.body) self->send_exit(st.body, em.reason);
    st.core.reset();
    self->quit(em.reason);
  });
  spawn_body(self);
  return {
      [=](data_atom, std::uint32_t port, std::uint64_t conn, Payload& p) {
        Payload out;
        if (!accept(self, port, conn, p, out)) return;
        auto& st = self->state;
        if (st.core)
          run_body(self, [&] { st.core->input(port, std::move(out)); });
        else if (st.body)
          self->send(st.body, input_atom::value, port, std::move(out));
      },
      [=](batch_atom, Batch& b) {
        Batch for_body;
        for (auto& d : b.items) {
          Payload out;
          if (accept(self, d.port, d.conn, d.payload, out)) for_body.items.push_back(Delivery{d.port, 0, std::move(out)});
        }
        auto& st = self->state;
        if (for_body.items.empty()) return;
        if (st.core) {
          run_body(self, [&] { st.core->batch(for_body); });
        } else if (st.body) {
          if (for_body.items.size() == 1)
            self->send(st.body, input_atom::value, for_body.items[0].port, std::move(for_body.items[0].payload));
          else
            self->send(st.body, batch_atom::value, std::move(for_body));
        }
      },
      // The loop and the timers of a body inside the shell.
      [=](tick_atom, std::uint64_t g) {
        auto& st = self->state;
        if (st.core) run_body(self, [&] { st.core->tick(g); });
      },
      [=](timer_atom, std::uint64_t inc, int tag) {
        auto& st = self->state;
        if (st.core) run_body(self, [&] { st.core->timer(inc, tag); });
      },
      [=](reply_atom, std::uint64_t inc, int tag, const std::string& bytes) {
        auto& st = self->state;
        if (st.core) run_body(self, [&] { st.core->reply(inc, tag, bytes); });
      },
      [=](params_atom, std::string& bytes) {
        if (self->state.cell) self->state.cell->set_params(bytes);
        self->state.params = std::move(bytes);
      },
      [=](status_atom, std::string& s) { self->state.status = std::move(s); },
      [=](info_atom) { return info_bytes(self); },
      [=](record_atom) {
        const auto& st = self->state;
        msg::ModuleRecord rec;
        *rec.mutable_spec() = st.spec;
        for (const auto& o : st.outs) *rec.add_connections() = o.c;
        rec.set_param_memory(st.params);
        rec.set_restarts(st.restarts);
        return rec.SerializeAsString();
      },
      [=](add_in_atom, const std::string& cbytes) -> caf::result<std::uint32_t> {
        auto& st = self->state;
        msg::Connection c;
        if (!parse_conn(cbytes, c)) return input_error("malformed connection");
        const int port = find_port(st, c.dst_port(), true);
        if (port < 0) return input_error(st.spec.name() + " has no inport " + c.dst_port());
        const auto id = connection_id(c);
        for (const auto& i : st.ins)
          if (i.second == id) return input_error("already connected: " + describe(c));
        st.ins.emplace_back(c, id);
        st.arbs[port]->connected(id, c.src_module() + ":" + c.src_port());
        return static_cast<std::uint32_t>(port);
      },
      [=](add_out_atom, const std::string& cbytes, caf::actor dst, std::uint32_t dst_port) -> caf::result<void> {
        auto& st = self->state;
        msg::Connection c;
        if (!parse_conn(cbytes, c)) return input_error("malformed connection");
        if (find_port(st, c.src_port(), false) < 0) return input_error(st.spec.name() + " has no outport " + c.src_port());
        const auto id = connection_id(c);
        for (const auto& o : st.outs)
          if (o.id == id) return input_error("already connected: " + describe(c));
        st.outs.push_back(OutConn{c, id, std::move(dst), dst_port});
        push_routes(self);
        return caf::unit;
      },
      [=](del_in_atom, const std::string& cbytes) -> caf::result<void> {
        auto& st = self->state;
        msg::Connection c;
        if (!parse_conn(cbytes, c)) return input_error("malformed connection");
        const auto id = connection_id(c);
        auto it = std::find_if(st.ins.begin(), st.ins.end(), [&](auto& i) { return i.second == id; });
        if (it == st.ins.end()) return input_error("no such connection: " + describe(c));
        const int port = find_port(st, c.dst_port(), true);
        if (port >= 0) st.arbs[port]->disconnected(id);
        st.ins.erase(it);
        return caf::unit;
      },
      [=](del_out_atom, const std::string& cbytes) -> caf::result<void> {
        auto& st = self->state;
        msg::Connection c;
        if (!parse_conn(cbytes, c)) return input_error("malformed connection");
        const auto id = connection_id(c);
        auto it = std::find_if(st.outs.begin(), st.outs.end(), [&](auto& o) { return o.id == id; });
        if (it == st.outs.end()) return input_error("no such connection: " + describe(c));
        st.outs.erase(it);
        push_routes(self);
        return caf::unit;
      },
      [=](tap_atom, const std::string& port_name, caf::actor who) -> caf::result<void> {
        auto& st = self->state;
        int port = find_port(st, port_name, false);
        if (port < 0) port = find_port(st, port_name, true);
        if (port < 0) return input_error(st.spec.name() + " has no port " + port_name);
        self->monitor(who);
        st.taps.push_back(Tap{static_cast<std::uint32_t>(port), std::move(who)});
        if (has_outport_taps(st)) set_copy_to_shell(self, true);
        return caf::unit;
      },
      [=](kill_atom, bool hold, double hold_for_s) -> caf::result<void> {
        auto& st = self->state;
        if (!has_body(st)) return input_error(st.spec.name() + "'s body is not running (" + st.state + ")");
        st.held = hold;
        if (hold && hold_for_s > 0) {
          const auto g = ++st.hold_gen;
          self->delayed_send(self, st.ctx->clock_duration(hold_for_s), hold_end_atom::value, g);
        }
        if (st.body)
          self->send_exit(st.body, caf::exit_reason::kill);
        else
          body_down(self, caf::make_error(caf::exit_reason::kill));
        return caf::unit;
      },
      [=](hold_end_atom, std::uint64_t g) {
        auto& st = self->state;
        if (g != st.hold_gen || !st.held) return;
        st.held = false;
        if (!has_body(st)) {
          ++st.restarts;
          if (st.cell) st.cell->set_restarts(st.restarts);
          spawn_body(self);
        }
      },
      [=](suspend_atom) -> caf::result<void> {
        auto& st = self->state;
        st.suspended = true;
        if (has_body(st)) {
          if (st.body) self->send(st.body, suspend_atom::value);
          if (st.core) st.core->suspend();
          st.state = "suspended";
        }
        return caf::unit;
      },
      [=](resume_atom) -> caf::result<void> {
        auto& st = self->state;
        st.suspended = false;
        if (st.held || !has_body(st)) {
          st.held = false;
          ++st.hold_gen;
          if (!has_body(st)) {
            ++st.restarts;
            if (st.cell) st.cell->set_restarts(st.restarts);
            spawn_body(self);
          }
        } else if (st.body) {
          self->send(st.body, resume_atom::value);
        } else {
          st.core->resume();
        }
        st.state = "running";
        return caf::unit;
      },
      [=](exit_atom) -> caf::result<void> {
        auto& st = self->state;
        st.exiting = true;
        if (st.body) self->send_exit(st.body, caf::exit_reason::user_shutdown);
        st.core.reset();
        self->quit(caf::exit_reason::normal);
        return caf::unit;
      },
  };
}

}  // namespace

caf::actor spawn_shell(caf::local_actor* parent, NodeContextPtr ctx, const msg::ModuleSpec& spec,
                       const std::string& params, std::uint32_t restarts) {
  return parent->spawn(shell_fun, std::move(ctx), spec, params, restarts, ParamCellPtr{});
}

caf::actor spawn_shell(caf::local_actor* parent, NodeContextPtr ctx, const msg::ModuleSpec& spec, ParamCellPtr cell) {
  const auto params = cell->params();
  const auto restarts = cell->restarts();
  return parent->spawn(shell_fun, std::move(ctx), spec, params, restarts, std::move(cell));
}

caf::actor spawn_shell(caf::actor_system& sys, NodeContextPtr ctx, const msg::ModuleSpec& spec,
                       const std::string& params, std::uint32_t restarts) {
  return sys.spawn(shell_fun, std::move(ctx), spec, params, restarts, ParamCellPtr{});
}

}  // namespace cog::actors
