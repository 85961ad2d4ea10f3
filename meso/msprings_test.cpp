#include "meso/msprings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/check.hpp"
#include "meso/cog_body.hpp"

using namespace cog::meso;

namespace {
constexpr double kDt = 0.002;
const int kEl = 3, kElbow = 3, kShA = 0;

MaskedCommand cmd(double t, std::uint64_t mask, double v, double k) {
  MaskedCommand c;
  c.t = t;
  c.mask = mask;
  c.velocity = Eigen::VectorXd::Constant(kCogMuscles, v);
  c.stiffness = Eigen::VectorXd::Constant(kCogMuscles, k);
  return c;
}

Eigen::VectorXd zeros() { return Eigen::VectorXd::Zero(kCogJoints); }

// Runs from t0 to t1 at 500 Hz with fixed posture, re-sending c every 0.02 s if given.
void run(const MspringsParams& p, MspringsState& s, const Eigen::VectorXd& th, double t0, double t1,
         const MaskedCommand* c = nullptr) {
  const int n = static_cast<int>(std::lround((t1 - t0) / kDt));
  for (int i = 1; i <= n; ++i) {
    const double t = t0 + i * kDt;
    if (c && i % 10 == 0) {
      MaskedCommand cc = *c;
      cc.t = t;
      ASSERT_TRUE(msprings_command(p, s, cc)) << s.last_rejection;
    }
    msprings_step(p, s, th, zeros(), t, kDt);
  }
}

bool same(const MspringsState& a, const MspringsState& b) {
  return a.l0 == b.l0 && a.v_cmd == b.v_cmd && a.k_cmd == b.k_cmd && a.k_eff == b.k_eff &&
         a.last_cmd_t == b.last_cmd_t && a.damping == b.damping && a.bias == b.bias && a.t == b.t;
}
}  // namespace

TEST(Msprings, LimpAtStart) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  Eigen::VectorXd th = zeros();
  th[kElbow] = 0.7;
  const Eigen::VectorXd tau = msprings_step(p, s, th, zeros(), kDt, kDt);
  EXPECT_EQ(tau.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Msprings, SpringTorqueAfterWakeRamp) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  const auto c = cmd(0.0, 1u << kEl, 0.0, 10.0);
  ASSERT_TRUE(msprings_command(p, s, c));
  run(p, s, zeros(), 0.0, 1.0, &c);  // set point stays at l = 0
  const double k = 10.0 * (1.0 - std::exp(-1.0 / p.timing.wake_tau_s));
  EXPECT_NEAR(s.k_eff[kEl], k, 1e-9);
  Eigen::VectorXd th = zeros();
  th[kElbow] = 0.1;
  const Eigen::VectorXd tau = msprings_step(p, s, th, zeros(), 1.0 + kDt, kDt);
  const double k2 = k + (10.0 - k) * (1.0 - std::exp(-kDt / p.timing.wake_tau_s));
  // Fatigue is still within the free short-term store: φ = 1. τ = -K·0.1·r, r = 1.
  EXPECT_NEAR(tau[kElbow], -k2 * 0.1, 1e-9);
  EXPECT_NEAR(tau.norm(), std::abs(tau[kElbow]), 1e-12);
}

TEST(Msprings, VelocityCommandMovesSetPoint) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  const auto c = cmd(0.0, 1u << kShA, 0.5, 5.0);
  ASSERT_TRUE(msprings_command(p, s, c));
  run(p, s, zeros(), 0.0, 1.0, &c);
  EXPECT_NEAR(s.l0[kShA], 0.5, 1e-9);  // 0.5 units/s for 1 s
  EXPECT_DOUBLE_EQ(s.l0[kEl], 0.0);    // unmasked muscles untouched
  EXPECT_GT(s.torque[0], 0.0);         // pulls r_sh_a toward the raised set point
}

TEST(Msprings, SilenceBelowFiveHertzGoesLimpAndWakesAtCurrentLength) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  const auto c = cmd(0.0, 1u << kEl, 0.0, 10.0);
  ASSERT_TRUE(msprings_command(p, s, c));
  run(p, s, zeros(), 0.0, 2.0, &c);  // last command at t = 2.0
  const double k_full = s.k_eff[kEl];
  run(p, s, zeros(), 2.0, 2.19);     // still alive: within 0.2 s
  EXPECT_NEAR(s.k_eff[kEl], k_full + (10 - k_full) * (1 - std::exp(-0.19 / p.timing.wake_tau_s)), 1e-9);
  run(p, s, zeros(), 2.19, 2.21);    // the stream is now slower than 5 Hz
  const double k_at_silence = s.k_eff[kEl];
  EXPECT_LT(k_at_silence, 10.0);
  run(p, s, zeros(), 2.21, 2.21 + p.timing.limp_tau_s);
  EXPECT_NEAR(s.k_eff[kEl], k_at_silence * std::exp(-1.0), 1e-9);
  run(p, s, zeros(), 2.71, 6.0);
  EXPECT_LT(s.k_eff[kEl], 1e-2);
  // Meanwhile the trainer moved the elbow; commands return: no jump in force.
  Eigen::VectorXd th = zeros();
  th[kElbow] = 1.2;
  msprings_step(p, s, th, zeros(), 6.002, kDt);
  ASSERT_TRUE(msprings_command(p, s, cmd(6.004, 1u << kEl, 0.0, 10.0)));
  EXPECT_NEAR(s.l0[kEl], 1.2, 1e-12);
  const Eigen::VectorXd tau = msprings_step(p, s, th, zeros(), 6.004, kDt);
  EXPECT_NEAR(tau[kElbow], 0.0, 1e-12);
}

TEST(Msprings, BicepsCouplesShoulderAndElbow) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  ASSERT_TRUE(msprings_command(p, s, cmd(0.0, 1u << 6, 0.0, 10.0)));
  Eigen::VectorXd th = zeros();
  th[kElbow] = 0.2;  // stretches the biceps by 0.5·0.2 = 0.1 units
  const Eigen::VectorXd tau = msprings_step(p, s, th, zeros(), kDt, kDt);
  const double k = 10.0 * (1 - std::exp(-kDt / p.timing.wake_tau_s));
  EXPECT_NEAR(tau[kElbow], -k * 0.1 * 0.5, 1e-12);
  EXPECT_NEAR(tau[0], -k * 0.1 * 0.6, 1e-12);
}

TEST(Msprings, DampingAndBiasInputs) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  Eigen::VectorXd b = p.damping, f0 = Eigen::VectorXd::Zero(kCogMuscles);
  b[kEl] = 2.0;
  f0[kEl] = 0.75;
  msprings_set_damping(p, s, b);
  msprings_set_bias(p, s, f0);
  Eigen::VectorXd thd = zeros();
  thd[kElbow] = 0.5;
  const Eigen::VectorXd tau = msprings_step(p, s, zeros(), thd, kDt, kDt);
  // Limp: F = -B·l̇ + F0 for El, plus the limp Biceps' damping (r = 0.5 on the elbow).
  EXPECT_NEAR(tau[kElbow], -2.0 * 0.5 + 0.75 + 0.5 * (-p.damping[6] * 0.5 * 0.5), 1e-12);
  Eigen::VectorXd bad = b;
  bad[0] = -1;
  EXPECT_THROW(msprings_set_damping(p, s, bad), cog::InputError);
  bad[0] = NAN;
  EXPECT_THROW(msprings_set_damping(p, s, bad), cog::InputError);
  Eigen::VectorXd badf = f0;
  badf[1] = 1e6;
  EXPECT_THROW(msprings_set_bias(p, s, badf), cog::InputError);
  EXPECT_THROW(msprings_set_bias(p, s, Eigen::VectorXd::Zero(3)), cog::InputError);
  EXPECT_EQ(s.damping, b);
  EXPECT_EQ(s.bias, f0);
}

TEST(Msprings, FatigueWeakensForce) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  s.stores[kEl] = FatigueState{0.0, p.fatigue.s_l0 / 4};  // φ = 0.5
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(kCogMuscles);
  f0[kEl] = 2.0;
  msprings_set_bias(p, s, f0);
  const Eigen::VectorXd tau = msprings_step(p, s, zeros(), zeros(), kDt, kDt);
  // P = β·2 = 2 W > P_avail: S_L drains by (2 - P_avail)·dt before φ is taken.
  const double sl = p.fatigue.s_l0 / 4 - (2.0 - p.fatigue.p_avail) * kDt;
  EXPECT_NEAR(tau[kElbow], 2.0 * std::sqrt(sl / p.fatigue.s_l0), 1e-12);
  EXPECT_NEAR(s.discomfort[kEl], 1 - sl / p.fatigue.s_l0, 1e-12);
  EXPECT_DOUBLE_EQ(s.force_required[kEl], 2.0);
}

TEST(Msprings, TorqueClampedToMotorLimit) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  ASSERT_TRUE(msprings_command(p, s, cmd(0.0, 1u << kEl, 0.0, 30.0)));
  run(p, s, zeros(), 0.0, 0.1);
  Eigen::VectorXd th = zeros();
  th[kElbow] = 2.5;  // 30·2.5 ≫ 10 N·m
  const Eigen::VectorXd tau = msprings_step(p, s, th, zeros(), 0.102, kDt);
  EXPECT_DOUBLE_EQ(tau[kElbow], -p.torque_limit[kElbow]);
}

TEST(Msprings, BadCommandsRejectedCountedAndIgnored) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  ASSERT_TRUE(msprings_command(p, s, cmd(0.0, 1u << kEl, 0.1, 5.0)));
  msprings_step(p, s, zeros(), zeros(), kDt, kDt);
  const MspringsState before = s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<MaskedCommand> bad;
  auto c = cmd(0.004, 0b1011, 0.1, 5.0);
  c.velocity[1] = nan;
  bad.push_back(c);
  c = cmd(0.004, 0b1011, 0.1, 5.0);
  c.stiffness[3] = INFINITY;
  bad.push_back(c);
  bad.push_back(cmd(0.004, 1u << kEl, 0.1, 1e5));      // stiffness out of range
  bad.push_back(cmd(0.004, 1u << kEl, 0.1, -1.0));     // negative stiffness
  bad.push_back(cmd(0.004, 1u << kEl, 1e3, 5.0));      // velocity out of range
  bad.push_back(cmd(0.004, 1ull << 40, 0.1, 5.0));     // no such muscle
  bad.push_back(cmd(nan, 1u << kEl, 0.1, 5.0));        // bad time
  c = cmd(0.004, 1u << kEl, 0.1, 5.0);
  c.velocity.resize(5);
  bad.push_back(c);                                    // wrong size
  for (const auto& b : bad) {
    EXPECT_FALSE(msprings_command(p, s, b));
    EXPECT_THROW(validate_command(p, b), cog::InputError);
  }
  EXPECT_EQ(s.commands_rejected, bad.size());
  EXPECT_EQ(s.commands_accepted, 1u);
  EXPECT_FALSE(s.last_rejection.empty());
  EXPECT_TRUE(same(s, before));
  // NaN in an entry the mask does not select is never read.
  c = cmd(0.004, 1u << kEl, 0.1, 5.0);
  c.velocity[0] = nan;
  c.stiffness[2] = nan;
  EXPECT_TRUE(msprings_command(p, s, c));
  const Eigen::VectorXd tau = msprings_step(p, s, zeros(), zeros(), 0.004, kDt);
  EXPECT_TRUE(tau.allFinite());
}

TEST(Msprings, BadStepInputRefusedStateUnchanged) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  msprings_step(p, s, zeros(), zeros(), 1.0, kDt);
  const MspringsState before = s;
  Eigen::VectorXd th = zeros();
  th[2] = NAN;
  EXPECT_THROW(msprings_step(p, s, th, zeros(), 1.002, kDt), cog::InputError);
  EXPECT_THROW(msprings_step(p, s, zeros(), th, 1.002, kDt), cog::InputError);
  EXPECT_THROW(msprings_step(p, s, Eigen::VectorXd::Zero(4), zeros(), 1.002, kDt), cog::InputError);
  EXPECT_THROW(msprings_step(p, s, zeros(), zeros(), 1.002, 0.0), cog::InputError);
  EXPECT_THROW(msprings_step(p, s, zeros(), zeros(), 1.002, 1.0), cog::InputError);
  EXPECT_THROW(msprings_step(p, s, zeros(), zeros(), 0.5, kDt), cog::InputError);
  EXPECT_TRUE(same(s, before));
}

TEST(Msprings, SwitchSkeletonAtRunTime) {
  auto p = cog_msprings_params(false);
  auto s = msprings_init(p, zeros());
  ASSERT_TRUE(msprings_command(p, s, cmd(0.0, (1u << kEl) | (1u << kShA), 0.0, 10.0)));
  run(p, s, zeros(), 0.0, 0.1);
  Eigen::VectorXd th = zeros();
  th[kElbow] = 0.05;
  const Eigen::VectorXd tau_simple = msprings_step(p, s, th, zeros(), 0.102, kDt);
  msprings_set_skeleton(p, s, cog_complex_coupling(), th);
  EXPECT_EQ(p.skeleton->kind(), "complex");
  const Eigen::VectorXd tau_complex = msprings_step(p, s, th, zeros(), 0.104, kDt);
  // The models agree near home, so the torque hardly changes across the switch.
  EXPECT_NEAR(tau_complex[kElbow], tau_simple[kElbow], 0.02);
  EXPECT_LT(tau_simple[kElbow], -0.1);
  // A model of another size is refused and nothing changes.
  auto small = std::make_shared<SimpleCoupling>(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d::Zero());
  const Eigen::VectorXd l0 = s.l0;
  EXPECT_THROW(msprings_set_skeleton(p, s, small, th), cog::InputError);
  EXPECT_EQ(p.skeleton->kind(), "complex");
  EXPECT_EQ(s.l0, l0);
}

TEST(Msprings, StaleEntriesSkipped) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  ASSERT_TRUE(msprings_command(p, s, cmd(1.0, 1u << kEl, 0.3, 4.0)));
  ASSERT_TRUE(msprings_command(p, s, cmd(0.9, (1u << kEl) | (1u << kShA), 0.1, 7.0)));
  EXPECT_DOUBLE_EQ(s.v_cmd[kEl], 0.3);  // the older entry does not overwrite
  EXPECT_DOUBLE_EQ(s.k_cmd[kEl], 4.0);
  EXPECT_DOUBLE_EQ(s.last_cmd_t[kEl], 1.0);
  EXPECT_DOUBLE_EQ(s.k_cmd[kShA], 7.0);  // but it is news for ShA
}

TEST(Msprings, Table71MoversAddressMusclesByIndex) {
  const auto p = cog_msprings_params();
  auto s = msprings_init(p, zeros());
  // Mover Sa+E+ (ShA 3, El 2) at activation 0.1, and the hand's pinch (Paddle -1, Thumb 1).
  MaskedCommand c = cmd(0.0, 0, 0.0, 5.0);
  c.velocity.setZero();
  c.velocity[cog_muscle("ShA")] = 0.3;
  c.velocity[cog_muscle("El")] = 0.2;
  c.velocity[cog_muscle("Paddle")] = -0.1;
  c.velocity[cog_muscle("Thumb")] = 0.1;
  c.stiffness[cog_muscle("Paddle")] = c.stiffness[cog_muscle("Thumb")] = 2.0;
  c.mask = (1u << 0) | (1u << 3) | (1u << 7) | (1u << 8);
  ASSERT_TRUE(msprings_command(p, s, c));
  run(p, s, zeros(), 0.0, 0.5, &c);
  EXPECT_NEAR(s.l0[0], 0.15, 1e-9);
  EXPECT_NEAR(s.l0[3], 0.10, 1e-9);
  EXPECT_NEAR(s.l0[7], -0.05, 1e-9);
  EXPECT_NEAR(s.l0[8], 0.05, 1e-9);
  EXPECT_GT(s.torque[cog_joint("r_sh_a")], 0);
  EXPECT_GT(s.torque[cog_joint("r_elbow")], 0);
  EXPECT_LT(s.torque[cog_joint("r_paddle")], 0);
  EXPECT_GT(s.torque[cog_joint("r_thumb")], 0);
  EXPECT_EQ(s.torque[cog_joint("l_elbow")], 0);
}

TEST(Msprings, ParamsValidated) {
  auto p = cog_msprings_params();
  EXPECT_NO_THROW(validate(p));
  p.torque_limit[0] = NAN;
  EXPECT_THROW(validate(p), cog::InputError);
  p = cog_msprings_params();
  p.max_stiffness.resize(3);
  EXPECT_THROW(validate(p), cog::InputError);
  p = cog_msprings_params();
  p.skeleton = nullptr;
  EXPECT_THROW(validate(p), cog::InputError);
}
