#pragma once
// Helpers shared by pamet's module kinds (kinds_*.cpp; not a public interface): payload
// builders, inport readers, control-plane requests, the kind factory and the proto-module
// base.
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "actors/module_kind.hpp"
#include "actors/payload.hpp"
#include "actors/requests.hpp"
#include "common/check.hpp"
#include "messages/payloads.pb.h"
#include "pamet/age.hpp"
#include "pamet/modules/registry.hpp"

namespace cog::pamet {

/// The kinds of each family (kinds_movers.cpp, kinds_controllers.cpp, kinds_actions.cpp,
/// kinds_triggers.cpp, kinds_bodies.cpp); register_pamet_kinds calls them in this order.
void register_mover_kinds(actors::KindRegistry& reg);
void register_controller_kinds(actors::KindRegistry& reg);
void register_action_kinds(actors::KindRegistry& reg);
void register_trigger_kinds(actors::KindRegistry& reg);
void register_body_and_emotion_kinds(actors::KindRegistry& reg);
void register_transform_kinds(actors::KindRegistry& reg);  // kinds_transforms.cpp

namespace kinds_detail {

using actors::Body;
using actors::BodyContext;
using actors::inport;
using actors::ModuleDecl;
using actors::ModuleKind;
using actors::outport;
using actors::param_double;
using actors::param_int;
using actors::param_list;
using actors::param_string;
using actors::Payload;
using actors::type_of;
using actors::vector_type;

inline constexpr double kRecent = 0.03;  // a 50 Hz stream counts as "on" if its last message is this fresh (s)
inline constexpr double kDt = 0.02;      // pamet's 50 Hz loop period (s)

inline std::map<std::string, std::string> child_params(const msg::ModuleSpec& s) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : s.params())
    if (k.rfind("child.", 0) == 0) out[k.substr(6)] = v;
  return out;
}

inline Payload vec(double t, const std::vector<double>& v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return actors::make_payload(std::move(m));
}
inline Payload activation(double t, double a, const std::string& source = {}) {
  msg::Activation m;
  m.set_t(t);
  m.set_a(a);
  if (!source.empty()) m.set_source(source);
  return actors::make_payload(std::move(m));
}
inline Payload model_payload(double t, const std::string& module, std::string bytes, std::uint64_t version) {
  msg::Model m;
  m.set_t(t);
  m.set_module(module);
  m.set_data(std::move(bytes));
  m.set_version(version);
  return actors::make_payload(std::move(m));
}
inline Payload velocity_drive(double t, const std::vector<double>& v) {
  msg::VelocityDrive m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return actors::make_payload(std::move(m));
}

// The latest values of a vector-like inport (empty when nothing arrived yet).
inline std::vector<double> values(BodyContext& ctx, std::size_t port) {
  double t;
  std::vector<double> v;
  if (!actors::payload_values(ctx.latest(port), t, v)) v.clear();
  return v;
}
// The activation on an inport if its last message is recent (a 50 Hz stream is "on").
inline std::optional<double> recent_activation(BodyContext& ctx, std::size_t port) {
  const auto* a = ctx.latest(port).as<msg::Activation>();
  if (!a || a->t() < ctx.now() - kRecent || !std::isfinite(a->a())) return std::nullopt;
  return a->a();
}
inline double first_or_zero(BodyContext& ctx, std::size_t port) {
  const auto v = values(ctx, port);
  return v.empty() || !std::isfinite(v[0]) ? 0.0 : v[0];
}

// A record (ActorRecord, TriggerRecord) takes the model its modeller sent on CTL.model
// when the message names this module and is newer than the record's; a model of another
// dimension, or bytes that do not decode, throw and change nothing. Returns whether it took it.
template <class Record, class Decode>
bool take_model(BodyContext& ctx, std::size_t port, Record& rec, Decode decode) {
  const auto* m = ctx.take(port).template as<msg::Model>();
  if (!m || m->module() != ctx.spec().name() || m->version() <= rec.version) return false;
  auto model = decode(m->data());
  COG_REQUIRE(model.axes.size() == rec.model.axes.size(), ctx.spec().name() << ": a model of another dimension");
  rec.model = std::move(model);
  rec.version = m->version();
  return true;
}

// Reply tags of pamet's control-plane requests (BodyContext::control).
inline constexpr int kRequestTag = 1;  // spawn, connect, exit (Requests)
inline constexpr int kFindTag = 2;     // FIND: a reading of the registry

// The spawn/connect/exit requests a module makes, sent at once through the node's
// control plane. The names pamet gives what it spawns are hashes of what they do, so a
// request repeated (after a restart, or before the registry shows the first) is refused
// as "already exists" and does no harm; other refusals are counted for the status line.
class Requests {
 public:
  void spawn(BodyContext& ctx, const std::string& kind, const std::string& name,
             const std::map<std::string, std::string>& params) {
    ctx.control(actors::spawn_request(kind, name, params), kRequestTag);
  }
  void connect(BodyContext& ctx, const std::string& src, const std::string& dst) {
    ctx.control(actors::connect_request(src, dst), kRequestTag);
  }
  void exit(BodyContext& ctx, const std::string& module) {
    ctx.control(actors::module_request(msg::ControlRequest::EXIT, module), kRequestTag);
  }
  /// Notes a reply to one of them.
  void reply(const msg::ControlReply& r) {
    if (r.ok() || r.error().find("already exists") != std::string::npos ||
        r.error().find("already connected") != std::string::npos)
      return;
    ++refused_;
    last_ = r.error();
  }
  /// "" or "; N requests refused (last: ...)", for the status line.
  std::string summary() const {
    return refused_ ? "; " + std::to_string(refused_) + " requests refused (last: " + last_ + ")" : std::string{};
  }

 private:
  int refused_ = 0;
  std::string last_;
};

template <class B>
inline ModuleKind kind(std::string name, std::string desc, std::function<ModuleDecl(const msg::ModuleSpec&)> declare) {
  return ModuleKind{std::move(name), std::move(desc), std::move(declare),
                    [](const msg::ModuleSpec& s) -> std::unique_ptr<Body> { return std::make_unique<B>(s); }};
}

// ---------------------------------------------------------- proto-modules
// Base of the proto-modules: wakes at wake_days of STATE.age, then once a second reads
// the registry from sok space (FIND of the run-time modules under find_prefix()) and
// calls work() with it; work() spawns and connects through requests().
class ProtoBody : public Body {
 public:
  /// with_params: whether work() needs what the modules keep in parameter memory (models,
  /// activity) or only what their spawn parameters say (which modellers and controllers exist).
  ProtoBody(const msg::ModuleSpec& s, const std::string& table_name, std::string find_prefix = "_", bool with_params = true)
      : wake_days_(param_double(s, "wake_days", wake_age(default_wake_ages(), table_name))),
        find_prefix_(std::move(find_prefix)), with_params_(with_params) {}
  void start(BodyContext& ctx) override { age_ = ctx.port("STATE.age"); }
  void on_tick(BodyContext& ctx) override {
    const auto a = values(ctx, age_);
    if (a.empty() || a[0] < wake_days_) {
      ctx.set_status("hibernating until age " + std::to_string(wake_days_) + " d");
      return;
    }
    if (asking_) return;  // the last reading is still on its way
    asking_ = true;
    // Memory read before and unchanged since is left out (known_params; the cache has it).
    auto find = with_params_ ? find_request(find_prefix_, cache_) : find_request(find_prefix_);
    find.set_with_params(with_params_);
    ctx.control(find, kFindTag);
  }
  void on_reply(BodyContext& ctx, int tag, const msg::ControlReply& r) override {
    if (tag != kFindTag) {
      req_.reply(r);
      return;
    }
    asking_ = false;
    if (!r.ok()) {
      ctx.set_status("cannot read the registry: " + r.error());
      return;
    }
    auto reg = registry_of(r, nullptr, &cache_);
    work(ctx, reg);
  }
  /// Acts on a fresh reading of the registry (a copy: work may note what it asked for).
  virtual void work(BodyContext& ctx, ModelRegistry& reg) = 0;

 protected:
  Requests& requests() { return req_; }
  double wake_days_;
  std::size_t age_ = 0;

 private:
  std::string find_prefix_;
  bool with_params_;
  bool asking_ = false;
  Requests req_;
  RecordCache cache_;
};

inline ModuleDecl declare_proto(const msg::ModuleSpec& s, const std::string& table_name) {
  COG_REQUIRE(param_double(s, "wake_days", wake_age(default_wake_ages(), table_name)) >= 0,
              s.name() << ": wake_days must be >= 0");
  ModuleDecl d;
  d.ports.push_back(inport("STATE.age", vector_type(1)));
  d.rate_hz = 1;
  return d;
}

}  // namespace kinds_detail
}  // namespace cog::pamet
