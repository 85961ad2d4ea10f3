// §7.1–7.2 on a kinematic stand-in for Cog's right arm and hand: the fifteen movers of
// Table 7.1 explore at random (one active per group), a mover modeller per mover finds
// which joints it drives, and grouping the models yields exactly two controllers, one
// for the arm and one for the hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "pamet/actor.hpp"
#include "pamet/controller.hpp"
#include "pamet/mover.hpp"
#include "pamet/mover_modeller.hpp"

namespace cog::pamet {
namespace {

constexpr double kDt = 0.02;
// State: r_sh_a, r_sh_b, r_sh_c, r_elbow, r_wr_a, r_wr_b, r_thumb, r_paddle (rad).
constexpr std::size_t kJoints = 8;
// Joint driven by each muscle: arm muscles ShA..WrB → joints 0..5; hand Paddle → 7, Thumb → 6.
constexpr std::size_t kArmJoint[6] = {0, 1, 2, 3, 4, 5};
constexpr std::size_t kHandJoint[2] = {7, 6};

// Joint velocity = 0.1 × muscle velocity while commanded; uncommanded joints relax toward
// 0 at `relax` (1/s; limp muscles, 0 for muscles that hold their set-point); hard limits
// at ±1.2 rad.
void move(std::vector<double>& th, const MaskedMuscleCommand& c, const std::size_t* joint_of, std::size_t n,
          double relax) {
  for (std::size_t j = 0; j < n; ++j) {
    double& q = th[joint_of[j]];
    q += (c.mask >> j & 1u) ? 0.1 * c.velocity[j] * kDt : -relax * q * kDt;
    q = std::clamp(q, -1.2, 1.2);
  }
}

TEST(ArmMovers, ModelsClaimTheirJointsAndFormTwoControllers) {
  auto arm = right_arm_group();
  auto hand = hand_group();
  arm.base_rate = hand.base_rate = 0.5;
  auto arm_s = init_mover_group(arm);
  auto hand_s = init_mover_group(hand);
  Rng rng(71);
  MoverModellerParams mp;
  mp.batch_s = 60;
  std::vector<MoverModellerState> rec(15);
  std::vector<double> th(kJoints, 0.0);
  const std::vector<std::optional<double>> no_arm(13), no_hand(2);
  bool all_ready = false;
  double t = 0;
  while (!all_ready && t < 20000) {
    const auto ao = step_mover_group(arm, arm_s, no_arm, kDt, rng);
    const auto ho = step_mover_group(hand, hand_s, no_hand, kDt, rng);
    move(th, ao.command, kArmJoint, 6, 0.2);
    move(th, ho.command, kHandJoint, 2, 0.2);
    for (auto& q : th) q += 0.0005 * rng.normal();  // potentiometer noise
    all_ready = true;
    for (std::size_t i = 0; i < 15; ++i) {
      const bool is_arm = i < 13;
      const auto& o = is_arm ? ao : ho;
      const int idx = is_arm ? static_cast<int>(i) : static_cast<int>(i) - 13;
      const std::optional<double> a = o.active == idx ? std::optional<double>(o.activation) : std::nullopt;
      all_ready = record_mover_sample(mp, rec[i], a, th) && all_ready;
    }
    t += kDt;
  }
  ASSERT_TRUE(all_ready);

  std::vector<MoverModel> models;
  for (std::size_t i = 0; i < 15; ++i) {
    const bool is_arm = i < 13;
    const auto& spec = is_arm ? arm.movers[i] : hand.movers[i - 13];
    const auto m = analyse_mover(mp, rec[i].episodes, spec.name, "STATE.right_arm_hand");
    ASSERT_TRUE(m) << spec.name;
    std::vector<bool> expect(kJoints, false);
    for (std::size_t j = 0; j < spec.velocity.size(); ++j)
      if (spec.velocity[j] != 0) expect[is_arm ? kArmJoint[j] : kHandJoint[j]] = true;
    EXPECT_EQ(m->axes, expect) << spec.name;
    for (std::size_t j = 0; j < spec.velocity.size(); ++j) {
      const std::size_t q = is_arm ? kArmJoint[j] : kHandJoint[j];
      if (spec.velocity[j] == 0) continue;
      // §7.1: the learned m underestimates the ideal 0.1·v (limits, relaxation) but keeps its sign.
      EXPECT_GT(m->m[q] * spec.velocity[j], 0) << spec.name;
      EXPECT_LT(std::fabs(m->m[q]), std::fabs(0.1 * spec.velocity[j]) * 1.05) << spec.name;
    }
    models.push_back(*m);
  }
  const auto groups = group_mover_models(models);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].size(), 13u);
  EXPECT_EQ(groups[1], (std::vector<std::size_t>{13, 14}));

  // The hand controller: thumb in while the paddle closes matches pinch (−1, +1).
  std::vector<MoverModel> hand_models{models[13], models[14]};
  const auto hc = make_controller(hand_models);
  std::vector<double> v(kJoints, 0.0);
  v[6] = 0.1;   // thumb +
  v[7] = -0.1;  // paddle −
  const auto ch = control(hc, v);
  EXPECT_EQ(ch.mover, 0);  // pinch: (Paddle −1, Thumb +1)
  EXPECT_GT(ch.activation, 0);
  EXPECT_GT(ch.cosine, 0.95);

  // The arm controller under an actor: a six-joint posture ("forward", §7.3) is reached
  // from rest by activating one mover at a time (muscles hold their set-points here; with
  // limp relaxation at 0.2/s the arm settles ~0.06 rad short and the actor ends by timeout).
  std::vector<MoverModel> arm_models(models.begin(), models.begin() + 13);
  const auto ac = make_controller(arm_models);
  ActionModel forward;
  forward.state = "STATE.right_arm_hand";
  forward.axes = {true, true, true, true, true, true, false, false};
  forward.area.assign(kJoints, 0.3);
  forward.rewarded = {{0.5, 0.3, -0.2, 0.8, 0.1, -0.3}, std::vector<double>(6, 0.01)};
  forward.unrewarded = {std::vector<double>(6, 0.0), std::vector<double>(6, 0.3)};
  ActorParams actp;
  actp.initial_rate = 0;
  actp.timeout_s = 20;
  ActorState actor = init_actor(t);
  std::fill(th.begin(), th.end(), 0.0);
  arm.base_rate = 0;
  bool done = false;
  double t_done = 0;
  for (int i = 0; i < 1000 && !done; ++i) {  // 20 s
    const auto ao = step_actor(actp, forward, actor, t, kDt, th, {}, i == 0, rng);
    std::vector<std::optional<double>> ext(13);
    if (ao.active) {
      const auto c = control(ac, ao.velocity);
      if (c.mover >= 0) ext[static_cast<std::size_t>(c.mover)] = c.activation;
    }
    move(th, step_mover_group(arm, arm_s, ext, kDt, rng).command, kArmJoint, 6, 0.0);
    done = !ao.active && i > 0;
    t_done = i * kDt;
    t += kDt;
  }
  EXPECT_TRUE(done) << "the actor timed out";
  for (std::size_t q = 0; q < 6; ++q) EXPECT_NEAR(th[q], forward.rewarded.mean[q], 2 * actp.threshold) << "joint " << q;
  EXPECT_LT(t_done, 15.0);
}

}  // namespace
}  // namespace cog::pamet
