// pamet/proto-action-modeller, pamet/action-modeller (position-constant _PCMod/ and position-parameter _PPMod/), pamet/actor (_PCA/, _PPA/) (thesis §5.3.3, §6.2).
#include <algorithm>
#include <cmath>

#include "common/hash.hpp"
#include "pamet/action_model.hpp"
#include "pamet/actor.hpp"
#include "pamet/modules/kinds_util.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

using namespace kinds_detail;

// ----------------------------------------------------- proto-action-modeller
// For each controlled state: a _PCMod/ position-constant modeller, and a _PPMod/
// position-parameter modeller per candidate goal state in goals=MODULE:PORT,... (§6.2:
// "drive the controllable parameter to match another state value").
class ProtoActionModellerBody : public ProtoBody {
 public:
  explicit ProtoActionModellerBody(const msg::ModuleSpec& s)
      : ProtoBody(s, "proto-action-modeller"), spec_(s), goals_(param_list(s, "goals", "")),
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
  for (const auto& g : param_list(s, "goals", "")) {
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

}  // namespace

void register_action_kinds(actors::KindRegistry& reg) {
  reg.add(kind<ProtoActionModellerBody>("pamet/proto-action-modeller", "spawns action modellers per controlled state (and goal state)",
                                        declare_proto_action_modeller));
  reg.add(kind<ActionModellerBody>("pamet/action-modeller", "learns rewarded postures; spawns actors (§6.2)",
                                   declare_action_modeller));
  reg.add(kind<ActorBody>("pamet/actor", "drives a state to a learned goal (§5.3.3)", declare_actor));
}

}  // namespace cog::pamet
