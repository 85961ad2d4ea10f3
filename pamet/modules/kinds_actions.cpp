// pamet/proto-action-modeller, pamet/action-modeller (position-constant _PCMod/ and position-parameter _PPMod/), pamet/actor (_PCA/, _PPA/) (thesis §5.3.3, §6.2).
#include <algorithm>
#include <cmath>
#include <set>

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
      : ProtoBody(s, "proto-action-modeller", "_", false), spec_(s), goals_(param_list(s, "goals", "")),
        constant_(param_int(s, "position_constant", 1) != 0) {}
  void work(BodyContext& ctx, ModelRegistry& reg) override {
    const auto reward = param_string(spec_, "reward", "emo/happy:STATE.reward");
    for (const auto& [cn, c] : reg.controllers) {
      if (constant_ && !reg.action_modelled_states.count(c.state_ref)) {
        const auto name = hashed_name(prefix::kPositionConstantModeller,
                                      action_description("position-constant-modeller", c.state_ref, "", 0));
        spawn(ctx, name, cn, c.state_ref, "", reward);
        reg.action_modelled_states.insert(c.state_ref);
      }
      for (const auto& g : goals_) {
        const auto key = c.state_ref + "|" + g;
        if (g == c.state_ref || reg.action_modelled_pairs.count(key)) continue;
        const auto name = hashed_name(prefix::kPositionParameterModeller,
                                      action_description("position-parameter-modeller", c.state_ref, g, 0));
        spawn(ctx, name, cn, c.state_ref, g, reward);
        reg.action_modelled_pairs.insert(key);
      }
    }
    ctx.set_status(std::to_string(reg.action_modelled_states.size() + reg.action_modelled_pairs.size()) +
                   " action modellers" + requests().summary());
  }

 private:
  void spawn(BodyContext& ctx, const std::string& name, const std::string& controller, const std::string& state,
             const std::string& goal, const std::string& reward) {
    auto params = child_params(spec_);
    // "on.<group>.<key>" over child.* for the state the `groups` list names so ("PORT=group,…"):
    // an actor's threshold is in its state's units, and the hand's postures span tenths of a radian.
    for (const auto& entry : param_list(spec_, "groups", "")) {
      const auto eq = entry.rfind('=');
      if (eq == std::string::npos || entry.substr(0, eq) != state) continue;
      const auto prefix = "on." + entry.substr(eq + 1) + ".";
      for (const auto& [k, v] : spec_.params())
        if (k.rfind(prefix, 0) == 0) params[k.substr(prefix.size())] = v;
    }
    params["state"] = state;
    params["controller"] = controller;
    if (!goal.empty()) params["goal"] = goal;
    requests().spawn(ctx, "pamet/action-modeller", name, params);
    requests().connect(ctx, state, name + ":STATE.in");
    if (!goal.empty()) requests().connect(ctx, goal, name + ":STATE.goal");
    requests().connect(ctx, reward, name + ":STATE.reward");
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
  p.chance_z = param_double(s, "chance_z", p.chance_z);
  p.refine_z = param_double(s, "refine_z", p.refine_z);
  p.max_batch_s = param_double(s, "max_batch_s", std::max(p.max_batch_s, 3 * p.batch_s));
  const long events = param_int(s, "min_events", static_cast<long>(p.min_events));
  COG_REQUIRE(events >= 0 && events <= 1000, s.name() << ": min_events must be in [0, 1000], got " << events);
  p.min_events = static_cast<std::size_t>(events);
  const long draws = param_int(s, "chance_draws", static_cast<long>(p.chance_draws));
  COG_REQUIRE(draws >= 0 && draws <= 1000, s.name() << ": chance_draws must be in [0, 1000], got " << draws);
  p.chance_draws = static_cast<std::size_t>(draws);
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
// Reads the controllers of its state from sok space once a second (FIND _CTRL/); spawns an
// actor per new model and sends a merged model to its actor on CTL.model.
class ActionModellerBody : public Body {
 public:
  explicit ActionModellerBody(const msg::ModuleSpec& s)
      : spec_(s), p_(action_params(s)), state_(param_string(s, "state", "")),
        controller_(param_string(s, "controller", "")), goal_(param_string(s, "goal", "")) {}
  void start(BodyContext& ctx) override {
    in_ = ctx.port("STATE.in");
    rew_ = ctx.port("STATE.reward");
    model_out_ = ctx.port("CTL.model");
    if (!goal_.empty()) goal_in_ = ctx.port("STATE.goal");
    if (!ctx.params().empty()) load_into(st_, ctx.params(), action_modeller_state_from_bytes);
    read_controllers(ctx);
  }
  void on_timer(BodyContext& ctx, int) override {
    read_controllers(ctx);
    if (++timer_ticks_ % kActorCheckEvery == 0) read_actors(ctx);
  }
  void on_reply(BodyContext& ctx, int tag, const msg::ControlReply& r) override {
    if (tag == kActorsTag) return forget_expired(ctx, r);
    if (tag != kFindTag) return req_.reply(r);
    ctx.after(1.0, 0);
    if (!r.ok()) return;
    // The controllers of this state now (a controller may have been replaced since spawn);
    // models keep only the axes they can move.
    controllable_.clear();
    for (const auto& [cn, c] : registry_of(r).controllers)
      if (c.state_ref == state_) {
        controller_ = cn;
        controllable_.resize(std::max(controllable_.size(), c.axes.size()), false);
        for (std::size_t a = 0; a < c.axes.size(); ++a) controllable_[a] = controllable_[a] || c.axes[a];
      }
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
    ++batches_;
    if (an.model && !an.below_refine) incorporate_model(ctx, *an.model, an.by_chance);
    ctx.set_status(std::to_string(batches_) + " batches, " + std::to_string(st_.models.size()) + " models" + req_.summary());
  }

 private:
  // A model that did not beat chance only refines one already made (shaping stretches a
  // posture, so its rewarded windows spread); it never makes a new actor.
  void incorporate_model(BodyContext& ctx, const ActionModel& found, bool by_chance) {
    const auto m = restrict_axes(found, controllable_);
    if (!m || (by_chance && !would_merge(p_, st_, *m))) return;
    const auto d = incorporate(p_, st_, *m);
    const auto name = actor_name(d.id);
    if (d.merged) {
      // Version 1 is the model the actor was spawned with; each merge adds one.
      const auto& merged = st_.models[d.index];
      ctx.emit(model_out_, model_payload(ctx.now(), name, to_bytes(merged), 1 + std::uint64_t{merged.merges}));
    } else {
      auto params = child_params(spec_);
      params["model"] = to_hex(to_bytes(*m));
      params["state"] = state_;
      params["controller"] = controller_;
      req_.spawn(ctx, "pamet/actor", name, params);
      req_.connect(ctx, state_, name + ":STATE.in");
      if (!goal_.empty()) req_.connect(ctx, goal_, name + ":STATE.goal");
      req_.connect(ctx, name + ":VEL.out", controller_ + ":VEL.in");
      req_.connect(ctx, ctx.spec().name() + ":CTL.model", name + ":CTL.model");
    }
    ctx.save_params(to_bytes(st_));
  }
  void read_controllers(BodyContext& ctx) {
    auto r = find_request("_CTRL/");
    r.set_with_params(false);  // spawn parameters say all a controller is
    ctx.control(r, kFindTag);
  }
  void read_actors(BodyContext& ctx) {
    auto r = find_request(std::string("_") +
                          (goal_.empty() ? prefix::kPositionConstantActor : prefix::kPositionParameterActor) + "/");
    r.set_with_params(false);
    ctx.control(r, kActorsTag);
  }
  // An actor that expired unproven has left sok space (§7.2): its model goes too, so that
  // a posture rewarded again later makes a new actor instead of refining the gone one's
  // (a life: postures' actors expire during the toys lesson, which guides them again).
  // A model is forgotten only when its actor was missing at two readings kActorCheckEvery
  // seconds apart (a restored robot respawns its actors over its first moments).
  void forget_expired(BodyContext& ctx, const msg::ControlReply& r) {
    if (!r.ok()) return;
    std::set<std::string> present;
    for (const auto& m : r.modules()) present.insert(m.spec().name());
    bool changed = false;
    for (std::size_t i = st_.models.size(); i-- > 0;) {
      const auto id = st_.ids[i];
      if (present.count(actor_name(id))) { missing_.erase(id); continue; }
      if (!missing_.insert(id).second) {
        st_.models.erase(st_.models.begin() + static_cast<std::ptrdiff_t>(i));
        st_.ids.erase(st_.ids.begin() + static_cast<std::ptrdiff_t>(i));
        missing_.erase(id);
        changed = true;
      }
    }
    if (changed) ctx.save_params(to_bytes(st_));
  }
  static constexpr int kActorsTag = 3;       // FIND: the actors of this modeller's kind
  static constexpr int kActorCheckEvery = 10;  // seconds between two readings of them
  std::set<std::uint32_t> missing_;          // ids whose actor the last reading lacked
  long timer_ticks_ = 0;
  msg::ModuleSpec spec_;
  ActionModellerParams p_;
  std::string state_, controller_, goal_;
  ActionModellerState st_;
  ActionBatch b_;
  std::vector<bool> controllable_;
  Requests req_;
  std::size_t in_ = 0, rew_ = 0, goal_in_ = 0, model_out_ = 0;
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
  d.ports.push_back(outport("CTL.model", type_of("cog.msg.Model")));  // merged models, to the actors it made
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

// Keeps its model, state and activity in parameter memory (ActorRecord: the registry
// reads it there), takes merged models from its modeller on CTL.model, says who it is on
// AOUT.active (Activation.source) and leaves sok space when its deadline passes unproven.
class ActorBody : public Body {
 public:
  explicit ActorBody(const msg::ModuleSpec& s) : p_(actor_params(s)) {
    rec_.model = action_model_from_bytes(from_hex(param_string(s, "model", "")));
  }
  void start(BodyContext& ctx) override {
    in_ = ctx.port("STATE.in");
    act_ = ctx.port("ACT.in");
    vel_ = ctx.port("VEL.out");
    aout_ = ctx.port("AOUT.active");
    model_in_ = ctx.port("CTL.model");
    if (rec_.model.kind == ActionKind::kPositionParameter) goal_ = ctx.port("STATE.goal");
    rec_.state = init_actor(ctx.now());
    if (!ctx.params().empty()) {
      if (peek_tag(ctx.params()) == ModelTag::kActorState)  // a checkpoint of before the records
        load_into(rec_.state, ctx.params(), actor_state_from_bytes);
      else
        load_into(rec_, ctx.params(), actor_record_from_bytes);
    }
    rec_.active = false;  // a body (re)starts at rest
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    // A refined model (its modeller saw the posture rewarded again) proves the actor as an
    // external activation does: a life's later lesson that rewards a posture learned earlier
    // (toys after postures) keeps the actor past the 1800 s deadline instead of losing it
    // mid-lesson. (Its random rate is left to decay: restarting it on a refinement made the
    // tests after a cue phase see too many random actions, visual-triggers wrong 0.105.)
    if (port == model_in_ && take_model(ctx, port, rec_, action_model_from_bytes)) {
      rec_.state.proven = true;
      ctx.save_params(to_bytes(rec_));
    }
  }
  void on_tick(BodyContext& ctx) override {
    if (rec_.state.expired) return;
    const auto& m = rec_.model;
    const auto s = values(ctx, in_);
    if (s.size() != m.axes.size()) return;
    std::vector<double> g;  // s_g of a position-parameter actor
    if (m.kind == ActionKind::kPositionParameter) {
      g = values(ctx, goal_);
      bool finite = true;
      for (double x : g) finite = finite && std::isfinite(x);
      if (g.size() != m.axes.size() || !finite) return;
    }
    const bool external = recent_activation(ctx, act_).has_value();
    const auto out = step_actor(p_, m, rec_.state, ctx.now(), kDt, s, g, external, ctx.rng());
    if (out.expired) {
      rec_.active = false;
      ctx.save_params(to_bytes(rec_));
      ctx.set_status("expired");
      ctx.control(actors::module_request(msg::ControlRequest::EXIT, ctx.spec().name()), kRequestTag);
      return;
    }
    if (out.active) {
      ctx.emit(vel_, velocity_drive(ctx.now(), out.velocity));
      ctx.emit(aout_, activation(ctx.now(), 1.0, ctx.spec().name()));
    }
    const bool changed = out.active != rec_.active;
    if (out.active && !rec_.active) {
      rec_.onset_t = ctx.now();
      ++rec_.activations;
    }
    if (!out.active && rec_.active) rec_.end_t = ctx.now();
    rec_.active = out.active;
    if (changed || ++ticks_ % 50 == 0) ctx.save_params(to_bytes(rec_));
    ctx.set_status(std::string(out.active ? "active" : "idle") + (rec_.state.proven ? ", proven" : ""));
  }

 private:
  ActorParams p_;
  ActorRecord rec_;
  std::size_t in_ = 0, act_ = 0, vel_ = 0, aout_ = 0, goal_ = 0, model_in_ = 0;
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
  d.ports.push_back(inport("CTL.model", type_of("cog.msg.Model")));  // merged models from its modeller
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
