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
// Settings of one sense's modellers: "on.<modality>.<key>" (e.g. on.visual.child.bounded)
// over the child.* ones, for the stimulus the `modalities` list names so (aligned with
// `stimuli`): a touch and a camera's features differ in noise and in where their
// background lies (TriggerParams::bounded).
void modality_params(const msg::ModuleSpec& s, const std::string& modality, std::map<std::string, std::string>& out) {
  const auto prefix = "on." + modality + ".";
  for (const auto& [k, v] : s.params())
    if (k.rfind(prefix, 0) == 0) out[k.substr(prefix.size())] = v;
}

class ProtoTriggerModellerBody : public ProtoBody {
 public:
  explicit ProtoTriggerModellerBody(const msg::ModuleSpec& s) : ProtoBody(s, "proto-trigger-modeller", "_P"), spec_(s) {}
  void work(BodyContext& ctx, ModelRegistry& reg) override {
    const auto reward = param_string(spec_, "reward", "emo/happy:STATE.reward");
    const auto stimuli = param_list(spec_, "stimuli", "");
    const auto modalities = param_list(spec_, "modalities", "");
    for (const auto& [an, a] : reg.actors) {
      if (a.expired) continue;
      for (std::size_t i = 0; i < stimuli.size(); ++i) {
        const auto& stim = stimuli[i];
        const auto key = an + "|" + stim;
        if (reg.trigger_modelled.count(key)) continue;
        const auto name = hashed_name(prefix::kPositionTriggerModeller, trigger_description(stim, an, 0));
        auto params = child_params(spec_);
        if (i < modalities.size()) modality_params(spec_, modalities[i], params);
        params["stimulus"] = stim;
        params["actor"] = an;
        requests().spawn(ctx, "pamet/trigger-modeller", name, params);
        requests().connect(ctx, stim, name + ":STATE.in");
        requests().connect(ctx, an + ":AOUT.active", name + ":ACT.actor");
        requests().connect(ctx, reward, name + ":STATE.reward");
        reg.trigger_modelled.insert(key);
      }
    }
    ctx.set_status(std::to_string(reg.trigger_modelled.size()) + " trigger modellers" + requests().summary());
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
    model_out_ = ctx.port("CTL.model");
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
    ctx.set_status(std::to_string(batches_) + " batches, " + std::to_string(an.rewarded_actions) + " rewarded actions" +
                   req_.summary());
    if (!an.model) return;
    const auto d = incorporate(p_, st_, *an.model);
    const auto name = hashed_name(prefix::kPositionTrigger, trigger_description(stim_, actor_, d.id));
    if (d.merged) {  // version 1 is the spawn's model; each merge adds one
      const auto& merged = st_.models[d.index];
      ctx.emit(model_out_, model_payload(ctx.now(), name, to_bytes(merged), 1 + std::uint64_t{merged.merges}));
    } else {
      auto params = child_params(spec_);
      params["model"] = to_hex(to_bytes(*an.model));
      req_.spawn(ctx, "pamet/trigger", name, params);
      req_.connect(ctx, stim_, name + ":STATE.in");
      req_.connect(ctx, name + ":AOUT.out", actor_ + ":ACT.in");
      req_.connect(ctx, ctx.spec().name() + ":CTL.model", name + ":CTL.model");
    }
    ctx.save_params(to_bytes(st_));
  }
  void on_reply(BodyContext&, int, const msg::ControlReply& r) override { req_.reply(r); }

 private:
  msg::ModuleSpec spec_;
  TriggerModellerParams p_;
  std::string stim_, actor_;
  TriggerModellerState st_;
  TriggerBatch b_;
  Requests req_;
  std::size_t in_ = 0, act_ = 0, rew_ = 0, model_out_ = 0;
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
  d.ports.push_back(outport("CTL.model", type_of("cog.msg.Model")));  // merged models, to the triggers it made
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

// Keeps its model, adapting background and firings in parameter memory (TriggerRecord),
// takes merged models from its modeller on CTL.model.
class TriggerBody : public Body {
 public:
  explicit TriggerBody(const msg::ModuleSpec& s) : p_(trigger_params(s)) {
    rec_.model = trigger_model_from_bytes(from_hex(param_string(s, "model", "")));
    rec_.bounded = p_.bounded;
  }
  void start(BodyContext& ctx) override {
    in_ = ctx.port("STATE.in");
    out_ = ctx.port("AOUT.out");
    model_in_ = ctx.port("CTL.model");
    rec_.state = init_trigger(rec_.model);
    if (!ctx.params().empty()) {
      if (peek_tag(ctx.params()) == ModelTag::kTriggerState)  // a checkpoint of before the records
        load_into(rec_.state, ctx.params(), trigger_state_from_bytes);
      else
        load_into(rec_, ctx.params(), trigger_record_from_bytes);
    }
    rec_.bounded = p_.bounded;
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port == model_in_) {
      if (take_model(ctx, port, rec_, trigger_model_from_bytes)) ctx.save_params(to_bytes(rec_));
      return;
    }
    if (port != in_) return;
    const auto s = values(ctx, in_);
    ctx.take(in_);
    if (s.size() != rec_.model.axes.size()) return;
    const double dt = last_t_ < 0 ? kDt : std::clamp(ctx.now() - last_t_, 1e-3, 1.0);
    last_t_ = ctx.now();
    const auto e = step_trigger(p_, rec_.model, rec_.state, s, dt);
    if (e.fire) ctx.emit(out_, activation(ctx.now(), e.p_t));
    if (e.fire && !firing_) ++rec_.firings;
    const bool onset = e.fire && !firing_;
    firing_ = e.fire;
    if (onset || ++n_ % 50 == 0) ctx.save_params(to_bytes(rec_));
  }

 private:
  TriggerParams p_;
  TriggerRecord rec_;
  std::size_t in_ = 0, out_ = 0, model_in_ = 0;
  double last_t_ = -1;
  bool firing_ = false;
  long n_ = 0;
};

ModuleDecl declare_trigger(const msg::ModuleSpec& s) {
  trigger_params(s);
  const auto m = trigger_model_from_bytes(from_hex(param_string(s, "model", "")));
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", vector_type(static_cast<std::uint32_t>(m.axes.size()))));
  d.ports.push_back(inport("CTL.model", type_of("cog.msg.Model")));  // merged models from its modeller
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
