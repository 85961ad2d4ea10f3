#include "actors/body_core.hpp"

#include <algorithm>
#include <cmath>

#include "actors/payload_inspect.hpp"
#include "common/check.hpp"

namespace cog::actors {

namespace {
using clock_dur = caf::actor_clock::duration_type;
}  // namespace

class BodyRuntime final : public BodyContext {
 public:
  BodyRuntime(caf::event_based_actor* host, NodeContextPtr ctx, msg::ModuleSpec spec, const ModuleDecl& decl,
              std::string params, BodyHooks hooks, std::uint64_t incarnation)
      : host_(host),
        ctx_(std::move(ctx)),
        spec_(std::move(spec)),
        decl_(decl),
        params_(std::move(params)),
        hooks_(std::move(hooks)),
        incarnation_(incarnation),
        rng_(Rng::for_module(ctx_->seed, spec_.name())),
        latest_(decl.ports.size()),
        fresh_(decl.ports.size(), false),
        routes_(std::make_shared<RouteTable>(decl.ports.size())) {}

  double now() const override { return ctx_->robot_time(host_->clock().now()); }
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
    if (copy_to_shell_) hooks_.outport(static_cast<std::uint32_t>(outport), p);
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
        host_->send(dst, data_atom::value, d.port, d.conn, std::move(d.payload));
      } else if (!batch.items.empty()) {
        host_->send(dst, batch_atom::value, std::move(batch));
      }
    }
    pending_.clear();
  }
  /// Drops what a callback that threw had emitted (a crashed callback sends nothing).
  void discard() { pending_.clear(); }
  const Payload& latest(std::size_t inport) const override { return latest_.at(inport); }
  bool fresh(std::size_t inport) const override { return fresh_.at(inport); }
  const Payload& take(std::size_t inport) override {
    fresh_.at(inport) = false;
    return latest_.at(inport);
  }
  const std::string& params() const override { return params_; }
  void save_params(std::string bytes) override {
    params_ = std::move(bytes);
    hooks_.params(params_);
  }
  void set_status(std::string status) override {
    if (status == status_) return;
    status_ = std::move(status);
    hooks_.status(status_);
  }
  void after(double delay_s, int tag) override {
    COG_CHECK(delay_s >= 0 && std::isfinite(delay_s), "after(" << delay_s << ")");
    host_->delayed_send(host_, ctx_->clock_duration(delay_s), timer_atom::value, incarnation_, tag);
  }

  void control(const msg::ControlRequest& req, int tag) override {
    auto node = caf::actor_cast<caf::actor>(ctx_->node);
    auto* host = host_;
    const auto inc = incarnation_;
    auto answer = [host, inc, tag](const std::string& error) {
      msg::ControlReply r;
      r.set_error(error);
      host->send(host, reply_atom::value, inc, tag, r.SerializeAsString());
    };
    if (!node) return answer("no node to ask: " + spec_.name() + " runs outside a node");
    host_->request(node, caf::infinite, control_atom::value, req.SerializeAsString())
        .then([host, inc, tag](const std::string& bytes) { host->send(host, reply_atom::value, inc, tag, bytes); },
              [answer](const caf::error& e) { answer("the node did not answer: " + caf::to_string(e)); });
  }

  Services& services() override { return *ctx_->services; }

  void deliver(std::uint32_t port, Payload p) {
    latest_.at(port) = std::move(p);
    fresh_.at(port) = true;
  }
  void set_routes(RouteTablePtr r) { routes_ = std::move(r); }
  void set_copy_to_shell(bool on) { copy_to_shell_ = on; }

 private:
  caf::event_based_actor* host_;
  NodeContextPtr ctx_;
  msg::ModuleSpec spec_;
  const ModuleDecl& decl_;
  std::string params_;
  std::string status_;
  BodyHooks hooks_;
  std::uint64_t incarnation_;
  Rng rng_;
  std::vector<Payload> latest_;
  std::vector<bool> fresh_;
  RouteTablePtr routes_;
  bool copy_to_shell_ = false;
  std::vector<std::pair<caf::actor, Batch>> pending_;
};

template <class F>
void BodyCore::run_callback(F&& f) {
  try {
    f();
  } catch (...) {
    rt_->discard();
    throw;
  }
  rt_->flush();
}

BodyCore::BodyCore(caf::event_based_actor* host, NodeContextPtr ctx, const msg::ModuleSpec& spec,
                   std::shared_ptr<const ModuleDecl> decl, std::string params, RouteTablePtr routes,
                   const std::vector<Payload>& last_in, bool suspended, BodyHooks hooks, std::uint64_t incarnation)
    : host_(host),
      decl_(std::move(decl)),
      incarnation_(incarnation),
      ctx_(ctx),
      period_s_(decl_->rate_hz > 0 ? 1.0 / decl_->rate_hz : 0.0),
      gen_(incarnation << 32),  // generations of different incarnations never meet
      running_(!suspended) {
  const ModuleKind& kind = ctx->kinds->get(spec.kind());
  rt_ = std::make_unique<BodyRuntime>(host, ctx, spec, *decl_, std::move(params), std::move(hooks), incarnation);
  rt_->set_routes(std::move(routes));
  for (std::uint32_t i = 0; i < last_in.size(); ++i)
    if (!last_in[i].empty()) rt_->deliver(i, last_in[i]);
  body_ = kind.make_body(spec);
}

BodyCore::~BodyCore() = default;

caf::actor_clock::duration_type BodyCore::next_tick_in() const {
  if (!ctx_->clock.paused()) return ctx_->clock_duration(period_s_);
  return std::chrono::duration_cast<caf::actor_clock::duration_type>(std::chrono::duration<double>(kPausedPollS));
}

void BodyCore::start_loop() {
  ++gen_;
  if (period_s_ > 0) host_->delayed_send(host_, next_tick_in(), tick_atom::value, gen_);
}

void BodyCore::start() {
  run_callback([&] { body_->start(*rt_); });
  if (running_) start_loop();
}

void BodyCore::input(std::uint32_t port, Payload p) {
  rt_->deliver(port, std::move(p));
  run_callback([&] {
    if (running_) body_->on_input(*rt_, port);
  });
}

void BodyCore::batch(Batch& b) {
  run_callback([&] {
    for (auto& d : b.items) {
      rt_->deliver(d.port, std::move(d.payload));
      if (running_) body_->on_input(*rt_, d.port);
    }
  });
}

void BodyCore::tick(std::uint64_t g) {
  if (g != gen_ || !running_) return;
  const bool paused = ctx_->clock.paused();
  host_->delayed_send(host_, next_tick_in(), tick_atom::value, g);
  if (paused) return;  // robot time stands still: no step
  run_callback([&] { body_->on_tick(*rt_); });
}

void BodyCore::timer(std::uint64_t incarnation, int tag) {
  if (incarnation != incarnation_) return;  // an earlier body's timer
  run_callback([&] {
    if (running_) body_->on_timer(*rt_, tag);
  });
}

void BodyCore::reply(std::uint64_t incarnation, int tag, const std::string& bytes) {
  if (incarnation != incarnation_) return;  // an earlier body's request
  msg::ControlReply r;
  if (!r.ParseFromString(bytes)) r.set_error("malformed control reply");
  run_callback([&] { body_->on_reply(*rt_, tag, r); });
}

void BodyCore::set_routes(RouteTablePtr r) { rt_->set_routes(std::move(r)); }
void BodyCore::set_copy_to_shell(bool on) { rt_->set_copy_to_shell(on); }

void BodyCore::suspend() {
  running_ = false;
  ++gen_;
}

void BodyCore::resume() {
  if (running_) return;
  running_ = true;
  start_loop();
}

caf::error crash_reason(const std::exception_ptr& eptr) {
  try {
    std::rethrow_exception(eptr);
  } catch (const std::exception& e) {
    return caf::make_error(caf::sec::runtime_error, std::string("body crashed: ") + e.what());
  } catch (...) {
    return caf::make_error(caf::sec::runtime_error, "body crashed: unknown exception");
  }
}

namespace {

caf::behavior body_actor_fun(caf::event_based_actor* self, caf::actor shell, NodeContextPtr ctx,
                             msg::ModuleSpec spec, std::shared_ptr<const ModuleDecl> decl, std::string params,
                             RouteTablePtr routes, std::vector<Payload> last_in, bool suspended) {
  // An exception in the user's code ends the body with the exception's message as the
  // exit reason; the shell sees it in its down message and respawns the body.
  self->set_exception_handler(
      [](caf::scheduled_actor*, std::exception_ptr& eptr) -> caf::error { return crash_reason(eptr); });
  BodyHooks hooks{[self, shell](const std::string& p) { self->send(shell, params_atom::value, p); },
                  [self, shell](const std::string& s) { self->send(shell, status_atom::value, s); },
                  [self, shell](std::uint32_t port, const Payload& p) {
                    self->send(shell, data_atom::value, port, std::uint64_t{0}, p);
                  }};
  auto core = std::make_shared<BodyCore>(self, ctx, spec, decl, std::move(params), std::move(routes), last_in,
                                         suspended, std::move(hooks), 0);
  // A body never outlives its shell (a shell killed outright cannot tell it to stop).
  self->monitor(shell);
  self->set_down_handler([=](caf::down_msg& dm) {
    if (dm.source == shell.address()) self->quit(dm.reason);
  });
  core->start();
  return {
      [=](input_atom, std::uint32_t port, Payload& p) { core->input(port, std::move(p)); },
      [=](batch_atom, Batch& b) { core->batch(b); },
      [=](tick_atom, std::uint64_t g) { core->tick(g); },
      [=](timer_atom, std::uint64_t inc, int tag) { core->timer(inc, tag); },
      [=](reply_atom, std::uint64_t inc, int tag, const std::string& bytes) { core->reply(inc, tag, bytes); },
      [=](routes_atom, RouteTablePtr& r) { core->set_routes(std::move(r)); },
      [=](tap_atom, bool copy_to_shell) { core->set_copy_to_shell(copy_to_shell); },
      [=](suspend_atom) { core->suspend(); },
      [=](resume_atom) { core->resume(); },
  };
}

}  // namespace

caf::actor spawn_body_actor(caf::local_actor* shell, NodeContextPtr ctx, const msg::ModuleSpec& spec,
                            std::shared_ptr<const ModuleDecl> decl, std::string params, RouteTablePtr routes,
                            std::vector<Payload> last_in, bool suspended) {
  return shell->spawn<caf::monitored + caf::detached>(body_actor_fun, caf::actor_cast<caf::actor>(shell),
                                                      std::move(ctx), spec, std::move(decl), std::move(params),
                                                      std::move(routes), std::move(last_in), suspended);
}

}  // namespace cog::actors
