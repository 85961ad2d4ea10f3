#include "pamet/modules/kinds.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "actors/runtime.hpp"
#include "common/check.hpp"
#include "common/hash.hpp"
#include "messages/payloads.pb.h"
#include "pamet/actor.hpp"
#include "pamet/age.hpp"
#include "pamet/controller.hpp"
#include "pamet/emotion.hpp"
#include "pamet/modules/finger_body.hpp"
#include "pamet/modules/services.hpp"
#include "pamet/mover.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

using actors::Body;
using actors::BodyContext;
using actors::inport;
using actors::ModuleDecl;
using actors::ModuleKind;
using actors::outport;
using actors::param_double;
using actors::param_int;
using actors::param_string;
using actors::Payload;
using actors::type_of;
using actors::vector_type;

constexpr double kRecent = 0.03;  // a 50 Hz stream counts as "on" if its last message is this fresh (s)
constexpr double kDt = 0.02;      // pamet's 50 Hz loop period (s)

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep))
    if (!cur.empty()) out.push_back(cur);
  return out;
}

std::map<std::string, std::string> child_params(const msg::ModuleSpec& s) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : s.params())
    if (k.rfind("child.", 0) == 0) out[k.substr(6)] = v;
  return out;
}

Payload vec(double t, const std::vector<double>& v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return actors::make_payload(std::move(m));
}
Payload activation(double t, double a) {
  msg::Activation m;
  m.set_t(t);
  m.set_a(a);
  return actors::make_payload(std::move(m));
}
Payload velocity_drive(double t, const std::vector<double>& v) {
  msg::VelocityDrive m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return actors::make_payload(std::move(m));
}

// The latest values of a vector-like inport (empty when nothing arrived yet).
std::vector<double> values(BodyContext& ctx, std::size_t port) {
  double t;
  std::vector<double> v;
  if (!actors::payload_values(ctx.latest(port), t, v)) v.clear();
  return v;
}
// The activation on an inport if its last message is recent (a 50 Hz stream is "on").
std::optional<double> recent_activation(BodyContext& ctx, std::size_t port) {
  const auto* a = ctx.latest(port).as<msg::Activation>();
  if (!a || a->t() < ctx.now() - kRecent || !std::isfinite(a->a())) return std::nullopt;
  return a->a();
}
double first_or_zero(BodyContext& ctx, std::size_t port) {
  const auto v = values(ctx, port);
  return v.empty() || !std::isfinite(v[0]) ? 0.0 : v[0];
}

template <class T>
std::shared_ptr<T> service(BodyContext& ctx, const char* name) {
  return ctx.services().get<T>(name);
}

template <class B>
ModuleKind kind(std::string name, std::string desc, std::function<ModuleDecl(const msg::ModuleSpec&)> declare) {
  return ModuleKind{std::move(name), std::move(desc), std::move(declare),
                    [](const msg::ModuleSpec& s) -> std::unique_ptr<Body> { return std::make_unique<B>(s); }};
}

// ------------------------------------------------------------------ movers
MoverGroupParams group_params(const msg::ModuleSpec& s) {
  const auto g = param_string(s, "group", "right_arm");
  MoverGroupParams p;
  if (g == "right_arm") p = right_arm_group();
  else if (g == "hand") p = hand_group();
  else if (g == "finger") p = make_mover_group("finger", {"Finger"}, {{"curl", {-0.6}}, {"extend", {0.6}}});
  else COG_REQUIRE(false, s.name() << ": unknown mover group '" << g << "' (right_arm, hand, finger)");
  p.base_rate = param_double(s, "base_rate", p.base_rate);
  p.stiffness = param_double(s, "stiffness", p.stiffness);
  p.velocity_scale = param_double(s, "velocity_scale", p.velocity_scale);
  validate(p);
  return p;
}

// Index of each group muscle in the MaskedCommand (meso's muscle order; finger: 0).
std::vector<int> muscle_slots(const MoverGroupParams& p, int& total) {
  std::vector<int> slots;
  if (p.group == "finger") {
    total = 1;
    return {0};
  }
  // meso's muscle order (meso/cog_body.hpp cog_muscle_names()), kept here so the modules
  // do not link the muscle model.
  static const std::vector<std::string> names = {"ShA",  "ShB",  "ShC",  "El",   "WrA",  "WrB",
                                                 "Biceps", "Paddle", "Thumb", "HipA", "HipB", "Yoke",
                                                 "LShA", "LShB", "LShC", "LEl", "LWrA", "LWrB"};
  total = static_cast<int>(names.size());
  for (const auto& m : p.muscles) {
    const auto it = std::find(names.begin(), names.end(), m);
    COG_CHECK(it != names.end(), "muscle " << m << " not in meso's order");
    slots.push_back(static_cast<int>(it - names.begin()));
  }
  return slots;
}

class MoversBody : public Body {
 public:
  explicit MoversBody(const msg::ModuleSpec& s) : p_(group_params(s)), slots_(muscle_slots(p_, total_)) {}
  void start(BodyContext& ctx) override {
    st_ = init_mover_group(p_);
    if (!ctx.params().empty()) load_into(st_, ctx.params(), mover_group_state_from_bytes);
    for (const auto& m : p_.movers) {
      act_.push_back(ctx.port("ACT." + m.name));
      aout_.push_back(ctx.port("AOUT." + m.name));
    }
    cmd_ = ctx.port("CMD.muscles");
    scale_ = ctx.port("CTL.rate_scale");
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port != scale_) return;
    const auto v = values(ctx, scale_);
    ctx.take(scale_);
    if (v.size() == 1 && std::isfinite(v[0]) && v[0] >= 0 && v[0] <= 1) st_.rate_scale = v[0];
  }
  void on_tick(BodyContext& ctx) override {
    std::vector<std::optional<double>> ext(p_.movers.size());
    for (std::size_t i = 0; i < ext.size(); ++i) ext[i] = recent_activation(ctx, act_[i]);
    const auto out = step_mover_group(p_, st_, ext, kDt, ctx.rng());
    const double t = ctx.now();
    if (out.active >= 0) {
      ctx.emit(aout_[static_cast<std::size_t>(out.active)], activation(t, out.activation));
      msg::MaskedCommand c;
      c.set_t(t);
      std::vector<double> v(static_cast<std::size_t>(total_), 0.0), k(static_cast<std::size_t>(total_), 0.0);
      std::uint64_t mask = 0;
      for (std::size_t j = 0; j < slots_.size(); ++j)
        if (out.command.mask >> j & 1u) {
          mask |= std::uint64_t{1} << slots_[j];
          v[static_cast<std::size_t>(slots_[j])] = out.command.velocity[j];
          k[static_cast<std::size_t>(slots_[j])] = out.command.stiffness[j];
        }
      c.set_mask(mask);
      c.mutable_velocity()->Add(v.begin(), v.end());
      c.mutable_stiffness()->Add(k.begin(), k.end());
      ctx.emit(cmd_, actors::make_payload(std::move(c)));
    }
    if (++ticks_ % 50 == 0) ctx.save_params(to_bytes(st_));
    if (out.active != last_) {
      ctx.set_status(out.active < 0 ? "idle"
                                    : "active=" + p_.movers[static_cast<std::size_t>(out.active)].name +
                                          (out.spontaneous ? " (spontaneous)" : " (external)"));
      last_ = out.active;
    }
  }

 private:
  MoverGroupParams p_;
  int total_ = 0;
  std::vector<int> slots_;
  MoverGroupState st_;
  std::vector<std::size_t> act_, aout_;
  std::size_t cmd_ = 0, scale_ = 0;
  long ticks_ = 0;
  int last_ = -2;
};

ModuleDecl declare_movers(const msg::ModuleSpec& s) {
  const auto p = group_params(s);
  ModuleDecl d;
  for (const auto& m : p.movers) {
    d.ports.push_back(inport("ACT." + m.name, type_of("cog.msg.Activation")));
    d.ports.push_back(outport("AOUT." + m.name, type_of("cog.msg.Activation")));
  }
  d.ports.push_back(outport("CMD.muscles", type_of("cog.msg.MaskedCommand")));
  d.ports.push_back(inport("CTL.rate_scale", vector_type(1)));
  d.rate_hz = 50;
  return d;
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

ModuleDecl declare_proto(const msg::ModuleSpec& s, const std::string& table_name) {
  COG_REQUIRE(param_double(s, "wake_days", wake_age(default_wake_ages(), table_name)) >= 0,
              s.name() << ": wake_days must be >= 0");
  ModuleDecl d;
  d.ports.push_back(inport("STATE.age", vector_type(1)));
  d.rate_hz = 1;
  return d;
}

// movers=MODULE:GROUP,...  states=MODULE:PORT,...
class ProtoMoverModellerBody : public ProtoBody {
 public:
  explicit ProtoMoverModellerBody(const msg::ModuleSpec& s) : ProtoBody(s, "proto-mover-modeller"), spec_(s) {}
  void work(BodyContext& ctx, ModelRegistry&, SpawnService& sp) override {
    if (done_ || ctx.params() == "spawned") {
      done_ = true;
      return;
    }
    int n = 0;
    for (const auto& st : split(param_string(spec_, "states", ""), ','))
      for (const auto& mg : split(param_string(spec_, "movers", ""), ',')) {
        const auto colon = mg.find(':');
        msg::ModuleSpec gs;
        (*gs.mutable_params())["group"] = mg.substr(colon + 1);
        const auto module = mg.substr(0, colon);
        for (const auto& m : group_params(gs).movers) {
          const auto name = hashed_name(prefix::kMoverModeller, mover_modeller_description(m.name, st));
          auto params = child_params(spec_);
          params["mover"] = m.name;
          params["mover_module"] = module;
          params["state"] = st;
          sp.spawn("pamet/mover-modeller", name, params);
          sp.connect(module + ":AOUT." + m.name, name + ":ACT.mover");
          sp.connect(st, name + ":STATE.in");
          ++n;
        }
      }
    ctx.save_params("spawned");
    done_ = true;
    ctx.set_status("spawned " + std::to_string(n) + " mover modellers");
  }

 private:
  msg::ModuleSpec spec_;
  bool done_ = false;
};

ModuleDecl declare_proto_mover_modeller(const msg::ModuleSpec& s) {
  auto d = declare_proto(s, "proto-mover-modeller");
  for (const auto& mg : split(param_string(s, "movers", ""), ',')) {
    const auto colon = mg.find(':');
    COG_REQUIRE(colon != std::string::npos && colon > 0, s.name() << ": movers entries are MODULE:GROUP, got '" << mg << "'");
    msg::ModuleSpec gs;
    gs.set_name(s.name());
    (*gs.mutable_params())["group"] = mg.substr(colon + 1);
    group_params(gs);
  }
  for (const auto& st : split(param_string(s, "states", ""), ',')) actors::split_port_ref(st);
  COG_REQUIRE(!split(param_string(s, "movers", ""), ',').empty() && !split(param_string(s, "states", ""), ',').empty(),
              s.name() << ": needs movers=MODULE:GROUP,... and states=MODULE:PORT,...");
  return d;
}

// ---------------------------------------------------------- mover modeller
MoverModellerParams mover_modeller_params(const msg::ModuleSpec& s) {
  MoverModellerParams p;
  p.batch_s = param_double(s, "batch_s", p.batch_s);
  p.max_batches = static_cast<int>(param_int(s, "max_batches", p.max_batches));
  p.r2_threshold = param_double(s, "r2_threshold", p.r2_threshold);
  validate(p);
  return p;
}

class MoverModellerBody : public Body {
 public:
  explicit MoverModellerBody(const msg::ModuleSpec& s)
      : p_(mover_modeller_params(s)),
        mover_(param_string(s, "mover", "")),
        module_(param_string(s, "mover_module", "")),
        state_(param_string(s, "state", "")) {}
  void start(BodyContext& ctx) override {
    act_ = ctx.port("ACT.mover");
    in_ = ctx.port("STATE.in");
    auto& reg = *service<ModelRegistry>(ctx, kRegistryService);
    auto& d = reg.mover_diag[ctx.spec().name()];
    d.mover = mover_;
    d.state_ref = state_;
    if (!ctx.params().empty()) {  // a model found before a restart: register it again
      const auto m = mover_model_from_bytes(ctx.params());
      reg.movers[ctx.spec().name()] = RegisteredMover{m, ctx.spec().name(), module_, state_};
      done_ = true;
      d.found = true;
    }
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port != in_ || done_) return;
    const auto s = values(ctx, in_);
    ctx.take(in_);
    if (s.empty()) return;
    if (!record_mover_sample(p_, st_, recent_activation(ctx, act_), s)) return;
    auto& reg = *service<ModelRegistry>(ctx, kRegistryService);
    auto& d = reg.mover_diag[ctx.spec().name()];
    d.r2 = regress_mover(p_, st_.episodes).r2;
    ++d.batches;
    auto episodes = st_.episodes;
    const auto r = analyse_mover_batch(p_, st_, mover_, state_);
    if (r.model) {
      d.episodes = std::move(episodes);
      reg.movers[ctx.spec().name()] = RegisteredMover{*r.model, ctx.spec().name(), module_, state_};
      reg.log(ctx.now(), "mover-model", ctx.spec().name(), mover_ + " on " + state_);
      ctx.save_params(to_bytes(*r.model));
      d.found = done_ = true;
      ctx.set_status("model registered");
    } else if (r.give_up) {
      d.gave_up = done_ = true;
      reg.log(ctx.now(), "mover-gave-up", ctx.spec().name(), mover_ + " on " + state_);
      service<SpawnService>(ctx, kSpawnService)->exit(ctx.spec().name());
    } else {
      ctx.set_status("no model after " + std::to_string(st_.batches_tried) + " batches");
    }
  }

 private:
  MoverModellerParams p_;
  std::string mover_, module_, state_;
  MoverModellerState st_;
  std::size_t act_ = 0, in_ = 0;
  bool done_ = false;
};

ModuleDecl declare_mover_modeller(const msg::ModuleSpec& s) {
  mover_modeller_params(s);
  COG_REQUIRE(!param_string(s, "mover", "").empty() && !param_string(s, "state", "").empty(),
              s.name() << ": needs mover= and state=");
  ModuleDecl d;
  d.ports.push_back(inport("ACT.mover", type_of("cog.msg.Activation")));
  d.ports.push_back(inport("STATE.in", vector_type(0)));
  return d;
}

// --------------------------------------------------------- proto-controller
class ProtoControllerBody : public ProtoBody {
 public:
  explicit ProtoControllerBody(const msg::ModuleSpec& s)
      : ProtoBody(s, "proto-controller"), spec_(s), settle_s_(param_double(s, "settle_s", 300.0)) {}
  void work(BodyContext& ctx, ModelRegistry& reg, SpawnService& sp) override {
    double last_model_t = -1e300;
    for (const auto& e : reg.events)
      if (e.what == "mover-model") last_model_t = std::max(last_model_t, e.t);
    // Wait until every mover modeller has finished (a model or gave up), or settle_s
    // has passed since the last model, so a controller covers a whole group at once.
    bool all_done = !reg.mover_diag.empty();
    for (const auto& [n, d] : reg.mover_diag) all_done = all_done && (d.found || d.gave_up);
    if (reg.movers.empty() || (!all_done && ctx.now() - last_model_t < settle_s_)) return;
    std::vector<const RegisteredMover*> rm;
    std::vector<MoverModel> models;
    for (const auto& [n, m] : reg.movers) {
      rm.push_back(&m);
      models.push_back(m.model);
    }
    for (const auto& g : group_mover_models(models)) {
      std::vector<std::string> ids;
      for (auto i : g) ids.push_back(rm[i]->mover_module + "/" + rm[i]->model.mover);
      std::sort(ids.begin(), ids.end());
      // A controller over exactly this group exists: nothing to do. Controllers over part
      // of it (made before the rest of its models arrived) are replaced by one over all.
      bool exact = false;
      std::vector<std::string> retire;
      for (const auto& [cn, c] : reg.controllers) {
        auto cm = c.movers;
        std::sort(cm.begin(), cm.end());
        if (cm == ids) exact = true;
        else if (std::includes(ids.begin(), ids.end(), cm.begin(), cm.end())) retire.push_back(cn);
      }
      if (exact) continue;
      std::string csv;
      for (const auto& id : ids) csv += (csv.empty() ? "" : ",") + id;
      const auto& state = rm[g[0]]->state_ref;
      const auto name = hashed_name(prefix::kController, controller_description(state, csv));
      auto params = child_params(spec_);
      std::string hex;
      for (auto i : g) hex += (hex.empty() ? "" : ",") + to_hex(to_bytes(rm[i]->model));
      params["models"] = hex;
      params["state"] = state;
      for (const auto& old : retire) {
        sp.exit(old);
        reg.controllers.erase(old);
        reg.log(ctx.now(), "controller-retired", old, "replaced by " + name);
      }
      sp.spawn("pamet/controller", name, params);
      std::vector<bool> axes(models[g[0]].axes.size(), false);
      std::vector<std::string> movers;
      for (std::size_t k = 0; k < g.size(); ++k) {
        const auto* r = rm[g[k]];
        sp.connect(name + ":ACT." + std::to_string(k), r->mover_module + ":ACT." + r->model.mover);
        movers.push_back(r->mover_module + "/" + r->model.mover);
        for (std::size_t a = 0; a < axes.size(); ++a) axes[a] = axes[a] || r->model.axes[a];
      }
      for (auto& [an, a] : reg.actors)  // actors of a retired controller drive the new one
        if (std::find(retire.begin(), retire.end(), a.controller) != retire.end() && !a.expired) {
          sp.connect(an + ":VEL.out", name + ":VEL.in");
          a.controller = name;
        }
      reg.controllers[name] = ModelRegistry::Controller{state, movers, axes};
      reg.log(ctx.now(), "controller", name, state + " with " + std::to_string(g.size()) + " movers");
    }
    ctx.set_status(std::to_string(reg.controllers.size()) + " controllers");
  }

 private:
  msg::ModuleSpec spec_;
  double settle_s_;
};

// --------------------------------------------------------------- controller
std::vector<MoverModel> decode_models(const msg::ModuleSpec& s) {
  std::vector<MoverModel> out;
  for (const auto& h : split(param_string(s, "models", ""), ',')) out.push_back(mover_model_from_bytes(from_hex(h)));
  COG_REQUIRE(!out.empty(), s.name() << ": a controller needs models=HEX,...");
  return out;
}

class ControllerBody : public Body {
 public:
  explicit ControllerBody(const msg::ModuleSpec& s)
      : p_(make_controller(decode_models(s))), timeout_(param_double(s, "silence_s", 0.06)) {}
  void start(BodyContext& ctx) override {
    vel_ = ctx.port("VEL.in");
    for (std::size_t i = 0; i < p_.models.size(); ++i) out_.push_back(ctx.port("ACT." + std::to_string(i)));
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    if (port != vel_ || !actors::payload_values(ctx.take(port), t, v) || v.size() != p_.axes.size()) return;
    const auto c = control(p_, v);
    if (last_ >= 0 && last_ != c.mover) ctx.emit(out_[static_cast<std::size_t>(last_)], activation(ctx.now(), 0.0));
    last_ = c.mover;
    last_t_ = ctx.now();
    if (c.mover >= 0) ctx.emit(out_[static_cast<std::size_t>(c.mover)], activation(ctx.now(), c.activation));
  }
  void on_tick(BodyContext& ctx) override {
    // §5.3.2: an outport that goes silent sends 0.0 as its last value.
    if (last_ >= 0 && ctx.now() - last_t_ > timeout_) {
      ctx.emit(out_[static_cast<std::size_t>(last_)], activation(ctx.now(), 0.0));
      last_ = -1;
    }
  }

 private:
  ControllerParams p_;
  double timeout_;
  std::size_t vel_ = 0;
  std::vector<std::size_t> out_;
  int last_ = -1;
  double last_t_ = 0;
};

ModuleDecl declare_controller(const msg::ModuleSpec& s) {
  const auto p = make_controller(decode_models(s));
  ModuleDecl d;
  d.ports.push_back(inport("VEL.in", type_of("cog.msg.VelocityDrive", static_cast<std::uint32_t>(p.axes.size())),
                           "grab", {{"timeout", std::to_string(param_double(s, "grab_s", 0.06))}}));
  for (std::size_t i = 0; i < p.models.size(); ++i)
    d.ports.push_back(outport("ACT." + std::to_string(i), type_of("cog.msg.Activation")));
  d.rate_hz = 50;
  return d;
}

// ----------------------------------------------------- proto-action-modeller
// For each controlled state: a _PCMod/ position-constant modeller, and a _PPMod/
// position-parameter modeller per candidate goal state in goals=MODULE:PORT,... (§6.2:
// "drive the controllable parameter to match another state value").
class ProtoActionModellerBody : public ProtoBody {
 public:
  explicit ProtoActionModellerBody(const msg::ModuleSpec& s)
      : ProtoBody(s, "proto-action-modeller"), spec_(s), goals_(split(param_string(s, "goals", ""), ',')),
        constant_(param_int(s, "position_constant", 1) != 0) {}
  void work(BodyContext& ctx, ModelRegistry& reg, SpawnService& sp) override {
    const auto reward = param_string(spec_, "reward", "emo/happy:STATE.reward");
    for (const auto& [cn, c] : reg.controllers) {
      if (constant_ && !reg.action_modelled_states.count(c.state_ref)) {
        const auto name = hashed_name(prefix::kPositionConstantModeller,
                                      action_description("position-constant-modeller", c.state_ref, "", 0));
        spawn(sp, name, cn, c.state_ref, "", reward);
        reg.action_modelled_states.insert(c.state_ref);
        reg.log(ctx.now(), "action-modeller", name, c.state_ref);
      }
      for (const auto& g : goals_) {
        const auto key = c.state_ref + "|" + g;
        if (g == c.state_ref || reg.action_modelled_pairs.count(key)) continue;
        const auto name = hashed_name(prefix::kPositionParameterModeller,
                                      action_description("position-parameter-modeller", c.state_ref, g, 0));
        spawn(sp, name, cn, c.state_ref, g, reward);
        reg.action_modelled_pairs.insert(key);
        reg.log(ctx.now(), "action-modeller", name, c.state_ref + " to " + g);
      }
    }
  }

 private:
  void spawn(SpawnService& sp, const std::string& name, const std::string& controller, const std::string& state,
             const std::string& goal, const std::string& reward) {
    auto params = child_params(spec_);
    params["state"] = state;
    params["controller"] = controller;
    if (!goal.empty()) params["goal"] = goal;
    sp.spawn("pamet/action-modeller", name, params);
    sp.connect(state, name + ":STATE.in");
    if (!goal.empty()) sp.connect(goal, name + ":STATE.goal");
    sp.connect(reward, name + ":STATE.reward");
  }
  msg::ModuleSpec spec_;
  std::vector<std::string> goals_;
  bool constant_;
};

ModuleDecl declare_proto_action_modeller(const msg::ModuleSpec& s) {
  auto d = declare_proto(s, "proto-action-modeller");
  for (const auto& g : split(param_string(s, "goals", ""), ',')) {
    const auto colon = g.rfind(':');
    COG_REQUIRE(colon != std::string::npos && colon > 0 && colon + 1 < g.size(),
                s.name() << ": goals entries are MODULE:PORT, got '" << g << "'");
  }
  const auto pc = param_int(s, "position_constant", 1);
  COG_REQUIRE(pc == 0 || pc == 1, s.name() << ": position_constant must be 0 or 1");
  return d;
}

// ----------------------------------------------------------- action modeller
ActionModellerParams action_params(const msg::ModuleSpec& s) {
  ActionModellerParams p;
  p.batch_s = param_double(s, "batch_s", p.batch_s);
  p.window_s = param_double(s, "window_s", p.window_s);
  p.reward.rise_threshold = param_double(s, "rise_threshold", p.reward.rise_threshold);
  p.var_floor = param_double(s, "var_floor", p.var_floor);
  p.merge_sigma = param_double(s, "merge_sigma", p.merge_sigma);
  validate(p);
  return p;
}

// The model restricted to the axes the controller can move (Gaussians re-indexed).
std::optional<ActionModel> restrict_axes(const ActionModel& m, const std::vector<bool>& controllable) {
  ActionModel out = m;
  out.rewarded = {};
  out.unrewarded = {};
  std::size_t k = 0;
  for (std::size_t a = 0; a < m.axes.size(); ++a) {
    if (!m.axes[a]) continue;
    if (a < controllable.size() && controllable[a]) {
      out.rewarded.mean.push_back(m.rewarded.mean[k]);
      out.rewarded.var.push_back(m.rewarded.var[k]);
      out.unrewarded.mean.push_back(m.unrewarded.mean[k]);
      out.unrewarded.var.push_back(m.unrewarded.var[k]);
    } else {
      out.axes[a] = false;
    }
    ++k;
  }
  if (out.rewarded.mean.empty()) return std::nullopt;
  return out;
}

// Position-constant (no goal=) or position-parameter (goal=MODULE:PORT, STATE.goal) modeller.
class ActionModellerBody : public Body {
 public:
  explicit ActionModellerBody(const msg::ModuleSpec& s)
      : spec_(s), p_(action_params(s)), state_(param_string(s, "state", "")),
        controller_(param_string(s, "controller", "")), goal_(param_string(s, "goal", "")) {}
  void start(BodyContext& ctx) override {
    in_ = ctx.port("STATE.in");
    rew_ = ctx.port("STATE.reward");
    if (!goal_.empty()) goal_in_ = ctx.port("STATE.goal");
    if (!ctx.params().empty()) load_into(st_, ctx.params(), action_modeller_state_from_bytes);
  }
  std::string actor_name(std::uint32_t id) const {
    if (goal_.empty())
      return hashed_name(prefix::kPositionConstantActor, action_description("position-constant", state_, "", id));
    return hashed_name(prefix::kPositionParameterActor, action_description("position-parameter", state_, goal_, id));
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port != in_) return;
    const auto s = values(ctx, in_);
    ctx.take(in_);
    if (s.empty()) return;
    std::vector<double> g;
    if (!goal_.empty()) {
      g = values(ctx, goal_in_);
      if (g.empty()) return;  // no goal value yet
      if (g.size() != s.size()) {
        ctx.set_status("goal has " + std::to_string(g.size()) + " axes, state " + std::to_string(s.size()) +
                       ": not modelled");
        return;
      }
    }
    if (!record_action_sample(p_, b_, s, g, first_or_zero(ctx, rew_))) return;
    const auto an = goal_.empty() ? analyse_position_constant(p_, b_.s, b_.r, state_)
                                  : analyse_position_parameter(p_, b_.s, b_.g, b_.r, state_, goal_);
    b_ = {};
    auto& reg = *service<ModelRegistry>(ctx, kRegistryService);
    ++batches_;
    if (!an.model) {
      ctx.set_status(std::to_string(batches_) + " batches, " + std::to_string(st_.models.size()) + " models");
      return;
    }
    // The controller of this state now (a controller may have been replaced since spawn);
    // the model keeps only the axes it can move.
    std::vector<bool> controllable;
    for (const auto& [cn, c] : reg.controllers)
      if (c.state_ref == state_) {
        controller_ = cn;
        controllable.resize(c.axes.size(), false);
        for (std::size_t a = 0; a < c.axes.size(); ++a) controllable[a] = controllable[a] || c.axes[a];
      }
    const auto m = restrict_axes(*an.model, controllable);
    if (!m) return;
    const auto d = incorporate(p_, st_, *m);
    const auto name = actor_name(d.id);
    if (d.merged) {
      auto& a = reg.actors[name];
      a.model = st_.models[d.index];
      ++a.version;
      reg.log(ctx.now(), "action-merge", name, "");
    } else {
      auto params = child_params(spec_);
      params["model"] = to_hex(to_bytes(*m));
      params["state"] = state_;
      params["controller"] = controller_;
      auto& sp = *service<SpawnService>(ctx, kSpawnService);
      sp.spawn("pamet/actor", name, params);
      sp.connect(state_, name + ":STATE.in");
      if (!goal_.empty()) sp.connect(goal_, name + ":STATE.goal");
      sp.connect(name + ":VEL.out", controller_ + ":VEL.in");
      auto& a = reg.actors[name];
      a.model = *m;
      a.state_ref = state_;
      a.goal_ref = goal_;
      a.controller = controller_;
      reg.log(ctx.now(), "action-model", name, goal_.empty() ? state_ : state_ + " to " + goal_);
    }
    ctx.save_params(to_bytes(st_));
    ctx.set_status(std::to_string(batches_) + " batches, " + std::to_string(st_.models.size()) + " models");
  }

 private:
  msg::ModuleSpec spec_;
  ActionModellerParams p_;
  std::string state_, controller_, goal_;
  ActionModellerState st_;
  ActionBatch b_;
  std::size_t in_ = 0, rew_ = 0, goal_in_ = 0;
  int batches_ = 0;
};

ModuleDecl declare_action_modeller(const msg::ModuleSpec& s) {
  action_params(s);
  COG_REQUIRE(!param_string(s, "state", "").empty() && !param_string(s, "controller", "").empty(),
              s.name() << ": needs state= and controller=");
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", vector_type(0)));
  d.ports.push_back(inport("STATE.reward", vector_type(1)));
  if (!param_string(s, "goal", "").empty()) d.ports.push_back(inport("STATE.goal", vector_type(0)));
  return d;
}

// -------------------------------------------------------------------- actor
ActorParams actor_params(const msg::ModuleSpec& s) {
  ActorParams p;
  p.initial_rate = param_double(s, "initial_rate", p.initial_rate);
  p.rate_decay_s = param_double(s, "rate_decay_s", p.rate_decay_s);
  p.deadline_s = param_double(s, "deadline_s", p.deadline_s);
  p.timeout_s = param_double(s, "timeout_s", p.timeout_s);
  p.threshold = param_double(s, "threshold", p.threshold);
  p.gain = param_double(s, "gain", p.gain);
  p.max_speed = param_double(s, "max_speed", p.max_speed);
  validate(p);
  return p;
}

class ActorBody : public Body {
 public:
  explicit ActorBody(const msg::ModuleSpec& s)
      : p_(actor_params(s)), m_(action_model_from_bytes(from_hex(param_string(s, "model", "")))) {}
  void start(BodyContext& ctx) override {
    in_ = ctx.port("STATE.in");
    act_ = ctx.port("ACT.in");
    vel_ = ctx.port("VEL.out");
    aout_ = ctx.port("AOUT.active");
    if (m_.kind == ActionKind::kPositionParameter) goal_ = ctx.port("STATE.goal");
    st_ = init_actor(ctx.now());
    if (!ctx.params().empty()) load_into(st_, ctx.params(), actor_state_from_bytes);
    // Restored from a checkpoint (the registry is new): register the model again.
    auto& entry = service<ModelRegistry>(ctx, kRegistryService)->actors[ctx.spec().name()];
    if (entry.model.axes.empty()) {
      entry.model = m_;
      entry.state_ref = param_string(ctx.spec(), "state", m_.state);
      entry.goal_ref = m_.goal_state;
      entry.controller = param_string(ctx.spec(), "controller", "");
    }
  }
  void on_tick(BodyContext& ctx) override {
    if (st_.expired) return;
    auto& reg = *service<ModelRegistry>(ctx, kRegistryService);
    auto& entry = reg.actors[ctx.spec().name()];
    if (entry.version != version_) {
      if (version_ != 0 && !entry.model.axes.empty()) m_ = entry.model;
      version_ = entry.version;
    }
    const auto s = values(ctx, in_);
    if (s.size() != m_.axes.size()) return;
    std::vector<double> g;  // s_g of a position-parameter actor
    if (m_.kind == ActionKind::kPositionParameter) {
      g = values(ctx, goal_);
      bool finite = true;
      for (double x : g) finite = finite && std::isfinite(x);
      if (g.size() != m_.axes.size() || !finite) return;
    }
    const bool external = recent_activation(ctx, act_).has_value();
    const auto out = step_actor(p_, m_, st_, ctx.now(), kDt, s, g, external, ctx.rng());
    if (out.expired) {
      entry.expired = true;
      entry.active = false;
      reg.log(ctx.now(), "actor-expired", ctx.spec().name());
      service<SpawnService>(ctx, kSpawnService)->exit(ctx.spec().name());
      return;
    }
    if (out.active) {
      ctx.emit(vel_, velocity_drive(ctx.now(), out.velocity));
      ctx.emit(aout_, activation(ctx.now(), 1.0));
    }
    if (out.active && !entry.active) {
      entry.onset_t = ctx.now();
      ++entry.activations;
    }
    if (!out.active && entry.active) entry.end_t = ctx.now();
    entry.active = out.active;
    if (++ticks_ % 50 == 0) ctx.save_params(to_bytes(st_));
    ctx.set_status(std::string(out.active ? "active" : "idle") + (st_.proven ? ", proven" : ""));
  }

 private:
  ActorParams p_;
  ActionModel m_;
  ActorState st_;
  std::uint64_t version_ = 0;
  std::size_t in_ = 0, act_ = 0, vel_ = 0, aout_ = 0, goal_ = 0;
  long ticks_ = 0;
};

ModuleDecl declare_actor(const msg::ModuleSpec& s) {
  actor_params(s);
  const auto m = action_model_from_bytes(from_hex(param_string(s, "model", "")));
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", vector_type(static_cast<std::uint32_t>(m.axes.size()))));
  if (m.kind == ActionKind::kPositionParameter)
    d.ports.push_back(inport("STATE.goal", vector_type(static_cast<std::uint32_t>(m.axes.size()))));
  d.ports.push_back(inport("ACT.in", type_of("cog.msg.Activation")));
  d.ports.push_back(outport("VEL.out", type_of("cog.msg.VelocityDrive", static_cast<std::uint32_t>(m.axes.size()))));
  d.ports.push_back(outport("AOUT.active", type_of("cog.msg.Activation")));
  d.rate_hz = 50;
  return d;
}

// ---------------------------------------------------- proto-trigger-modeller
class ProtoTriggerModellerBody : public ProtoBody {
 public:
  explicit ProtoTriggerModellerBody(const msg::ModuleSpec& s) : ProtoBody(s, "proto-trigger-modeller"), spec_(s) {}
  void work(BodyContext& ctx, ModelRegistry& reg, SpawnService& sp) override {
    const auto reward = param_string(spec_, "reward", "emo/happy:STATE.reward");
    for (const auto& [an, a] : reg.actors) {
      if (a.expired) continue;
      for (const auto& stim : split(param_string(spec_, "stimuli", ""), ',')) {
        const auto key = an + "|" + stim;
        if (reg.trigger_modelled.count(key)) continue;
        const auto name = hashed_name(prefix::kPositionTriggerModeller, trigger_description(stim, an, 0));
        auto params = child_params(spec_);
        params["stimulus"] = stim;
        params["actor"] = an;
        sp.spawn("pamet/trigger-modeller", name, params);
        sp.connect(stim, name + ":STATE.in");
        sp.connect(an + ":AOUT.active", name + ":ACT.actor");
        sp.connect(reward, name + ":STATE.reward");
        reg.trigger_modelled.insert(key);
        reg.log(ctx.now(), "trigger-modeller", name, stim + " -> " + an);
      }
    }
  }

 private:
  msg::ModuleSpec spec_;
};

// ---------------------------------------------------------- trigger modeller
TriggerModellerParams trigger_modeller_params(const msg::ModuleSpec& s) {
  const auto basis = param_string(s, "basis", "onset");
  COG_REQUIRE(basis == "onset" || basis == "reward", s.name() << ": basis must be onset or reward, got '" << basis << "'");
  auto p = default_trigger_params(basis == "onset" ? TriggerBasis::kActionOnset : TriggerBasis::kRewardCoincident);
  p.batch_s = param_double(s, "batch_s", p.batch_s);
  p.lag_min_s = param_double(s, "lag_min_s", p.lag_min_s);
  p.lag_max_s = param_double(s, "lag_max_s", p.lag_max_s);
  p.window_s = param_double(s, "window_s", p.window_s);
  validate(p);
  return p;
}

class TriggerModellerBody : public Body {
 public:
  explicit TriggerModellerBody(const msg::ModuleSpec& s)
      : spec_(s), p_(trigger_modeller_params(s)), stim_(param_string(s, "stimulus", "")),
        actor_(param_string(s, "actor", "")) {}
  void start(BodyContext& ctx) override {
    in_ = ctx.port("STATE.in");
    act_ = ctx.port("ACT.actor");
    rew_ = ctx.port("STATE.reward");
    if (!ctx.params().empty()) load_into(st_, ctx.params(), trigger_modeller_state_from_bytes);
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port != in_) return;
    const auto s = values(ctx, in_);
    ctx.take(in_);
    if (s.empty()) return;
    const bool active = recent_activation(ctx, act_).has_value();
    if (!record_trigger_sample(p_, b_, s, active, first_or_zero(ctx, rew_))) return;
    const auto an = analyse_trigger(p_, b_.s, b_.active, b_.r, stim_, actor_);
    b_ = {};
    ++batches_;
    ctx.set_status(std::to_string(batches_) + " batches, " + std::to_string(an.rewarded_actions) + " rewarded actions");
    if (!an.model) return;
    auto& reg = *service<ModelRegistry>(ctx, kRegistryService);
    const auto d = incorporate(p_, st_, *an.model);
    const auto name = hashed_name(prefix::kPositionTrigger, trigger_description(stim_, actor_, d.id));
    if (d.merged) {
      auto& t = reg.triggers[name];
      t.model = st_.models[d.index];
      ++t.version;
      reg.log(ctx.now(), "trigger-merge", name);
    } else {
      auto params = child_params(spec_);
      params["model"] = to_hex(to_bytes(*an.model));
      auto& sp = *service<SpawnService>(ctx, kSpawnService);
      sp.spawn("pamet/trigger", name, params);
      sp.connect(stim_, name + ":STATE.in");
      sp.connect(name + ":AOUT.out", actor_ + ":ACT.in");
      auto& t = reg.triggers[name];
      t.model = *an.model;
      t.stimulus_ref = stim_;
      t.actor = actor_;
      reg.log(ctx.now(), "trigger-model", name, stim_ + " -> " + actor_);
    }
    ctx.save_params(to_bytes(st_));
  }

 private:
  msg::ModuleSpec spec_;
  TriggerModellerParams p_;
  std::string stim_, actor_;
  TriggerModellerState st_;
  TriggerBatch b_;
  std::size_t in_ = 0, act_ = 0, rew_ = 0;
  int batches_ = 0;
};

ModuleDecl declare_trigger_modeller(const msg::ModuleSpec& s) {
  trigger_modeller_params(s);
  COG_REQUIRE(!param_string(s, "stimulus", "").empty() && !param_string(s, "actor", "").empty(),
              s.name() << ": needs stimulus= and actor=");
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", vector_type(0)));
  d.ports.push_back(inport("ACT.actor", type_of("cog.msg.Activation")));
  d.ports.push_back(inport("STATE.reward", vector_type(1)));
  return d;
}

// ------------------------------------------------------------------ trigger
TriggerParams trigger_params(const msg::ModuleSpec& s) {
  TriggerParams p;
  p.lambda = param_double(s, "lambda", p.lambda);
  p.half_life_s = param_double(s, "half_life_s", p.half_life_s);
  validate(p);
  return p;
}

class TriggerBody : public Body {
 public:
  explicit TriggerBody(const msg::ModuleSpec& s)
      : p_(trigger_params(s)), m_(trigger_model_from_bytes(from_hex(param_string(s, "model", "")))) {}
  void start(BodyContext& ctx) override {
    in_ = ctx.port("STATE.in");
    out_ = ctx.port("AOUT.out");
    st_ = init_trigger(m_);
    if (!ctx.params().empty()) load_into(st_, ctx.params(), trigger_state_from_bytes);
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port != in_) return;
    const auto s = values(ctx, in_);
    ctx.take(in_);
    if (s.size() != m_.axes.size()) return;
    auto& reg = *service<ModelRegistry>(ctx, kRegistryService);
    auto& entry = reg.triggers[ctx.spec().name()];
    if (entry.version != version_) {
      if (version_ != 0 && !entry.model.axes.empty()) m_ = entry.model;
      version_ = entry.version;
    }
    const double dt = last_t_ < 0 ? kDt : std::clamp(ctx.now() - last_t_, 1e-3, 1.0);
    last_t_ = ctx.now();
    const auto e = step_trigger(p_, m_, st_, s, dt);
    if (e.fire) ctx.emit(out_, activation(ctx.now(), e.p_t));
    if (e.fire && !entry.firing) ++entry.firings;
    entry.firing = e.fire;
    if (++n_ % 50 == 0) ctx.save_params(to_bytes(st_));
  }

 private:
  TriggerParams p_;
  TriggerModel m_;
  TriggerState st_;
  std::uint64_t version_ = 0;
  std::size_t in_ = 0, out_ = 0;
  double last_t_ = -1;
  long n_ = 0;
};

ModuleDecl declare_trigger(const msg::ModuleSpec& s) {
  trigger_params(s);
  const auto m = trigger_model_from_bytes(from_hex(param_string(s, "model", "")));
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", vector_type(static_cast<std::uint32_t>(m.axes.size()))));
  d.ports.push_back(outport("AOUT.out", type_of("cog.msg.Activation")));
  return d;
}

// ---------------------------------------------------------------- emotions
class EmotionBody : public Body {
 public:
  explicit EmotionBody(const msg::ModuleSpec& s) : happy_(s.kind() == "emo/happy") {}
  void start(BodyContext& ctx) override {
    if (happy_) in_a_ = ctx.port("STATE.tactile");
    else {
      in_a_ = ctx.port("STATE.pain");
      in_b_ = ctx.port("STATE.discomfort");
    }
    out_ = ctx.port("STATE.reward");
  }
  void on_tick(BodyContext& ctx) override {
    auto clean = [](std::vector<double> v) {
      for (auto& x : v) x = std::isfinite(x) ? std::max(0.0, x) : 0.0;
      return v;
    };
    const double in = happy_ ? happy_input(clean(values(ctx, in_a_)))
                             : sad_input(clean(values(ctx, in_a_)), clean(values(ctx, in_b_)));
    const double r = step_emotion(p_, st_, in);
    ctx.emit(out_, vec(ctx.now(), {r}));
  }

 private:
  bool happy_;
  EmotionParams p_;
  EmotionState st_;
  std::size_t in_a_ = 0, in_b_ = 0, out_ = 0;
};

ModuleDecl declare_emotion(const msg::ModuleSpec& s) {
  ModuleDecl d;
  if (s.kind() == "emo/sad") {
    d.ports.push_back(inport("STATE.pain", vector_type(0)));
    d.ports.push_back(inport("STATE.discomfort", vector_type(0)));
  } else {
    d.ports.push_back(inport("STATE.tactile", vector_type(0)));
  }
  d.ports.push_back(outport("STATE.reward", vector_type(1)));
  d.rate_hz = 40;
  return d;
}

// ---------------------------------------------------------- kinematic body
// Joint velocity 0.1 × commanded muscle velocity; uncommanded joints relax to 0 at
// `relax` 1/s; limits ±1.2 rad; potentiometer noise; a guiding hand pulls joints to its
// target at 3/s. Joints: ShA ShB ShC El WrA WrB (STATE.arm), Paddle Thumb (STATE.hand).
class KinematicBody : public Body {
 public:
  explicit KinematicBody(const msg::ModuleSpec& s)
      : relax_(param_double(s, "relax", 0.2)), noise_(param_double(s, "noise", 0.0005)),
        gain_(param_double(s, "gain", 0.1)) {}
  void start(BodyContext& ctx) override {
    cmd_ = ctx.port("CMD.muscles");
    guide_ = ctx.port("CTL.guide");
    arm_ = ctx.port("STATE.arm");
    hand_ = ctx.port("STATE.hand");
  }
  void on_tick(BodyContext& ctx) override {
    static const int kSlot[8] = {0, 1, 2, 3, 4, 5, 7, 8};  // meso muscle of each joint
    const auto* c = ctx.latest(cmd_).as<msg::MaskedCommand>();
    const bool live = c && c->t() >= ctx.now() - kRecent;
    const auto g = values(ctx, guide_);
    double gt;
    std::vector<double> gv;
    const bool guided = actors::payload_values(ctx.latest(guide_), gt, gv) && gt >= ctx.now() - kRecent && g.size() == 16;
    for (int j = 0; j < 8; ++j) {
      double& q = q_[j];
      const int m = kSlot[j];
      if (guided && g[8 + j] > 0) q += 3.0 * (g[j] - q) * kDt;
      else if (live && (c->mask() >> m & 1u) && m < c->velocity_size()) q += gain_ * c->velocity(m) * kDt;
      else q -= relax_ * q * kDt;
      q = std::clamp(q + noise_ * ctx.rng().normal(), -1.2, 1.2);
    }
    ctx.emit(arm_, vec(ctx.now(), std::vector<double>(q_, q_ + 6)));
    ctx.emit(hand_, vec(ctx.now(), std::vector<double>(q_ + 6, q_ + 8)));
  }

 private:
  double relax_, noise_, gain_;
  double q_[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t cmd_ = 0, guide_ = 0, arm_ = 0, hand_ = 0;
};

ModuleDecl declare_kinematic_body(const msg::ModuleSpec& s) {
  COG_REQUIRE(param_double(s, "relax", 0.2) >= 0 && param_double(s, "noise", 0.0005) >= 0,
              s.name() << ": relax and noise must be >= 0");
  ModuleDecl d;
  d.ports.push_back(inport("CMD.muscles", type_of("cog.msg.MaskedCommand"), "masked_merge", {{"stale", "0.03"}}));
  d.ports.push_back(inport("CTL.guide", vector_type(16)));
  d.ports.push_back(outport("STATE.arm", vector_type(6, {"ShA", "ShB", "ShC", "El", "WrA", "WrB"})));
  d.ports.push_back(outport("STATE.hand", vector_type(2, {"Paddle", "Thumb"})));
  d.rate_hz = 50;
  return d;
}

// ------------------------------------------------------------------ trainer
class TrainerBody : public Body {
 public:
  explicit TrainerBody(const msg::ModuleSpec&) {}
  void start(BodyContext& ctx) override {
    arm_ = ctx.port("STATE.arm");
    hand_ = ctx.port("STATE.hand");
    tactile_ = ctx.port("STATE.tactile");
    visual_ = ctx.port("STATE.visual");
    guide_ = ctx.port("CTL.guide");
    scale_ = ctx.port("CTL.rate_scale");
  }
  void on_tick(BodyContext& ctx) override {
    auto hook = service<TrainerHook>(ctx, kTrainerService);
    TrainerInput in{ctx.now(), values(ctx, arm_), values(ctx, hand_)};
    const auto out = hook->step(in);
    ctx.emit(tactile_, vec(ctx.now(), out.tactile));
    ctx.emit(visual_, vec(ctx.now(), out.visual));
    if (out.guide_target.size() == 8 && out.guide_weight.size() == 8) {
      auto g = out.guide_target;
      g.insert(g.end(), out.guide_weight.begin(), out.guide_weight.end());
      ctx.emit(guide_, vec(ctx.now(), g));
    }
    if (out.mover_rate_scale >= 0) ctx.emit(scale_, vec(ctx.now(), {out.mover_rate_scale}));
  }

 private:
  std::size_t arm_ = 0, hand_ = 0, tactile_ = 0, visual_ = 0, guide_ = 0, scale_ = 0;
};

ModuleDecl declare_trainer(const msg::ModuleSpec& s) {
  const long vdim = param_int(s, "visual_dim", 4);
  COG_REQUIRE(vdim >= 1 && vdim <= 64, s.name() << ": visual_dim must be 1..64");
  ModuleDecl d;
  d.ports.push_back(inport("STATE.arm", vector_type(6)));
  d.ports.push_back(inport("STATE.hand", vector_type(2)));
  d.ports.push_back(outport("STATE.tactile", vector_type(6)));
  d.ports.push_back(outport("STATE.visual", vector_type(static_cast<std::uint32_t>(vdim))));
  d.ports.push_back(outport("CTL.guide", vector_type(16)));
  d.ports.push_back(outport("CTL.rate_scale", vector_type(1)));
  d.rate_hz = 50;
  return d;
}

}  // namespace

void register_pamet_kinds(actors::KindRegistry& reg) {
  reg.add(kind<MoversBody>("pamet/movers", "a mutually-inhibiting group of Table 7.1 movers (group=right_arm|hand|finger)",
                           declare_movers));
  reg.add(kind<ProtoMoverModellerBody>("pamet/proto-mover-modeller",
                                       "spawns a mover modeller per (state parameter x mover)",
                                       declare_proto_mover_modeller));
  reg.add(kind<MoverModellerBody>("pamet/mover-modeller", "learns one mover's effect on one state (§6.1)",
                                  declare_mover_modeller));
  reg.add(kind<ProtoControllerBody>("pamet/proto-controller", "groups mover models into controllers",
                                    [](const msg::ModuleSpec& s) { return declare_proto(s, "proto-controller"); }));
  reg.add(kind<ControllerBody>("pamet/controller", "velocity command -> one mover's activation (§5.3.2)",
                               declare_controller));
  reg.add(kind<ProtoActionModellerBody>("pamet/proto-action-modeller", "spawns an action modeller per controlled state",
                                        declare_proto_action_modeller));
  reg.add(kind<ActionModellerBody>("pamet/action-modeller", "learns rewarded postures; spawns actors (§6.2)",
                                   declare_action_modeller));
  reg.add(kind<ActorBody>("pamet/actor", "drives a state to a learned goal (§5.3.3)", declare_actor));
  reg.add(kind<ProtoTriggerModellerBody>("pamet/proto-trigger-modeller",
                                         "spawns a trigger modeller per (actor x stimulus)",
                                         [](const msg::ModuleSpec& s) { return declare_proto(s, "proto-trigger-modeller"); }));
  reg.add(kind<TriggerModellerBody>("pamet/trigger-modeller", "learns stimuli that precede rewarded actions (§6.3)",
                                    declare_trigger_modeller));
  reg.add(kind<TriggerBody>("pamet/trigger", "activates its actor when the stimulus model fires (§5.3.4)",
                            declare_trigger));
  reg.add(kind<EmotionBody>("emo/happy", "reward from touch, 40 Hz leaky integrator (§5.4.2)", declare_emotion));
  reg.add(kind<EmotionBody>("emo/sad", "pain and discomfort, 40 Hz leaky integrator (§5.4.2)", declare_emotion));
  reg.add(kind<KinematicBody>("pamet/kinematic-body", "stand-in arm+hand (8 joints) for runs without MuJoCo",
                              declare_kinematic_body));
  register_finger_body(reg);
  reg.add(kind<TrainerBody>("pamet/trainer", "the scenario trainer's touch, objects and guiding hand", declare_trainer));
}

}  // namespace cog::pamet
