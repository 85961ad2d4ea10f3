#include "actors/shell.hpp"

#include <deque>

#include "actors/arbitrator.hpp"
#include "actors/atoms.hpp"
#include "actors/checkpointing.hpp"
#include "actors/payload_inspect.hpp"
#include "common/check.hpp"
#include "common/hash.hpp"

namespace cog::actors {

std::uint64_t connection_id(const msg::Connection& c) {
  return fnv1a64(c.src_module() + ":" + c.src_port() + "->" + c.dst_module() + ":" + c.dst_port());
}

std::string describe(const msg::Connection& c) {
  return c.src_module() + ":" + c.src_port() + " -> " + c.dst_module() + ":" + c.dst_port();
}

namespace {

using clock_dur = caf::actor_clock::duration_type;

clock_dur seconds(double s) {
  return std::chrono::duration_cast<clock_dur>(std::chrono::duration<double>(s));
}

// ---------------------------------------------------------------- body ----

struct BodyState {
  static inline const char* name = "cog.body";
};

class BodyRuntime final : public BodyContext {
 public:
  BodyRuntime(caf::event_based_actor* self, NodeContextPtr ctx, msg::ModuleSpec spec, const ModuleDecl& decl,
              std::string params)
      : self_(self),
        ctx_(std::move(ctx)),
        spec_(std::move(spec)),
        decl_(decl),
        params_(std::move(params)),
        rng_(Rng::for_module(ctx_->seed, spec_.name())),
        latest_(decl.ports.size()),
        fresh_(decl.ports.size(), false),
        routes_(std::make_shared<RouteTable>(decl.ports.size())) {}

  double now() const override { return ctx_->robot_time(self_->clock().now()); }
  Rng& rng() override { return rng_; }
  const msg::ModuleSpec& spec() const override { return spec_; }
  std::size_t port(std::string_view name) const override {
    for (std::size_t i = 0; i < decl_.ports.size(); ++i)
      if (decl_.ports[i].name() == name) return i;
    COG_CHECK(false, spec_.name() << " has no port " << name);
    return 0;
  }
  void emit(std::size_t outport, Payload p) override {
    COG_CHECK(outport < decl_.ports.size() && !decl_.ports[outport].inport(),
              spec_.name() << ": emit on port " << outport << " which is not an outport");
    if (copy_to_shell_) self_->send(shell_, data_atom::value, static_cast<std::uint32_t>(outport), std::uint64_t{0}, p);
    // Queued per destination; flush() sends them when the callback returns.
    for (const Route& r : (*routes_)[outport]) {
      auto it = std::find_if(pending_.begin(), pending_.end(), [&](const auto& d) { return d.first == r.dst; });
      if (it == pending_.end()) {
        pending_.emplace_back(r.dst, Batch{});
        it = pending_.end() - 1;
      }
      it->second.items.push_back(Delivery{r.dst_port, r.conn, p});
    }
  }
  /// Sends what the last callback emitted: one message per destination (a Batch when
  /// there is more than one item), in emission order per destination.
  void flush() {
    for (auto& [dst, batch] : pending_) {
      if (batch.items.size() == 1) {
        auto& d = batch.items.front();
        self_->send(dst, data_atom::value, d.port, d.conn, std::move(d.payload));
      } else if (!batch.items.empty()) {
        self_->send(dst, batch_atom::value, std::move(batch));
      }
    }
    pending_.clear();
  }
  const Payload& latest(std::size_t inport) const override { return latest_.at(inport); }
  bool fresh(std::size_t inport) const override { return fresh_.at(inport); }
  const Payload& take(std::size_t inport) override {
    fresh_.at(inport) = false;
    return latest_.at(inport);
  }
  const std::string& params() const override { return params_; }
  void save_params(std::string bytes) override {
    params_ = std::move(bytes);
    if (shell_) self_->send(shell_, params_atom::value, params_);
  }
  void set_status(std::string status) override {
    if (status == status_) return;
    status_ = std::move(status);
    if (shell_) self_->send(shell_, status_atom::value, status_);
  }
  void after(double delay_s, int tag) override {
    COG_CHECK(delay_s >= 0 && std::isfinite(delay_s), "after(" << delay_s << ")");
    self_->delayed_send(self_, seconds(delay_s), timer_atom::value, tag);
  }

  Services& services() override { return *ctx_->services; }

  void deliver(std::uint32_t port, Payload p) {
    latest_.at(port) = std::move(p);
    fresh_.at(port) = true;
  }
  void set_routes(RouteTablePtr r) { routes_ = std::move(r); }
  void set_shell(caf::actor shell) { shell_ = std::move(shell); }
  // Outport traffic is copied to the shell only while it has taps on outports.
  void set_copy_to_shell(bool on) { copy_to_shell_ = on; }

 private:
  caf::event_based_actor* self_;
  NodeContextPtr ctx_;
  msg::ModuleSpec spec_;
  const ModuleDecl& decl_;
  std::string params_;
  std::string status_;
  Rng rng_;
  std::vector<Payload> latest_;
  std::vector<bool> fresh_;
  RouteTablePtr routes_;
  caf::actor shell_;
  bool copy_to_shell_ = false;
  std::vector<std::pair<caf::actor, Batch>> pending_;
};

// The body actor. Ticks carry a generation so suspend/resume never doubles a loop.
caf::behavior body_fun(caf::event_based_actor* self, caf::actor shell, NodeContextPtr ctx, msg::ModuleSpec spec,
                       std::shared_ptr<const ModuleDecl> decl, std::string params, RouteTablePtr routes,
                       std::vector<Payload> last_in, bool suspended) {
  // An exception in the user's code ends the body with the exception's message as the
  // exit reason; the shell sees it in its down message and respawns the body.
  self->set_exception_handler([](caf::scheduled_actor*, std::exception_ptr& eptr) -> caf::error {
    try {
      std::rethrow_exception(eptr);
    } catch (const std::exception& e) {
      return caf::make_error(caf::sec::runtime_error, std::string("body crashed: ") + e.what());
    } catch (...) {
      return caf::make_error(caf::sec::runtime_error, "body crashed: unknown exception");
    }
  });
  const ModuleKind& kind = ctx->kinds->get(spec.kind());
  auto rt = std::make_shared<BodyRuntime>(self, ctx, spec, *decl, std::move(params));
  rt->set_routes(std::move(routes));
  for (std::uint32_t i = 0; i < last_in.size(); ++i)
    if (!last_in[i].empty()) rt->deliver(i, last_in[i]);
  std::shared_ptr<Body> body = kind.make_body(spec);
  auto gen = std::make_shared<std::uint64_t>(0);
  auto running = std::make_shared<bool>(!suspended);
  const clock_dur period = decl->rate_hz > 0 ? seconds(1.0 / decl->rate_hz) : clock_dur{0};
  auto start_loop = [=] {
    ++*gen;
    if (period.count() > 0) self->delayed_send(self, period, tick_atom::value, *gen);
  };
  rt->set_shell(shell);  // parameter memory and status go to the shell
  // A body never outlives its shell (a shell killed outright cannot tell it to stop).
  self->monitor(shell);
  self->set_down_handler([=](caf::down_msg& dm) {
    if (dm.source == shell.address()) self->quit(dm.reason);
  });
  body->start(*rt);
  rt->flush();
  if (*running) start_loop();
  return {
      [=](input_atom, std::uint32_t port, Payload& p) {
        rt->deliver(port, std::move(p));
        if (*running) body->on_input(*rt, port);
        rt->flush();
      },
      [=](batch_atom, Batch& b) {
        for (auto& d : b.items) {
          rt->deliver(d.port, std::move(d.payload));
          if (*running) body->on_input(*rt, d.port);
        }
        rt->flush();
      },
      [=](tick_atom, std::uint64_t g) {
        if (g != *gen || !*running) return;
        self->delayed_send(self, period, tick_atom::value, g);
        body->on_tick(*rt);
        rt->flush();
      },
      [=](timer_atom, int tag) {
        if (*running) body->on_timer(*rt, tag);
        rt->flush();
      },
      [=](routes_atom, RouteTablePtr& r) { rt->set_routes(std::move(r)); },
      [=](tap_atom, bool copy_to_shell) { rt->set_copy_to_shell(copy_to_shell); },
      [=](suspend_atom) {
        *running = false;
        ++*gen;
      },
      [=](resume_atom) {
        if (*running) return;
        *running = true;
        start_loop();
      },
  };
}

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
  caf::actor body;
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

void push_routes(shell_actor* self) {
  if (self->state.body) self->send(self->state.body, routes_atom::value, build_routes(self->state));
}

void spawn_body(shell_actor* self) {
  auto& st = self->state;
  auto routes = build_routes(st);
  if (st.decl->detached && !st.ctx->deterministic)
    st.body = self->spawn<caf::monitored + caf::detached>(body_fun, caf::actor_cast<caf::actor>(self), st.ctx,
                                                         st.spec, st.decl, st.params, routes, st.last_in,
                                                         st.suspended);
  else
    st.body = self->spawn<caf::monitored>(body_fun, caf::actor_cast<caf::actor>(self), st.ctx, st.spec, st.decl,
                                          st.params, routes, st.last_in, st.suspended);
  if (has_outport_taps(st)) self->send(st.body, tap_atom::value, true);
  st.state = st.suspended ? "suspended" : "running";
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
    if (dm.source == st.body.address()) {
      st.body = caf::actor{};
      st.last_exit = caf::to_string(dm.reason);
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
        st.state = "failed";
        return;
      }
      st.restart_times.push_back(now);
      ++st.restarts;
      if (st.cell) st.cell->set_restarts(st.restarts);
      spawn_body(self);
      return;
    }
    // A tap went away.
    auto& taps = st.taps;
    taps.erase(std::remove_if(taps.begin(), taps.end(), [&](const Tap& t) { return t.who.address() == dm.source; }),
               taps.end());
    if (st.body && !has_outport_taps(st)) self->send(st.body, tap_atom::value, false);
  });
  self->set_exit_handler([=](caf::exit_msg& em) {
    auto& st = self->state;
    st.exiting = true;
    if (st.body) self->send_exit(st.body, em.reason);
    self->quit(em.reason);
  });
  spawn_body(self);
  return {
      [=](data_atom, std::uint32_t port, std::uint64_t conn, Payload& p) {
        Payload out;
        if (accept(self, port, conn, p, out) && self->state.body)
          self->send(self->state.body, input_atom::value, port, std::move(out));
      },
      [=](batch_atom, Batch& b) {
        Batch for_body;
        for (auto& d : b.items) {
          Payload out;
          if (accept(self, d.port, d.conn, d.payload, out)) for_body.items.push_back(Delivery{d.port, 0, std::move(out)});
        }
        if (!self->state.body || for_body.items.empty()) return;
        if (for_body.items.size() == 1)
          self->send(self->state.body, input_atom::value, for_body.items[0].port, std::move(for_body.items[0].payload));
        else
          self->send(self->state.body, batch_atom::value, std::move(for_body));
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
        if (st.body && has_outport_taps(st)) self->send(st.body, tap_atom::value, true);
        return caf::unit;
      },
      [=](kill_atom, bool hold, double hold_for_s) -> caf::result<void> {
        auto& st = self->state;
        if (!st.body) return input_error(st.spec.name() + "'s body is not running (" + st.state + ")");
        st.held = hold;
        if (hold && hold_for_s > 0) {
          const auto g = ++st.hold_gen;
          self->delayed_send(self, seconds(hold_for_s), hold_end_atom::value, g);
        }
        self->send_exit(st.body, caf::exit_reason::kill);
        return caf::unit;
      },
      [=](hold_end_atom, std::uint64_t g) {
        auto& st = self->state;
        if (g != st.hold_gen || !st.held) return;
        st.held = false;
        if (!st.body) {
          ++st.restarts;
          if (st.cell) st.cell->set_restarts(st.restarts);
          spawn_body(self);
        }
      },
      [=](suspend_atom) -> caf::result<void> {
        auto& st = self->state;
        st.suspended = true;
        if (st.body) {
          self->send(st.body, suspend_atom::value);
          st.state = "suspended";
        }
        return caf::unit;
      },
      [=](resume_atom) -> caf::result<void> {
        auto& st = self->state;
        st.suspended = false;
        if (st.held || !st.body) {
          st.held = false;
          ++st.hold_gen;
          if (!st.body) {
            ++st.restarts;
            if (st.cell) st.cell->set_restarts(st.restarts);
            spawn_body(self);
          }
        } else {
          self->send(st.body, resume_atom::value);
        }
        st.state = "running";
        return caf::unit;
      },
      [=](exit_atom) -> caf::result<void> {
        auto& st = self->state;
        st.exiting = true;
        if (st.body) self->send_exit(st.body, caf::exit_reason::user_shutdown);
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
