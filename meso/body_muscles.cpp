#include "meso/body_muscles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/check.hpp"
#include "meso/cog_body.hpp"

namespace cog::meso {
namespace {

bool is_postural(const BodyMusclesParams& p, int i) { return (p.postural_mask >> i) & 1u; }

// The entries of v for the muscles of one aggregate (postural or not), zeros elsewhere.
Eigen::VectorXd part(const BodyMusclesParams& p, const Eigen::VectorXd& v, bool postural) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(v.size());
  for (int i = 0; i < v.size(); ++i)
    if (is_postural(p, i) == postural) out[i] = v[i];
  return out;
}

Eigen::VectorXd pick(const BodyMusclesParams& p, const Eigen::VectorXd& main, const Eigen::VectorXd& post) {
  Eigen::VectorXd out = main;
  for (int i = 0; i < out.size(); ++i)
    if (is_postural(p, i)) out[i] = post[i];
  return out;
}

MaskedCommand empty_command(int n, double t) {
  MaskedCommand c;
  c.t = t;
  c.velocity = Eigen::VectorXd::Zero(n);
  c.stiffness = Eigen::VectorXd::Zero(n);
  return c;
}

// The skeleton-dependent constants of p on skeleton `sk`: each muscle's length at the rest
// posture (l_rest) and its set-point bounds, its length over the corners of its joints'
// ranges (the joints with a simple-model radius), rest elsewhere, ± setpoint_margin.
void skeleton_constants(const SkeletalModel& sk, BodyMusclesParams& p) {
  Eigen::MatrixXd r;
  sk.evaluate(p.rest, p.l_rest, r);
  const Eigen::MatrixXd radii = cog_simple_radii();
  const auto& ranges = cog_joint_ranges();
  p.l0_min.setConstant(kCogMuscles, std::numeric_limits<double>::infinity());
  p.l0_max.setConstant(kCogMuscles, -std::numeric_limits<double>::infinity());
  for (int m = 0; m < kCogMuscles; ++m) {
    std::vector<int> joints;
    for (int j = 0; j < kCogJoints; ++j)
      if (radii(m, j) != 0) joints.push_back(j);
    for (unsigned corner = 0; corner < (1u << joints.size()); ++corner) {
      Eigen::VectorXd th = p.rest, l;
      for (std::size_t k = 0; k < joints.size(); ++k) th[joints[k]] = ranges[joints[k]][corner >> k & 1u];
      sk.evaluate(th, l, r);
      p.l0_min[m] = std::min(p.l0_min[m], l[m] - p.setpoint_margin);
      p.l0_max[m] = std::max(p.l0_max[m], l[m] + p.setpoint_margin);
    }
  }
}

}  // namespace

BodyMusclesParams body_muscles_params(bool complex_coupling, double torso_k, double postural_p_avail, bool hold) {
  BodyMusclesParams p;
  p.main = cog_msprings_params(complex_coupling);
  p.postural = p.main;
  for (const char* m : {"HipA", "HipB", "Yoke"}) p.postural_mask |= std::uint64_t{1} << cog_muscle(m);
  double k_max = 0;
  for (int i = 0; i < kCogMuscles; ++i)
    if (is_postural(p, i)) k_max = std::max(k_max, p.main.max_stiffness[i]);
  COG_REQUIRE(std::isfinite(torso_k) && torso_k >= 0 && torso_k <= k_max,
              "msprings: torso_k must be in [0, " << k_max << "] N·m/rad, got " << torso_k);
  COG_REQUIRE(std::isfinite(postural_p_avail) && postural_p_avail > 0,
              "msprings: torso_p_avail must be > 0 W, got " << postural_p_avail);
  p.postural.fatigue.p_avail = postural_p_avail;
  validate(p.postural);
  p.torso_k = torso_k;
  p.hold = hold;
  p.hold_after_s = 0.75 * p.main.timing.silence_s;
  p.upright = Eigen::VectorXd::Zero(kCogJoints);
  p.rest = p.upright;
  for (int side : {0, 6}) {  // ShA ShB ShC El WrA WrB of each arm
    p.rest[side + 0] = 0.1;
    p.rest[side + 1] = 0.15;
    p.rest[side + 3] = 0.4;
  }
  p.rest[cog_joint("r_thumb")] = 0.2;
  p.rest[cog_joint("r_paddle")] = 0.5;
  skeleton_constants(*p.main.skeleton, p);
  return p;
}

BodyMusclesState body_muscles_init(const BodyMusclesParams& p, const Eigen::VectorXd& theta) {
  BodyMusclesState s;
  s.main = msprings_init(p.main, theta);
  s.postural = msprings_init(p.postural, theta);
  s.main.damping = part(p, p.main.damping, false);
  s.postural.damping = part(p, p.postural.damping, true);
  const int n = p.main.skeleton->num_muscles();
  s.ext_t = Eigen::VectorXd::Constant(n, -1.0);
  s.ext_k = Eigen::VectorXd::Zero(n);
  s.torque = Eigen::VectorXd::Zero(p.main.skeleton->num_joints());
  return s;
}

bool body_muscles_command(const BodyMusclesParams& p, BodyMusclesState& s, MaskedCommand cmd, double now) {
  try {
    validate_command(p.main, cmd);
    COG_REQUIRE(std::isfinite(now) && now >= 0, "masked command: arrival time must be finite and >= 0");
  } catch (const cog::InputError& e) {
    ++s.rejected;
    s.last_rejection = e.what();
    return false;
  }
  cmd.t = now;
  MaskedCommand m = cmd, q = cmd;
  m.mask = cmd.mask & ~p.postural_mask;
  q.mask = cmd.mask & p.postural_mask;
  if (m.mask) COG_CHECK(msprings_command(p.main, s.main, m), s.main.last_rejection);
  if (q.mask) COG_CHECK(msprings_command(p.postural, s.postural, q), s.postural.last_rejection);
  for (int i = 0; i < cmd.velocity.size(); ++i) {
    if (!((cmd.mask >> i) & 1u)) continue;
    s.ext_t[i] = now;
    s.ext_k[i] = cmd.stiffness[i];
  }
  ++s.accepted;
  return true;
}

void body_muscles_set_damping(const BodyMusclesParams& p, BodyMusclesState& s, const Eigen::VectorXd& b) {
  msprings_set_damping(p.main, s.main, b);  // validates the whole vector; throws before any change
  s.main.damping = part(p, b, false);
  s.postural.damping = part(p, b, true);
}

void body_muscles_set_coupling(BodyMusclesParams& p, BodyMusclesState& s, bool complex, const Eigen::VectorXd& theta) {
  std::shared_ptr<const SkeletalModel> model;
  if (complex)
    model = cog_complex_coupling();
  else
    model = cog_simple_coupling();
  MspringsParams main = p.main, postural = p.postural;
  MspringsState ms = s.main, ps = s.postural;
  msprings_set_skeleton(main, ms, model, theta);
  msprings_set_skeleton(postural, ps, model, theta);
  skeleton_constants(*model, p);
  p.main = std::move(main);
  p.postural = std::move(postural);
  s.main = std::move(ms);
  s.postural = std::move(ps);
}

void body_muscles_set_bias(const BodyMusclesParams& p, BodyMusclesState& s, const Eigen::VectorXd& f0) {
  msprings_set_bias(p.main, s.main, f0);
  s.main.bias = part(p, f0, false);
  s.postural.bias = part(p, f0, true);
}

Eigen::VectorXd body_muscles_step(const BodyMusclesParams& p, BodyMusclesState& s, const Eigen::VectorXd& theta,
                                  const Eigen::VectorXd& theta_dot, double t, double dt) {
  const int nm = p.main.skeleton->num_muscles(), nj = p.main.skeleton->num_joints();
  // The checks msprings_step makes, first, so the standing commands below are not issued
  // for a step that would be refused.
  COG_REQUIRE(theta.size() == nj && theta.allFinite() && theta_dot.size() == nj && theta_dot.allFinite(),
              "msprings: need " << nj << " finite joint angles and velocities");
  COG_REQUIRE(std::isfinite(dt) && dt > 0 && dt <= 0.1, "msprings: dt must be in (0, 0.1] s, got " << dt);
  COG_REQUIRE(std::isfinite(t) && (!s.main.stepped || t >= s.main.t), "msprings: time " << t << " is before the last step");
  MaskedCommand cm = empty_command(nm, t), cq = empty_command(nm, t);
  Eigen::VectorXd l_up;
  for (int i = 0; i < nm; ++i) {
    const double silent = s.ext_t[i] < 0 ? std::numeric_limits<double>::infinity() : t - s.ext_t[i];
    const bool post = is_postural(p, i);
    MaskedCommand& c = post ? cq : cm;
    if (p.hold && s.ext_t[i] >= 0 && silent > p.hold_after_s) {
      c.mask |= std::uint64_t{1} << i;  // hold: set point stays (or returns to rest), last stiffness
      c.stiffness[i] = s.ext_k[i];
      if (p.hold_return_tau_s > 0 && !post)
        c.velocity[i] = std::clamp((p.l_rest[i] - s.main.l0[i]) / p.hold_return_tau_s, -p.tonic_max_v, p.tonic_max_v);
    } else if (post && p.torso_k > 0 && silent > p.main.timing.silence_s) {
      if (l_up.size() == 0) {
        Eigen::VectorXd th_up = theta;
        for (int j : {cog_joint("hip_a"), cog_joint("hip_b"), cog_joint("yoke")}) th_up[j] = p.upright[j];
        Eigen::MatrixXd r;
        p.postural.skeleton->evaluate(th_up, l_up, r);
      }
      c.mask |= std::uint64_t{1} << i;  // tonic: back to the upright length
      c.velocity[i] = std::clamp((l_up[i] - s.postural.l0[i]) / p.tonic_tau_s, -p.tonic_max_v, p.tonic_max_v);
      c.stiffness[i] = std::min(p.torso_k, p.postural.max_stiffness[i]);
    }
  }
  if (cm.mask) COG_CHECK(msprings_command(p.main, s.main, cm), s.main.last_rejection);
  if (cq.mask) COG_CHECK(msprings_command(p.postural, s.postural, cq), s.postural.last_rejection);
  const Eigen::VectorXd a = msprings_step(p.main, s.main, theta, theta_dot, t, dt);
  if (p.clamp_setpoints) s.main.l0 = s.main.l0.cwiseMax(p.l0_min).cwiseMin(p.l0_max);
  const Eigen::VectorXd b = msprings_step(p.postural, s.postural, theta, theta_dot, t, dt);
  s.torque = (a + b).cwiseMax(-p.main.torque_limit).cwiseMin(p.main.torque_limit);
  return s.torque;
}

Eigen::VectorXd body_muscles_length(const BodyMusclesParams& p, const BodyMusclesState& s) {
  return pick(p, s.main.length, s.postural.length);
}
Eigen::VectorXd body_muscles_force(const BodyMusclesParams& p, const BodyMusclesState& s) {
  return pick(p, s.main.force, s.postural.force);
}
Eigen::VectorXd body_muscles_discomfort(const BodyMusclesParams& p, const BodyMusclesState& s) {
  return pick(p, s.main.discomfort, s.postural.discomfort);
}
Eigen::VectorXd body_muscles_efficiency(const BodyMusclesParams& p, const BodyMusclesState& s) {
  return pick(p, s.main.efficiency, s.postural.efficiency);
}
Eigen::VectorXd body_muscles_stiffness(const BodyMusclesParams& p, const BodyMusclesState& s) {
  return pick(p, s.main.k_eff, s.postural.k_eff);
}

}  // namespace cog::meso
