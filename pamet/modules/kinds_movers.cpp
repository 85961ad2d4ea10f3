// pamet/movers, pamet/proto-mover-modeller, pamet/mover-modeller (thesis §5.3.1, §6.1, Table 7.1).
#include <algorithm>
#include <cmath>

#include "common/hash.hpp"
#include "pamet/mover.hpp"
#include "pamet/mover_modeller.hpp"
#include "pamet/modules/kinds_util.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

using namespace kinds_detail;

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

// movers=MODULE:GROUP,...  states=MODULE:PORT,...
class ProtoMoverModellerBody : public ProtoBody {
 public:
  explicit ProtoMoverModellerBody(const msg::ModuleSpec& s)
      : ProtoBody(s, "proto-mover-modeller", "_MvMOD/"), spec_(s) {}
  void work(BodyContext& ctx, ModelRegistry&) override {
    if (done_ || ctx.params() == "spawned") {
      done_ = true;
      ctx.set_status("spawned its mover modellers" + requests().summary());
      return;
    }
    int n = 0;
    for (const auto& st : param_list(spec_, "states", ""))
      for (const auto& mg : param_list(spec_, "movers", "")) {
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
          requests().spawn(ctx, "pamet/mover-modeller", name, params);
          requests().connect(ctx, module + ":AOUT." + m.name, name + ":ACT.mover");
          requests().connect(ctx, st, name + ":STATE.in");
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
  for (const auto& mg : param_list(s, "movers", "")) {
    const auto colon = mg.find(':');
    COG_REQUIRE(colon != std::string::npos && colon > 0, s.name() << ": movers entries are MODULE:GROUP, got '" << mg << "'");
    msg::ModuleSpec gs;
    gs.set_name(s.name());
    (*gs.mutable_params())["group"] = mg.substr(colon + 1);
    group_params(gs);
  }
  for (const auto& st : param_list(s, "states", "")) actors::split_port_ref(st);
  COG_REQUIRE(!param_list(s, "movers", "").empty() && !param_list(s, "states", "").empty(),
              s.name() << ": needs movers=MODULE:GROUP,... and states=MODULE:PORT,...");
  return d;
}

// ---------------------------------------------------------- mover modeller
MoverModellerParams mover_modeller_params(const msg::ModuleSpec& s) {
  MoverModellerParams p;
  p.batch_s = param_double(s, "batch_s", p.batch_s);
  p.saturation_margin = param_double(s, "saturation_margin", p.saturation_margin);
  p.max_batches = static_cast<int>(param_int(s, "max_batches", p.max_batches));
  p.r2_threshold = param_double(s, "r2_threshold", p.r2_threshold);
  validate(p);
  return p;
}

// Every k-th of the (activation, velocity) pairs the batch's episodes give, at most
// kFigurePairs: what Fig. 7-4 plots of a model (parameter memory stays small for FIND's readers).
constexpr std::size_t kFigurePairs = 200;
void sample_fit_pairs(const MoverModellerParams& p, const std::vector<MoverEpisode>& episodes, MoverModellerRecord& rec) {
  std::vector<std::vector<double>> v;
  std::vector<double> a;
  for (const auto& e : episodes) episode_pairs(p, e, v, a);
  const std::size_t stride = std::max<std::size_t>(1, (a.size() + kFigurePairs - 1) / kFigurePairs);
  rec.fit_a.clear();
  rec.fit_v.clear();
  for (std::size_t i = 0; i < a.size(); i += stride) {
    rec.fit_a.push_back(a[i]);
    rec.fit_v.push_back(v[i]);
  }
}

// Records its regression in parameter memory (MoverModellerRecord: the registry reads it
// there). A model found is registered so; a modeller that gives up says so there for
// linger_s and then leaves sok space (§5.3.1: "simply gives up and exits gracefully").
class MoverModellerBody : public Body {
 public:
  explicit MoverModellerBody(const msg::ModuleSpec& s)
      : p_(mover_modeller_params(s)),
        mover_(param_string(s, "mover", "")),
        state_(param_string(s, "state", "")),
        linger_s_(param_double(s, "linger_s", 10.0)) {}
  void start(BodyContext& ctx) override {
    act_ = ctx.port("ACT.mover");
    in_ = ctx.port("STATE.in");
    if (ctx.params().empty()) return;
    if (peek_tag(ctx.params()) == ModelTag::kMoverModel) {  // a checkpoint of before the records: the bare model
      rec_.model = mover_model_from_bytes(ctx.params());
      rec_.found_t = ctx.now();
    } else {
      load_into(rec_, ctx.params(), mover_modeller_record_from_bytes);
    }
    if (rec_.gave_up) ctx.after(linger_s_, kLeave);
    ctx.set_status(rec_.model ? "model registered" : rec_.gave_up ? "gave up" : "restarted");
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port != in_ || rec_.model || rec_.gave_up) return;
    const auto s = values(ctx, in_);
    ctx.take(in_);
    if (s.empty()) return;
    if (!record_mover_sample(p_, st_, recent_activation(ctx, act_), s)) return;
    rec_.r2 = regress_mover(p_, st_.episodes).r2;
    ++rec_.batches;
    auto episodes = st_.episodes;
    const auto r = analyse_mover_batch(p_, st_, mover_, state_);
    if (r.model) {
      rec_.model = *r.model;
      rec_.found_t = ctx.now();
      sample_fit_pairs(p_, episodes, rec_);
      ctx.set_status("model registered");
    } else if (r.give_up) {
      rec_.gave_up = true;
      ctx.set_status("gave up after " + std::to_string(rec_.batches) + " batches");
      ctx.after(linger_s_, kLeave);
    } else {
      ctx.set_status("no model after " + std::to_string(st_.batches_tried) + " batches");
    }
    ctx.save_params(to_bytes(rec_));
  }
  void on_timer(BodyContext& ctx, int tag) override {
    if (tag == kLeave) ctx.control(actors::module_request(msg::ControlRequest::EXIT, ctx.spec().name()), kRequestTag);
  }

 private:
  static constexpr int kLeave = 1;
  MoverModellerParams p_;
  std::string mover_, state_;
  double linger_s_;
  MoverModellerState st_;
  MoverModellerRecord rec_;
  std::size_t act_ = 0, in_ = 0;
};

ModuleDecl declare_mover_modeller(const msg::ModuleSpec& s) {
  mover_modeller_params(s);
  COG_REQUIRE(!param_string(s, "mover", "").empty() && !param_string(s, "state", "").empty(),
              s.name() << ": needs mover= and state=");
  COG_REQUIRE(param_double(s, "linger_s", 10.0) >= 0, s.name() << ": linger_s must be >= 0");
  ModuleDecl d;
  d.ports.push_back(inport("ACT.mover", type_of("cog.msg.Activation")));
  d.ports.push_back(inport("STATE.in", vector_type(0)));
  return d;
}

}  // namespace

void register_mover_kinds(actors::KindRegistry& reg) {
  reg.add(kind<MoversBody>("pamet/movers", "a mutually-inhibiting group of Table 7.1 movers (group=right_arm|hand|finger)",
                           declare_movers));
  reg.add(kind<ProtoMoverModellerBody>("pamet/proto-mover-modeller",
                                       "spawns a mover modeller per (state parameter x mover)",
                                       declare_proto_mover_modeller));
  reg.add(kind<MoverModellerBody>("pamet/mover-modeller", "learns one mover's effect on one state (§6.1)",
                                  declare_mover_modeller));
}

}  // namespace cog::pamet
