// body_muscles: the two-aggregate muscle set, tonic torso, hold and input checks (pure).
#include "meso/body_muscles.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "meso/cog_body.hpp"

using namespace cog::meso;

namespace {
constexpr double kDt = 0.002;
Eigen::VectorXd zeros(int n = kCogJoints) { return Eigen::VectorXd::Zero(n); }

MaskedCommand cmd(std::uint64_t mask, double v, double k) {
  MaskedCommand c;
  c.mask = mask;
  c.velocity = Eigen::VectorXd::Constant(kCogMuscles, v);
  c.stiffness = Eigen::VectorXd::Constant(kCogMuscles, k);
  return c;
}

// Steps from t0 to t1 at 500 Hz at a fixed posture, re-sending c every 0.02 s if given.
double run(const BodyMusclesParams& p, BodyMusclesState& s, const Eigen::VectorXd& th, double t0, double t1,
           const MaskedCommand* c = nullptr) {
  const int n = static_cast<int>(std::lround((t1 - t0) / kDt));
  for (int i = 1; i <= n; ++i) {
    const double t = t0 + i * kDt;
    if (c && i % 10 == 0) { EXPECT_TRUE(body_muscles_command(p, s, *c, t)) << s.last_rejection; }
    body_muscles_step(p, s, th, zeros(), t, kDt);
  }
  return t0 + n * kDt;
}
const int kEl = 3, kElbow = 3, kHipA = 14;
}  // namespace

TEST(BodyMuscles, TonicTorsoPullsBackUpright) {
  const auto p = body_muscles_params(false, 100, 25, false);
  auto s = body_muscles_init(p, zeros());
  Eigen::VectorXd th = zeros();
  th[kHipA] = 0.1;  // leaning forward
  run(p, s, th, 0, 3.0);
  // The set point was driven back to the upright length (0), the stiffness ramped up.
  const int hip = cog_muscle("HipA");
  EXPECT_NEAR(s.postural.l0[hip], 0.0, 1e-9);
  const double k = s.postural.k_eff[hip];
  EXPECT_NEAR(k, 100 * (1 - std::exp(-3.0 / p.main.timing.wake_tau_s)), 1e-6);
  // τ = φ·(−K·(0.1 − 0)) with φ from the postural stores (only slightly drawn).
  EXPECT_NEAR(s.torque[kHipA], -s.postural.efficiency[hip] * k * 0.1, 1e-9);
  EXPECT_GT(s.postural.efficiency[hip], 0.99);
  EXPECT_EQ(s.torque[kElbow], 0.0);  // arm muscles stay limp
  // torso_k = 0: the torso is limp.
  const auto q = body_muscles_params(false, 0, 25, false);
  auto r = body_muscles_init(q, zeros());
  run(q, r, th, 0, 1.0);
  EXPECT_EQ(r.torque.cwiseAbs().maxCoeff(), 0.0);
}

TEST(BodyMuscles, HoldKeepsSetPointAndStiffnessWhenTheStreamStops) {
  for (bool hold : {false, true}) {
    const auto p = body_muscles_params(false, 0, 25, hold);
    auto s = body_muscles_init(p, zeros());
    const auto c = cmd(1u << kEl, 0.5, 10);
    double t = run(p, s, zeros(), 0, 0.5, &c);  // l0 rises 0.5 units/s from the first command
    EXPECT_GT(s.main.l0[kEl], 0.2);
    // Silence: the last velocity runs on until hold (or the 5 Hz rule) takes over.
    t = run(p, s, zeros(), t, t + 0.3);
    const double l0 = s.main.l0[kEl];
    t = run(p, s, zeros(), t, t + 1.7);
    if (hold) {
      EXPECT_NEAR(s.main.l0[kEl], l0, 1e-12);
      EXPECT_GT(s.main.k_eff[kEl], 9.0);
      EXPECT_NEAR(s.torque[kElbow], s.main.efficiency[kEl] * s.main.k_eff[kEl] * l0, 1e-9);
    } else {
      EXPECT_LT(s.main.k_eff[kEl], 10 * std::exp(-1.6 / p.main.timing.limp_tau_s));
      EXPECT_LT(std::abs(s.torque[kElbow]), 0.1);
    }
  }
}

TEST(BodyMuscles, DampingIsNotCountedTwice) {
  const auto p = body_muscles_params(false, 0, 25, false);
  auto s = body_muscles_init(p, zeros());
  Eigen::VectorXd thd = zeros();
  thd[kElbow] = 0.5;
  thd[kHipA] = 0.2;
  const Eigen::VectorXd tau = body_muscles_step(p, s, zeros(), thd, kDt, kDt);
  // El: −B·l̇ = −0.4·0.5, Biceps (r 0.5): 0.5·(−0.3·0.25); HipA: −3·0.2, once.
  EXPECT_NEAR(tau[kElbow], -0.2 - 0.0375, 1e-12);
  EXPECT_NEAR(tau[kHipA], -0.6, 1e-12);
}

TEST(BodyMuscles, BadInputRefusedAndCounted) {
  const auto p = body_muscles_params(false, 100, 25, false);
  auto s = body_muscles_init(p, zeros());
  ASSERT_TRUE(body_muscles_command(p, s, cmd(1u << kEl, 0.1, 5), 0.01));
  const auto before = s;
  auto c = cmd(1u << kEl, NAN, 5);
  EXPECT_FALSE(body_muscles_command(p, s, c, 0.02));
  EXPECT_FALSE(body_muscles_command(p, s, cmd(1u << kEl, 0.1, INFINITY), 0.02));
  EXPECT_FALSE(body_muscles_command(p, s, cmd(1u << kEl, 0.1, 1e4), 0.02));   // K above max
  EXPECT_FALSE(body_muscles_command(p, s, cmd(1u << kEl, 99, 5), 0.02));      // |v| above max
  EXPECT_FALSE(body_muscles_command(p, s, cmd(1ull << 30, 0.1, 5), 0.02));    // no such muscle
  c = cmd(1u << kEl, 0.1, 5);
  c.velocity.resize(4);
  EXPECT_FALSE(body_muscles_command(p, s, c, 0.02));
  EXPECT_EQ(s.rejected, 6u);
  EXPECT_EQ(s.accepted, 1u);
  EXPECT_NE(s.last_rejection.find("masked command"), std::string::npos) << s.last_rejection;
  EXPECT_EQ(s.main.v_cmd, before.main.v_cmd);
  EXPECT_EQ(s.main.k_cmd, before.main.k_cmd);
  EXPECT_EQ(s.ext_t, before.ext_t);
  Eigen::VectorXd b = p.main.damping;
  b[0] = -1;
  EXPECT_THROW(body_muscles_set_damping(p, s, b), cog::InputError);
  EXPECT_EQ(s.main.damping, before.main.damping);
  Eigen::VectorXd th = zeros();
  th[2] = NAN;
  EXPECT_THROW(body_muscles_step(p, s, th, zeros(), 0.02, kDt), cog::InputError);
  EXPECT_FALSE(s.main.stepped);
  EXPECT_THROW(body_muscles_params(false, 1e3, 25, false), cog::InputError);
  EXPECT_THROW(body_muscles_params(false, 100, 0, false), cog::InputError);
}
