// motor/msprings as a module: a thin wrapper of body_muscles (meso's msprings) behind ports.
#include <cmath>
#include <cstdio>

#include "common/check.hpp"
#include "meso/cog_body.hpp"
#include "meso/body_muscles.hpp"
#include "meso/modules/joint_input.hpp"
#include "meso/modules/meso_kinds.hpp"
#include "messages/payloads.pb.h"

namespace cog::meso {
namespace {
using namespace cog::actors;

struct MspringsConfig {
  double rate, out_rate, vel_tau;
  BodyMusclesParams muscles;
};

MspringsConfig config(const msg::ModuleSpec& s) {
  MspringsConfig c;
  c.rate = param_double(s, "rate", 500);
  COG_REQUIRE(c.rate >= 10 && c.rate <= 5000, s.name() << ": rate must be in [10, 5000] Hz, got " << c.rate);
  c.out_rate = param_double(s, "out_rate", 50);
  COG_REQUIRE(c.out_rate > 0 && c.out_rate <= c.rate, s.name() << ": out_rate must be in (0, rate] Hz");
  c.vel_tau = param_double(s, "vel_tau", 0.01);
  COG_REQUIRE(c.vel_tau >= 0 && c.vel_tau <= 1, s.name() << ": vel_tau must be in [0, 1] s");
  const long complex = param_int(s, "complex", 0), hold = param_int(s, "hold", 0);
  COG_REQUIRE((complex == 0 || complex == 1) && (hold == 0 || hold == 1), s.name() << ": complex and hold are 0 or 1");
  c.muscles = body_muscles_params(complex == 1, param_double(s, "torso_k", 100), param_double(s, "torso_p_avail", 25),
                                  hold == 1);
  c.muscles.hold_return_tau_s = param_double(s, "hold_return", 0);
  const double p_avail = param_double(s, "p_avail", c.muscles.main.fatigue.p_avail);
  COG_REQUIRE(std::isfinite(p_avail) && p_avail > 0, s.name() << ": p_avail must be > 0 W, got " << p_avail);
  c.muscles.main.fatigue.p_avail = p_avail;  // every non-postural muscle's metabolic influx
  COG_REQUIRE(c.muscles.hold_return_tau_s >= 0 && std::isfinite(c.muscles.hold_return_tau_s),
              s.name() << ": hold_return must be >= 0 s (0 = held set points stay)");
  return c;
}

ModuleDecl declare(const msg::ModuleSpec& s) {
  const auto c = config(s);
  ModuleDecl d;
  d.ports.push_back(inport("STATE.theta", vector_type(kPotJoints, pot_labels())));
  d.ports.push_back(inport("STATE.torso", vector_type(kTorsoJoints, torso_labels())));
  d.ports.push_back(inport("VEL.muscles", type_of("cog.msg.MaskedCommand"), "masked_merge"));
  d.ports.push_back(inport("CTL.damping", vector_type(kCogMuscles, muscle_labels())));
  d.ports.push_back(inport("CTL.bias", vector_type(kCogMuscles, muscle_labels())));
  d.ports.push_back(inport("CTL.coupling", vector_type(1, {"complex"})));  // 0 pulleys, 1 Appendix A
  d.ports.push_back(outport("STATE.torque", vector_type(kCogJoints, joint_labels())));
  for (const char* n : {"STATE.length", "STATE.force", "STATE.discomfort", "STATE.efficiency"})
    d.ports.push_back(outport(n, vector_type(kCogMuscles, muscle_labels())));
  d.ports.push_back(outport("STATE.joints", vector_type(kCogJoints, joint_labels())));
  const auto j = joint_labels();
  d.ports.push_back(outport("STATE.arm", vector_type(6, {j.begin(), j.begin() + 6})));
  d.ports.push_back(outport("STATE.hand", vector_type(2, {"r_paddle", "r_thumb"})));
  d.rate_hz = c.rate;
  return d;
}

class MspringsBody : public Body {
 public:
  explicit MspringsBody(const msg::ModuleSpec& s) : c_(config(s)), complex_(param_int(s, "complex", 0) == 1) {}

  void start(BodyContext& ctx) override {
    for (const char* n : {"STATE.theta", "STATE.torso", "VEL.muscles", "CTL.damping", "CTL.bias", "STATE.torque",
                          "STATE.length", "STATE.force", "STATE.discomfort", "STATE.efficiency", "STATE.joints",
                          "STATE.arm", "STATE.hand", "CTL.coupling"})
      port_.push_back(ctx.port(n));
    ctx.set_status("waiting for STATE.theta and STATE.torso");
  }

  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port == port_[2]) {
      const auto* m = ctx.take(port).as<msg::MaskedCommand>();
      if (!m || !ready_) {
        ++ignored_;
        return;
      }
      MaskedCommand cmd;
      cmd.t = m->t();
      cmd.mask = m->mask();
      cmd.velocity = Eigen::Map<const Eigen::VectorXd>(m->velocity().data(), m->velocity_size());
      cmd.stiffness = Eigen::Map<const Eigen::VectorXd>(m->stiffness().data(), m->stiffness_size());
      body_muscles_command(c_.muscles, s_, cmd, ctx.now());
    } else if (port == port_[13]) {  // switch the skeletal model at run time
      const auto* v = ctx.take(port).as<msg::Vector>();
      if (!ready_ || !v || v->v_size() != 1 || (v->v(0) != 0.0 && v->v(0) != 1.0)) {
        ++s_.rejected;
        s_.last_rejection = "CTL.coupling takes 0 (simple) or 1 (complex)";
        return;
      }
      const bool complex = v->v(0) == 1.0;
      if (complex == complex_) return;
      body_muscles_set_coupling(c_.muscles, s_, complex, th_prev_);
      complex_ = complex;
    } else if (port == port_[3] || port == port_[4]) {
      const auto* v = ctx.take(port).as<msg::Vector>();
      if (!ready_ || !v) return;
      try {
        const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(v->v().data(), v->v_size());
        if (port == port_[3]) body_muscles_set_damping(c_.muscles, s_, x);
        else body_muscles_set_bias(c_.muscles, s_, x);
      } catch (const cog::InputError& e) {
        ++s_.rejected;
        s_.last_rejection = e.what();
      }
    }
  }

  void on_tick(BodyContext& ctx) override {
    const double now = ctx.now();
    Eigen::VectorXd th;
    double tp = 0, tt = 0;
    if (!read_joints(ctx, port_[0], port_[1], th, tp, tt)) {
      ++bad_theta_;
      return;
    }
    if (!ready_) {
      s_ = body_muscles_init(c_.muscles, th);
      th_prev_ = th;
      th_dot_ = Eigen::VectorXd::Zero(th.size());
      tp_prev_ = tp;
      tt_prev_ = tt;
      last_t_ = now - 1.0 / c_.rate;
      next_out_ = now;
      ready_ = true;
    }
    update_velocity(th, 0, kPotJoints, tp, tp_prev_);
    update_velocity(th, kPotJoints, kTorsoJoints, tt, tt_prev_);
    const double dt = std::clamp(now - last_t_, 1e-6, 0.1);
    last_t_ = now;
    const Eigen::VectorXd tau = body_muscles_step(c_.muscles, s_, th, th_dot_, now, dt);
    ctx.emit(port_[5], vector_payload(now, tau));
    if (now + 1e-9 >= next_out_) {
      next_out_ += 1.0 / c_.out_rate;
      if (next_out_ < now) next_out_ = now + 1.0 / c_.out_rate;
      ctx.emit(port_[6], vector_payload(now, body_muscles_length(c_.muscles, s_)));
      ctx.emit(port_[7], vector_payload(now, body_muscles_force(c_.muscles, s_)));
      ctx.emit(port_[8], vector_payload(now, body_muscles_discomfort(c_.muscles, s_)));
      ctx.emit(port_[9], vector_payload(now, body_muscles_efficiency(c_.muscles, s_)));
      ctx.emit(port_[10], vector_payload(now, th));
      ctx.emit(port_[11], vector_payload(now, th.head(6)));
      Eigen::VectorXd hand(2);
      hand << th[cog_joint("r_paddle")], th[cog_joint("r_thumb")];  // pamet's hand order (Paddle, Thumb)
      ctx.emit(port_[12], vector_payload(now, hand));
      report(ctx);
    }
  }

 private:
  // θ̇ of joints [j0, j0+n): the difference of successive samples, low-passed (vel_tau).
  void update_velocity(const Eigen::VectorXd& th, int j0, int n, double t, double& t_prev) {
    if (!(t > t_prev)) return;  // no new sample: keep the estimate
    const double dt = t - t_prev;
    const double a = c_.vel_tau > 0 ? 1.0 - std::exp(-dt / c_.vel_tau) : 1.0;
    const Eigen::VectorXd raw = (th.segment(j0, n) - th_prev_.segment(j0, n)) / dt;
    th_dot_.segment(j0, n) += a * (raw - th_dot_.segment(j0, n));
    th_prev_.segment(j0, n) = th.segment(j0, n);
    t_prev = t;
  }

  void report(BodyContext& ctx) {
    const Eigen::VectorXd k = body_muscles_stiffness(c_.muscles, s_);
    int active = 0;
    for (int i = 0; i < k.size(); ++i) active += k[i] > 1e-3;
    char buf[96];
    std::snprintf(buf, sizeof buf, "coupling=%s stiff=%d accepted=%llu rejected=%llu", complex_ ? "complex" : "simple",
                  active,
                  static_cast<unsigned long long>(s_.accepted), static_cast<unsigned long long>(s_.rejected));
    std::string st = buf;
    const Eigen::VectorXd eff = body_muscles_efficiency(c_.muscles, s_);
    for (Eigen::Index i = 0; i < eff.size(); ++i)  // fatigued muscles, worth a look
      if (eff[i] < 0.8) {
        std::snprintf(buf, sizeof buf, " %s=%.2f", cog_muscle_names()[i].c_str(), eff[i]);
        st += (st.find(" fatigued:") == std::string::npos ? " fatigued:" : "") + std::string(buf);
      }
    if (ignored_) st += " ignored=" + std::to_string(ignored_);
    if (!s_.last_rejection.empty()) st += " last: " + s_.last_rejection;
    ctx.set_status(st);
  }

  MspringsConfig c_;
  bool complex_;
  BodyMusclesState s_;
  std::vector<std::size_t> port_;
  bool ready_ = false;
  Eigen::VectorXd th_prev_, th_dot_;
  double tp_prev_ = 0, tt_prev_ = 0, last_t_ = 0, next_out_ = 0;
  std::uint64_t bad_theta_ = 0, ignored_ = 0;
};

}  // namespace

ModuleKind msprings_kind() {
  return ModuleKind{"motor/msprings", "virtual muscles: 500 Hz spring loop, masked velocity/stiffness commands",
                    declare, [](const msg::ModuleSpec& s) -> std::unique_ptr<Body> {
                      return std::make_unique<MspringsBody>(s);
                    }};
}

}  // namespace cog::meso
