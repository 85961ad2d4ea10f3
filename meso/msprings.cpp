#include "meso/msprings.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"
#include "meso/cog_body.hpp"

namespace cog::meso {
namespace {

bool nonneg(const Eigen::VectorXd& v) { return v.allFinite() && (v.array() >= 0).all(); }

void check_theta(const MspringsParams& p, const Eigen::VectorXd& theta, const char* what) {
  COG_REQUIRE(theta.size() == p.skeleton->num_joints(),
              "msprings: " << what << " has " << theta.size() << " entries, expected " << p.skeleton->num_joints());
  COG_REQUIRE(theta.allFinite(), "msprings: " << what << " must be finite");
}

}  // namespace

void validate(const MspringsParams& p) {
  COG_REQUIRE(p.skeleton != nullptr, "msprings params: no skeletal model");
  const int nm = p.skeleton->num_muscles(), nj = p.skeleton->num_joints();
  COG_REQUIRE(nm <= 64, "msprings params: at most 64 muscles fit a mask, got " << nm);
  COG_REQUIRE(static_cast<int>(p.muscle_names.size()) == nm, "msprings params: need one name per muscle");
  for (const Eigen::VectorXd* v : {&p.damping, &p.max_damping, &p.max_stiffness, &p.max_velocity, &p.max_bias})
    COG_REQUIRE(v->size() == nm && nonneg(*v), "msprings params: per-muscle limits need " << nm
                                                                                         << " finite values >= 0");
  COG_REQUIRE((p.damping.array() <= p.max_damping.array()).all(), "msprings params: damping above max_damping");
  COG_REQUIRE(p.torque_limit.size() == nj && nonneg(p.torque_limit),
              "msprings params: torque_limit needs " << nj << " finite values >= 0");
  validate(p.fatigue);
  COG_REQUIRE(p.timing.silence_s > 0 && p.timing.limp_tau_s > 0 && p.timing.wake_tau_s > 0,
              "msprings params: timing constants must be > 0");
  COG_REQUIRE(std::isfinite(p.rate_hz) && p.rate_hz > 0, "msprings params: rate_hz must be > 0");
}

MspringsParams cog_msprings_params(bool complex_coupling) {
  MspringsParams p;
  if (complex_coupling) p.skeleton = cog_complex_coupling();
  else p.skeleton = cog_simple_coupling();
  p.muscle_names.assign(cog_muscle_names().begin(), cog_muscle_names().end());
  const int n = kCogMuscles;
  p.damping.resize(n);
  p.max_stiffness.resize(n);
  p.max_bias.resize(n);
  // ShA ShB ShC El WrA WrB Biceps Paddle Thumb HipA HipB Yoke LShA LShB LShC LEl LWrA LWrB
  p.damping << 0.5, 0.5, 0.3, 0.4, 0.1, 0.1, 0.3, 0.05, 0.05, 3, 3, 2, 0.5, 0.5, 0.3, 0.4, 0.1, 0.1;
  p.max_stiffness << 30, 30, 20, 30, 8, 8, 30, 3, 3, 100, 100, 60, 30, 30, 20, 30, 8, 8;
  p.max_bias << 15, 15, 8, 10, 3, 3, 10, 1, 1, 40, 40, 20, 15, 15, 8, 10, 3, 3;
  p.max_damping = 10.0 * p.damping;
  p.max_velocity = Eigen::VectorXd::Constant(n, 10.0);
  p.torque_limit = cog_torque_limits();
  p.fatigue = thesis_fatigue_params();
  validate(p);
  return p;
}

MspringsState msprings_init(const MspringsParams& p, const Eigen::VectorXd& theta) {
  validate(p);
  check_theta(p, theta, "theta");
  const int nm = p.skeleton->num_muscles(), nj = p.skeleton->num_joints();
  MspringsState s;
  p.skeleton->evaluate(theta, s.length, s.moment_arms);
  s.l0 = s.length;
  s.v_cmd = s.k_cmd = s.k_eff = s.bias = Eigen::VectorXd::Zero(nm);
  s.damping = p.damping;
  s.last_cmd_t = Eigen::VectorXd::Constant(nm, -1.0);
  s.stores.assign(nm, fatigue_full(p.fatigue));
  s.length_rate = s.force_required = s.force = s.power = s.discomfort = Eigen::VectorXd::Zero(nm);
  s.efficiency = Eigen::VectorXd::Ones(nm);
  s.torque = Eigen::VectorXd::Zero(nj);
  return s;
}

void validate_command(const MspringsParams& p, const MaskedCommand& cmd) {
  const int nm = p.skeleton->num_muscles();
  COG_REQUIRE(std::isfinite(cmd.t) && cmd.t >= 0, "masked command: time must be finite and >= 0");
  COG_REQUIRE(nm == 64 || (cmd.mask >> nm) == 0,
              "masked command: mask 0x" << std::hex << cmd.mask << std::dec << " addresses muscles beyond " << nm);
  COG_REQUIRE(cmd.velocity.size() == nm && cmd.stiffness.size() == nm,
              "masked command: velocity and stiffness need " << nm << " entries, got " << cmd.velocity.size()
                                                             << " and " << cmd.stiffness.size());
  for (int i = 0; i < nm; ++i) {
    if (!((cmd.mask >> i) & 1u)) continue;
    const double v = cmd.velocity[i], k = cmd.stiffness[i];
    COG_REQUIRE(std::isfinite(v) && std::isfinite(k), "masked command: non-finite value for muscle " << i);
    COG_REQUIRE(std::abs(v) <= p.max_velocity[i],
                "masked command: velocity " << v << " of muscle " << i << " exceeds " << p.max_velocity[i]);
    COG_REQUIRE(k >= 0 && k <= p.max_stiffness[i],
                "masked command: stiffness " << k << " of muscle " << i << " outside [0, " << p.max_stiffness[i]
                                             << "]");
  }
}

bool msprings_command(const MspringsParams& p, MspringsState& s, const MaskedCommand& cmd) {
  try {
    validate_command(p, cmd);
  } catch (const cog::InputError& e) {
    ++s.commands_rejected;
    s.last_rejection = e.what();
    return false;
  }
  for (int i = 0; i < p.skeleton->num_muscles(); ++i) {
    if (!((cmd.mask >> i) & 1u)) continue;
    if (cmd.t < s.last_cmd_t[i]) continue;  // older than what this muscle already has
    if (!muscle_active(p.timing, s.last_cmd_t[i], cmd.t)) s.l0[i] = s.length[i];  // waking up
    s.v_cmd[i] = cmd.velocity[i];
    s.k_cmd[i] = cmd.stiffness[i];
    s.last_cmd_t[i] = cmd.t;
  }
  ++s.commands_accepted;
  return true;
}

void msprings_set_damping(const MspringsParams& p, MspringsState& s, const Eigen::VectorXd& b) {
  COG_REQUIRE(b.size() == p.skeleton->num_muscles() && b.allFinite(),
              "msprings: damping needs " << p.skeleton->num_muscles() << " finite values");
  COG_REQUIRE((b.array() >= 0).all() && (b.array() <= p.max_damping.array()).all(),
              "msprings: damping outside [0, max_damping]");
  s.damping = b;
}

void msprings_set_bias(const MspringsParams& p, MspringsState& s, const Eigen::VectorXd& f0) {
  COG_REQUIRE(f0.size() == p.skeleton->num_muscles() && f0.allFinite(),
              "msprings: bias needs " << p.skeleton->num_muscles() << " finite values");
  COG_REQUIRE((f0.array().abs() <= p.max_bias.array()).all(), "msprings: |bias| above max_bias");
  s.bias = f0;
}

void msprings_set_skeleton(MspringsParams& p, MspringsState& s, std::shared_ptr<const SkeletalModel> skeleton,
                           const Eigen::VectorXd& theta) {
  COG_REQUIRE(skeleton != nullptr, "msprings: null skeletal model");
  COG_REQUIRE(skeleton->num_muscles() == p.skeleton->num_muscles() && skeleton->num_joints() == p.skeleton->num_joints(),
              "msprings: new skeletal model has " << skeleton->num_muscles() << " muscles / " << skeleton->num_joints()
                                                  << " joints, expected " << p.skeleton->num_muscles() << " / "
                                                  << p.skeleton->num_joints());
  check_theta(p, theta, "theta");
  Eigen::VectorXd l_old, l_new;
  Eigen::MatrixXd r_old, r_new;
  p.skeleton->evaluate(theta, l_old, r_old);
  skeleton->evaluate(theta, l_new, r_new);
  s.l0 = l_new - (l_old - s.l0);
  s.length = l_new;
  s.moment_arms = r_new;
  p.skeleton = std::move(skeleton);
}

Eigen::VectorXd msprings_step(const MspringsParams& p, MspringsState& s, const Eigen::VectorXd& theta,
                              const Eigen::VectorXd& theta_dot, double t, double dt) {
  check_theta(p, theta, "theta");
  check_theta(p, theta_dot, "theta_dot");
  COG_REQUIRE(std::isfinite(dt) && dt > 0 && dt <= 0.1, "msprings: dt must be in (0, 0.1] s, got " << dt);
  COG_REQUIRE(std::isfinite(t) && (!s.stepped || t >= s.t), "msprings: time " << t << " is before the last step");
  const int nm = p.skeleton->num_muscles();
  p.skeleton->evaluate(theta, s.length, s.moment_arms);
  s.length_rate.noalias() = s.moment_arms * theta_dot;
  for (int i = 0; i < nm; ++i) {
    const bool active = muscle_active(p.timing, s.last_cmd_t[i], t);
    if (!active) s.v_cmd[i] = 0.0;
    const double target = active ? s.k_cmd[i] : 0.0;
    s.k_eff[i] = ramp_stiffness(s.k_eff[i], target, active ? p.timing.wake_tau_s : p.timing.limp_tau_s, dt);
    s.l0[i] += s.v_cmd[i] * dt;
    const double f = spring_force(s.k_eff[i], s.length[i], s.l0[i], s.damping[i], s.length_rate[i], s.bias[i]);
    const FatigueOutput fo = fatigue_step(p.fatigue, s.stores[i], f, s.length_rate[i], s.k_eff[i], dt);
    s.force_required[i] = f;
    s.force[i] = fo.efficiency * f;
    s.power[i] = fo.power;
    s.efficiency[i] = fo.efficiency;
    s.discomfort[i] = fo.discomfort;
  }
  s.torque.noalias() = s.moment_arms.transpose() * s.force;
  s.torque = s.torque.cwiseMax(-p.torque_limit).cwiseMin(p.torque_limit);
  s.t = t;
  s.stepped = true;
  return s.torque;
}

}  // namespace cog::meso
