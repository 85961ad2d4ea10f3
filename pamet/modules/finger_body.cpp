#include "pamet/modules/finger_body.hpp"

#include <algorithm>
#include <cmath>

#include "actors/runtime.hpp"
#include "common/check.hpp"
#include "messages/payloads.pb.h"

namespace cog::pamet {

namespace {

using actors::BodyContext;

constexpr double kDt = 0.02;      // 50 Hz
constexpr double kRecent = 0.03;  // a command counts as live this long (s)

FingerParams finger_params(const msg::ModuleSpec& s) {
  FingerParams p;
  p.lo = actors::param_double(s, "lo", p.lo);
  p.hi = actors::param_double(s, "hi", p.hi);
  p.spring = actors::param_double(s, "spring", p.spring);
  p.rest = actors::param_double(s, "rest", p.rest);
  p.guide_rate = actors::param_double(s, "guide_rate", p.guide_rate);
  p.noise = actors::param_double(s, "noise", p.noise);
  try {
    validate(p);
  } catch (const InputError& e) {
    COG_REQUIRE(false, s.name() << ": " << e.what());
  }
  return p;
}

actors::Payload vec(double t, const std::vector<double>& v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return actors::make_payload(std::move(m));
}

class FingerBody : public actors::Body {
 public:
  explicit FingerBody(const msg::ModuleSpec& s) : p_(finger_params(s)) {
    st_.theta = st_.x = p_.rest;
  }
  void start(BodyContext& ctx) override {
    cmd_ = ctx.port("CMD.muscles");
    touch_ = ctx.port("CTL.touch");
    guide_ = ctx.port("CTL.guide");
    finger_ = ctx.port("STATE.finger");
    tactile_ = ctx.port("STATE.tactile");
  }
  void on_tick(BodyContext& ctx) override {
    const auto* c = ctx.latest(cmd_).as<msg::MaskedCommand>();
    const bool driven = c && c->t() >= ctx.now() - kRecent && (c->mask() & 1u) && c->velocity_size() >= 1 &&
                        std::isfinite(c->velocity(0));
    double t;
    std::vector<double> touch;
    if (!actors::payload_values(ctx.latest(touch_), t, touch) || t < ctx.now() - kRecent || touch.size() != 6)
      touch.clear();
    for (double v : touch)
      if (!std::isfinite(v)) touch.clear();
    std::vector<double> g;
    double guide = NAN;
    if (actors::payload_values(ctx.latest(guide_), t, g) && t >= ctx.now() - kRecent && g.size() == 2 && g[1] > 0)
      guide = g[0];
    const auto tactile = step_finger(p_, st_, driven, driven ? c->velocity(0) : 0.0, guide, touch, kDt, ctx.rng());
    ctx.emit(finger_, vec(ctx.now(), {st_.theta}));
    ctx.emit(tactile_, vec(ctx.now(), tactile));
  }

 private:
  FingerParams p_;
  FingerState st_;
  std::size_t cmd_ = 0, touch_ = 0, guide_ = 0, finger_ = 0, tactile_ = 0;
};

actors::ModuleDecl declare_finger(const msg::ModuleSpec& s) {
  finger_params(s);
  actors::ModuleDecl d;
  d.ports.push_back(actors::inport("CMD.muscles", actors::type_of("cog.msg.MaskedCommand"), "masked_merge",
                                   {{"stale", "0.03"}}));
  d.ports.push_back(actors::inport("CTL.touch", actors::vector_type(6)));
  d.ports.push_back(actors::inport("CTL.guide", actors::vector_type(2)));
  d.ports.push_back(actors::outport("STATE.finger", actors::vector_type(1, {"Finger"})));
  d.ports.push_back(actors::outport("STATE.tactile", actors::vector_type(6)));
  d.rate_hz = 50;
  return d;
}

}  // namespace

void register_finger_body(actors::KindRegistry& reg) {
  reg.add(actors::ModuleKind{"pamet/finger-body", "the one-finger toy robot of §5.1 (one joint, tactile channels)",
                             declare_finger,
                             [](const msg::ModuleSpec& s) -> std::unique_ptr<actors::Body> {
                               return std::make_unique<FingerBody>(s);
                             }});
}

}  // namespace cog::pamet
