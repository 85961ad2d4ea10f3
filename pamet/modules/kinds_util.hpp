#pragma once
// Helpers shared by pamet's module kinds (kinds_*.cpp; not a public interface): payload
// builders, inport readers, the services, the kind factory and the proto-module base.
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "actors/module_kind.hpp"
#include "actors/runtime.hpp"
#include "common/check.hpp"
#include "messages/payloads.pb.h"
#include "pamet/age.hpp"
#include "pamet/modules/services.hpp"

namespace cog::pamet {

/// The kinds of each family (kinds_movers.cpp, kinds_controllers.cpp, kinds_actions.cpp,
/// kinds_triggers.cpp, kinds_bodies.cpp); register_pamet_kinds calls them in this order.
void register_mover_kinds(actors::KindRegistry& reg);
void register_controller_kinds(actors::KindRegistry& reg);
void register_action_kinds(actors::KindRegistry& reg);
void register_trigger_kinds(actors::KindRegistry& reg);
void register_body_and_emotion_kinds(actors::KindRegistry& reg);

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
inline Payload activation(double t, double a) {
  msg::Activation m;
  m.set_t(t);
  m.set_a(a);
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

template <class T>
inline std::shared_ptr<T> service(BodyContext& ctx, const char* name) {
  return ctx.services().get<T>(name);
}

template <class B>
inline ModuleKind kind(std::string name, std::string desc, std::function<ModuleDecl(const msg::ModuleSpec&)> declare) {
  return ModuleKind{std::move(name), std::move(desc), std::move(declare),
                    [](const msg::ModuleSpec& s) -> std::unique_ptr<Body> { return std::make_unique<B>(s); }};
}

// ---------------------------------------------------------- proto-modules
// Base of the proto-modules: wakes at wake_days of STATE.age, then calls work() at 1 Hz.
class ProtoBody : public Body {
 public:
  ProtoBody(const msg::ModuleSpec& s, const std::string& table_name)
      : wake_days_(param_double(s, "wake_days", wake_age(default_wake_ages(), table_name))) {}
  void start(BodyContext& ctx) override { age_ = ctx.port("STATE.age"); }
  void on_tick(BodyContext& ctx) override {
    const auto a = values(ctx, age_);
    if (a.empty() || a[0] < wake_days_) {
      ctx.set_status("hibernating until age " + std::to_string(wake_days_) + " d");
      return;
    }
    work(ctx, *service<ModelRegistry>(ctx, kRegistryService), *service<SpawnService>(ctx, kSpawnService));
  }
  virtual void work(BodyContext& ctx, ModelRegistry& reg, SpawnService& sp) = 0;

 protected:
  double wake_days_;
  std::size_t age_ = 0;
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
