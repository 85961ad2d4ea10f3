// pamet/proto-trigger-modeller, pamet/trigger-modeller, pamet/trigger (thesis §5.3.4, §6.3).
#include <algorithm>
#include <cmath>

#include "common/hash.hpp"
#include "pamet/trigger_model.hpp"
#include "pamet/modules/kinds_util.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

using namespace kinds_detail;

// ---------------------------------------------------- proto-trigger-modeller
class ProtoTriggerModellerBody : public ProtoBody {
 public:
  explicit ProtoTriggerModellerBody(const msg::ModuleSpec& s) : ProtoBody(s, "proto-trigger-modeller"), spec_(s) {}
  void work(BodyContext& ctx, ModelRegistry& reg, SpawnService& sp) override {
    const auto reward = param_string(spec_, "reward", "emo/happy:STATE.reward");
    for (const auto& [an, a] : reg.actors) {
      if (a.expired) continue;
      for (const auto& stim : param_list(spec_, "stimuli", "")) {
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
  p.var_floor = param_double(s, "var_floor", p.var_floor);
  p.reward.rise_threshold = param_double(s, "rise_threshold", p.reward.rise_threshold);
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
  p.var_floor = param_double(s, "var_floor", p.var_floor);
  const long bounded = param_int(s, "bounded", p.bounded ? 1 : 0);
  COG_REQUIRE(bounded == 0 || bounded == 1, s.name() << ": bounded must be 0 or 1, got " << bounded);
  p.bounded = bounded == 1;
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
    entry.bounded = p_.bounded;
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

}  // namespace

void register_trigger_kinds(actors::KindRegistry& reg) {
  reg.add(kind<ProtoTriggerModellerBody>("pamet/proto-trigger-modeller",
                                         "spawns a trigger modeller per (actor x stimulus)",
                                         [](const msg::ModuleSpec& s) { return declare_proto(s, "proto-trigger-modeller"); }));
  reg.add(kind<TriggerModellerBody>("pamet/trigger-modeller", "learns stimuli that precede rewarded actions (§6.3)",
                                    declare_trigger_modeller));
  reg.add(kind<TriggerBody>("pamet/trigger", "activates its actor when the stimulus model fires (§5.3.4)",
                            declare_trigger));
}

}  // namespace cog::pamet
