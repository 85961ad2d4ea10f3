#include "actors/runtime.hpp"

#include <cmath>
#include <cstdio>

#include "actors/atoms.hpp"
#include "actors/payload_inspect.hpp"
#include "actors/requests.hpp"
#include "common/check.hpp"
#include "common/hash.hpp"

namespace cog::actors {

void DeliveryDigest::add(const std::string& receiver, const std::string& port, std::int64_t time_ns,
                         const Payload& p) {
  auto [type, bytes] = payload_to_bytes(p);
  std::lock_guard<std::mutex> g(m_);
  h_ = fnv1a64(receiver, h_);
  h_ = fnv1a64("\x1f", h_);
  h_ = fnv1a64(port, h_);
  h_ = fnv1a64(std::string_view(reinterpret_cast<const char*>(&time_ns), sizeof time_ns), h_);
  h_ = fnv1a64(type, h_);
  h_ = fnv1a64(bytes, h_);
  ++n_;
}
std::uint64_t DeliveryDigest::value() const {
  std::lock_guard<std::mutex> g(m_);
  return h_;
}
std::uint64_t DeliveryDigest::count() const {
  std::lock_guard<std::mutex> g(m_);
  return n_;
}

void add_cog_types(caf::actor_system_config& cfg) {
  cfg.add_message_type<Payload>("cog::Payload");
  cfg.add_message_type<Delivery>("cog::Delivery");
  cfg.add_message_type<Batch>("cog::Batch");
}

Runtime::Runtime(RuntimeOptions opts, const KindRegistry& kinds) : opts_(std::move(opts)) {
  cfg_ = std::make_unique<caf::actor_system_config>();
  add_cog_types(*cfg_);
  if (opts_.deterministic) cfg_->set("scheduler.policy", caf::atom("testing"));
  if (opts_.threads > 0) cfg_->set("scheduler.max-threads", opts_.threads);
  cfg_->set("logger.verbosity", caf::atom("quiet"));
  COG_REQUIRE(!opts_.deterministic || !opts_.network, "a deterministic runtime has no network");
  COG_REQUIRE(std::isfinite(opts_.time_scale) && opts_.time_scale > 0 && opts_.time_scale <= kMaxTimeScale,
              "the time scale must be in (0, 100] robot seconds per wall second, got " << opts_.time_scale);
  COG_REQUIRE(!opts_.deterministic || opts_.time_scale == 1.0, "a deterministic runtime runs in virtual time (time scale 1)");
  if (opts_.network) configure_network(*cfg_, opts_.net);
  sys_ = std::make_unique<caf::actor_system>(*cfg_);
  auto ctx = std::make_shared<NodeContext>();
  ctx->node_name = opts_.node_name;
  ctx->seed = opts_.seed;
  ctx->kinds = &kinds;
  ctx->epoch = sys_->clock().now();
  ctx->deterministic = opts_.deterministic;
  ctx->clock.set_scale(opts_.time_scale, 0.0);
  if (opts_.digest) {
    digest_ = std::make_unique<DeliveryDigest>();
    ctx->digest = digest_.get();
  }
  ctx_ = ctx;
  node_ = spawn_node(*sys_, ctx_, opts_.node);
  if (opts_.deterministic) run();
}

Runtime::~Runtime() {
  if (opts_.deterministic) {
    if (node_) caf::anon_send_exit(node_, caf::exit_reason::user_shutdown);
    run();
  } else if (node_) {
    // Real mode: wait (bounded) for the node, which leaves after its supervision tree.
    caf::scoped_actor self{*sys_};
    self->monitor(node_);
    self->send_exit(node_, caf::exit_reason::user_shutdown);
    bool down = false;
    self->receive([&](const caf::down_msg&) { down = true; }, caf::after(std::chrono::seconds(10)) >> [] {});
    if (!down) std::fprintf(stderr, "cog: the node did not stop within 10 s\n");
  }
  node_ = caf::actor{};
}

caf::scheduler::test_coordinator& Runtime::scheduler() {
  COG_CHECK(opts_.deterministic, "scheduler() is for deterministic runtimes");
  return dynamic_cast<caf::scheduler::test_coordinator&>(sys_->scheduler());
}

void Runtime::run() { scheduler().run(); }

void Runtime::advance(double seconds, double tick_s) {
  COG_CHECK(tick_s > 0 && seconds >= 0, "advance(" << seconds << ", " << tick_s << ")");
  auto& sched = scheduler();
  const auto tick = std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(tick_s));
  const auto steps = static_cast<long long>(std::llround(seconds / tick_s));
  sched.run();
  for (long long i = 0; i < steps; ++i) {
    sched.advance_time(tick);
    sched.run();
  }
}

double Runtime::now() const { return ctx_->robot_time(sys_->clock().now()); }

msg::ControlReply Runtime::control(const msg::ControlRequest& req) {
  const auto bytes = req.SerializeAsString();
  msg::ControlReply reply;
  if (opts_.deterministic) {
    auto out = std::make_shared<std::optional<std::string>>();
    auto n = node_;
    sys_->spawn([=](caf::event_based_actor* self) {
      self->request(n, caf::infinite, control_atom::value, bytes)
          .then([=](const std::string& r) { *out = r; }, [=](const caf::error& e) {
            msg::ControlReply er;
            er.set_error(caf::to_string(e));
            *out = er.SerializeAsString();
          });
    });
    // Only messages run here: no virtual time passes during a control request.
    auto& sched = scheduler();
    while (!*out && sched.try_run_once()) {
    }
    COG_CHECK(out->has_value(), "the node did not answer a control request");
    reply.ParseFromString(**out);
    return reply;
  }
  caf::scoped_actor self{*sys_};
  self->request(node_, std::chrono::seconds(30), control_atom::value, bytes)
      .receive([&](const std::string& r) { reply.ParseFromString(r); },
               [&](const caf::error& e) { reply.set_error(caf::to_string(e)); });
  return reply;
}

msg::ControlReply Runtime::spawn(const std::string& kind, const std::string& name,
                                 const std::map<std::string, std::string>& params) {
  return control(spawn_request(kind, name, params));
}

msg::ControlReply Runtime::connect(const std::string& src, const std::string& dst) {
  return control(connect_request(src, dst));
}

msg::ControlReply Runtime::ls() {
  msg::ControlRequest req;
  req.set_op(msg::ControlRequest::LS);
  return control(req);
}

caf::actor Runtime::shell_of(const std::string& module) {
  COG_CHECK(!opts_.deterministic, "shell_of() is for real-mode runtimes");
  caf::scoped_actor self{*sys_};
  caf::actor shell;
  for (int attempt = 0; attempt < 10000 && !shell; ++attempt) {
    caf::actor loc;
    self->request(node_, caf::infinite, locator_atom::value, query_atom::value)
        .receive([&](caf::actor a) { loc = a; }, [](caf::error&) {});
    if (!loc) continue;
    self->request(loc, caf::infinite, lookup_atom::value, module)
        .receive([&](const std::string&, caf::actor s) { shell = s; }, [](caf::error&) {});
  }
  COG_REQUIRE(shell, module << " never registered at the locator");
  return shell;
}

void Runtime::build(const std::vector<msg::ModuleSpec>& modules, const std::vector<msg::Connection>& connections) {
  for (const auto& m : modules) {
    msg::ControlRequest r;
    r.set_op(msg::ControlRequest::SPAWN);
    *r.mutable_spec() = m;
    const auto rep = control(r);
    COG_REQUIRE(rep.ok(), rep.error());
  }
  for (const auto& c : connections) {
    msg::ControlRequest r;
    r.set_op(msg::ControlRequest::CONNECT);
    *r.mutable_connection() = c;
    const auto rep = control(r);
    COG_REQUIRE(rep.ok(), rep.error());
  }
}

void require_ok(const msg::ControlReply& r, const std::string& what) {
  COG_REQUIRE(r.ok(), what << ": " << r.error());
}

}  // namespace cog::actors
