// emo/happy, emo/sad (thesis §5.4.2), pamet/kinematic-body and pamet/finger-body (§5.1).
#include <algorithm>
#include <cmath>

#include "common/hash.hpp"
#include "pamet/emotion.hpp"
#include "pamet/kinematic_body.hpp"
#include "pamet/modules/finger_body.hpp"
#include "pamet/modules/kinds.hpp"
#include "pamet/modules/kinds_util.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

using namespace kinds_detail;

// ---------------------------------------------------------------- emotions
class EmotionBody : public Body {
  static constexpr double kStale = 0.1;  // s: older input is a stream that stopped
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
    // A stream that stopped (or never began) is silence: no touch, no pain.
    auto heard = [&](std::size_t port) {
      const double t = actors::payload_time(ctx.latest(port));
      return std::isfinite(t) && t >= ctx.now() - kStale ? values(ctx, port) : std::vector<double>{};
    };
    const auto a = heard(in_a_), b = happy_ ? std::vector<double>{} : heard(in_b_);
    const bool silent = a.empty() || (!happy_ && b.empty());
    const double in = silent ? 0.0 : happy_ ? happy_input(clean(a)) : sad_input(clean(a), clean(b));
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

// pamet/kinematic-body's parameters from its spec (relax, noise, gain), validated.
KinematicBodyParams kinematic_body_params(const msg::ModuleSpec& s) {
  KinematicBodyParams p;
  p.relax = param_double(s, "relax", p.relax);
  p.noise = param_double(s, "noise", p.noise);
  p.gain = param_double(s, "gain", p.gain);
  try {
    validate(p);
  } catch (const InputError& e) {
    COG_REQUIRE(false, s.name() << ": " << e.what());
  }
  return p;
}

// ---------------------------------------------------------- kinematic body
// Joint velocity 0.1 × commanded muscle velocity; uncommanded joints relax to 0 at
// `relax` 1/s; limits ±1.2 rad; potentiometer noise; a guiding hand pulls joints to its
// target at 3/s. Joints: ShA ShB ShC El WrA WrB (STATE.arm), Paddle Thumb (STATE.hand).
// Its senses are what the trainer does to it: CTL.touch (six channels) and CTL.show (the
// features of what is shown) come out as STATE.tactile and STATE.visual as they arrive,
// the sum of every trainer touching (a lesson's trainer and a person on the page).
class KinematicBody : public Body {
 public:
  explicit KinematicBody(const msg::ModuleSpec& s) : p_(kinematic_body_params(s)) {}
  void start(BodyContext& ctx) override {
    cmd_ = ctx.port("CMD.muscles");
    guide_ = ctx.port("CTL.guide");
    arm_ = ctx.port("STATE.arm");
    hand_ = ctx.port("STATE.hand");
    touch_ = ctx.port("CTL.touch");
    show_ = ctx.port("CTL.show");
    tactile_ = ctx.port("STATE.tactile");
    visual_ = ctx.port("STATE.visual");
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port == touch_) ctx.emit(tactile_, ctx.take(port));
    else if (port == show_) ctx.emit(visual_, ctx.take(port));
  }
  void on_tick(BodyContext& ctx) override {
    const auto* c = ctx.latest(cmd_).as<msg::MaskedCommand>();
    MaskedMuscleCommand cmd;
    const bool live = c && c->t() >= ctx.now() - kRecent &&
                      std::all_of(c->velocity().begin(), c->velocity().end(), [](double v) { return std::isfinite(v); });
    if (live) {
      cmd.mask = c->mask();
      cmd.velocity.assign(c->velocity().begin(), c->velocity().end());
    }
    double gt;
    std::vector<double> g;
    const bool guided = actors::payload_values(ctx.latest(guide_), gt, g) && gt >= ctx.now() - kRecent && g.size() == 16 &&
                        std::all_of(g.begin(), g.end(), [](double v) { return std::isfinite(v); });
    if (!guided) g.clear();
    step_kinematic_body(p_, st_, live ? &cmd : nullptr, g, kDt, ctx.rng());
    ctx.emit(arm_, vec(ctx.now(), std::vector<double>(st_.q.begin(), st_.q.begin() + 6)));
    ctx.emit(hand_, vec(ctx.now(), std::vector<double>(st_.q.begin() + 6, st_.q.end())));
  }

 private:
  KinematicBodyParams p_;
  KinematicBodyState st_;
  std::size_t cmd_ = 0, guide_ = 0, arm_ = 0, hand_ = 0, touch_ = 0, show_ = 0, tactile_ = 0, visual_ = 0;
};

ModuleDecl declare_kinematic_body(const msg::ModuleSpec& s) {
  kinematic_body_params(s);  // validated
  ModuleDecl d;
  d.ports.push_back(inport("CMD.muscles", type_of("cog.msg.MaskedCommand"), "masked_merge", {{"stale", "0.03"}}));
  d.ports.push_back(inport("CTL.guide", vector_type(16)));
  d.ports.push_back(outport("STATE.arm", vector_type(6, {"ShA", "ShB", "ShC", "El", "WrA", "WrB"})));
  d.ports.push_back(outport("STATE.hand", vector_type(2, {"Paddle", "Thumb"})));
  // Several trainers at once (a lesson's and a person's on the page): their touches add,
  // as do the features they show; one silent for 0.1 s drops out.
  d.ports.push_back(inport("CTL.touch", vector_type(6), "weighted_sum", {{"stale", "0.1"}}));
  d.ports.push_back(inport("CTL.show", vector_type(4), "weighted_sum", {{"stale", "0.1"}}));
  d.ports.push_back(outport("STATE.tactile", vector_type(6)));
  d.ports.push_back(outport("STATE.visual", vector_type(4)));
  d.rate_hz = 50;
  return d;
}

}  // namespace

void register_body_and_emotion_kinds(actors::KindRegistry& reg) {
  reg.add(kind<EmotionBody>("emo/happy", "reward from touch, 40 Hz leaky integrator (§5.4.2)", declare_emotion));
  reg.add(kind<EmotionBody>("emo/sad", "pain and discomfort, 40 Hz leaky integrator (§5.4.2)", declare_emotion));
  reg.add(kind<KinematicBody>("pamet/kinematic-body", "stand-in arm+hand (8 joints) for runs without MuJoCo",
                              declare_kinematic_body));
  register_finger_body(reg);
}

}  // namespace cog::pamet
