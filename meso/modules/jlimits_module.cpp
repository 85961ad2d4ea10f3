// motor/jlimits as a module: meso's learned joint limits behind ports, kept in parameter memory.
#include <cmath>
#include <cstdio>

#include "common/check.hpp"
#include "meso/cog_body.hpp"
#include "meso/jlimits.hpp"
#include "meso/modules/joint_input.hpp"
#include "meso/modules/meso_kinds.hpp"

namespace cog::meso {
namespace {
using namespace cog::actors;

JlimitsParams config(const msg::ModuleSpec& s, double& rate) {
  rate = param_double(s, "rate", 50);
  COG_REQUIRE(rate > 0 && rate <= 1000, s.name() << ": rate must be in (0, 1000] Hz, got " << rate);
  const double band = param_double(s, "band", 0.15);
  COG_REQUIRE(band >= 0 && band <= 0.5, s.name() << ": band must be in [0, 0.5], got " << band);
  JlimitsParams p = jlimits_params(kCogJoints, band);
  p.decay_tau_s = param_double(s, "decay_tau", 7200);
  validate(p);
  return p;
}

ModuleDecl declare(const msg::ModuleSpec& s) {
  double rate;
  config(s, rate);
  ModuleDecl d;
  d.ports.push_back(inport("STATE.theta", vector_type(kPotJoints, pot_labels())));
  d.ports.push_back(inport("STATE.torso", vector_type(kTorsoJoints, torso_labels())));
  d.ports.push_back(outport("STATE.pain", vector_type(kCogJoints, joint_labels())));
  d.ports.push_back(outport("STATE.limits", vector_type(2 * kCogJoints)));
  d.rate_hz = rate;
  return d;
}

class JlimitsBody : public Body {
 public:
  explicit JlimitsBody(const msg::ModuleSpec& s) : p_(config(s, rate_)), s_(jlimits_init(p_)) {}

  void start(BodyContext& ctx) override {
    theta_ = ctx.port("STATE.theta");
    torso_ = ctx.port("STATE.torso");
    pain_ = ctx.port("STATE.pain");
    limits_ = ctx.port("STATE.limits");
    if (!ctx.params().empty()) {
      try {
        jlimits_load(p_, s_, ctx.params());
        note_ = "limits from parameter memory";
      } catch (const cog::InputError& e) {
        note_ = std::string("parameter memory refused, learning afresh: ") + e.what();
      }
    }
    saved_ = s_;
    report(ctx);
  }

  void on_tick(BodyContext& ctx) override {
    const double now = ctx.now();
    Eigen::VectorXd th;
    double tp, tt;
    if (!read_joints(ctx, theta_, torso_, th, tp, tt)) return;
    jlimits_update(p_, s_, th, last_t_ < 0 ? 0.0 : now - last_t_);
    last_t_ = now;
    ctx.emit(pain_, vector_payload(now, joint_pain(p_, s_, th)));
    if (widened() || now >= next_save_) {
      next_save_ = now + 1.0;
      ctx.save_params(jlimits_save(s_));
      saved_ = s_;
      Eigen::VectorXd lim(2 * kCogJoints);
      lim << s_.lo, s_.hi;
      ctx.emit(limits_, vector_payload(now, lim));
      report(ctx);
    }
  }

 private:
  // Whether a limit moved outward by more than 1 mrad since the last save.
  bool widened() const {
    for (int j = 0; j < p_.num_joints; ++j) {
      if (s_.known[j] != saved_.known[j]) return true;
      if (s_.lo[j] < saved_.lo[j] - 1e-3 || s_.hi[j] > saved_.hi[j] + 1e-3) return true;
    }
    return false;
  }
  void report(BodyContext& ctx) {
    int known = 0;
    for (bool k : s_.known) known += k;
    char buf[64];
    std::snprintf(buf, sizeof buf, "known=%d/%d", known, p_.num_joints);
    ctx.set_status(note_.empty() ? std::string(buf) : std::string(buf) + " (" + note_ + ")");
  }

  double rate_ = 50;
  JlimitsParams p_;
  JlimitsState s_, saved_;
  std::size_t theta_ = 0, torso_ = 0, pain_ = 0, limits_ = 0;
  double last_t_ = -1, next_save_ = 0;
  std::string note_;
};

}  // namespace

ModuleKind jlimits_kind() {
  return ModuleKind{"motor/jlimits", "learned joint limits and joint pain (kept in parameter memory)", declare,
                    [](const msg::ModuleSpec& s) -> std::unique_ptr<Body> { return std::make_unique<JlimitsBody>(s); }};
}

}  // namespace cog::meso
