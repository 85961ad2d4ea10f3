#include "devices/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "common/rng.hpp"

namespace cog::devices {
namespace {

// The robot's own posture control, as meso would do it: a PD on every torque joint
// toward `target` (rad), except the joints listed as floppy.
void hold_posture(CogSim& sim, double digits, bool arm_floppy) {
  for (std::size_t i = 0; i < kTorqueJoints.size(); ++i) {
    const auto j = kTorqueJoints[i];
    const bool is_arm = i < 6;
    if (arm_floppy && is_arm) {
      set_torque(sim, j, 0.0);
      continue;
    }
    const double target = (j == "r_thumb" || j == "r_paddle") ? digits : 0.0;
    const double kp = i >= kFirstEncoderJoint ? 800.0 : (j == "r_thumb" || j == "r_paddle" ? 2.0 : 60.0);
    const double kd = i >= kFirstEncoderJoint ? 80.0 : (j == "r_thumb" || j == "r_paddle" ? 0.02 : 3.0);
    set_torque(sim, j, kp * (target - joint_angle(sim, j)) - kd * joint_velocity(sim, j));
  }
}

// Step with the trainer for `seconds`, the robot holding its posture; returns the mean
// force (N) on each channel over the last `average_s` seconds.
std::array<double, 6> run(Trainer& tr, CogSim& sim, double seconds, double average_s = 0.0, bool arm_floppy = false) {
  const int n = static_cast<int>(std::lround(seconds / sim.model->opt.timestep));
  const int n_avg = static_cast<int>(std::lround(average_s / sim.model->opt.timestep));
  std::array<double, 6> mean{};
  for (int i = 0; i < n; ++i) {
    hold_posture(sim, 0.1, arm_floppy);
    trainer_step(tr, sim, 1);
    if (i >= n - n_avg)
      for (std::size_t c = 0; c < 6; ++c) mean[c] += tactile_force(sim, c) / n_avg;
  }
  return mean;
}

const double* body_pos(const CogSim& sim, const char* body) {
  return sim.data->xpos + 3 * require_id(sim, mjOBJ_BODY, body);
}

}  // namespace

TEST(Trainer, SqueezeReadsOnTheRightChannelOnly) {
  for (std::size_t c = 0; c < kTactileChannels.size(); ++c) {
    auto sim = make_cog_sim(CogSimParams{});
    Trainer tr = make_trainer(*sim);
    squeeze(tr, *sim, kTactileChannels[c], 0.2, 2.0, 0.6);
    const auto before = run(tr, *sim, 0.2, 0.1);
    for (double f : before) EXPECT_DOUBLE_EQ(f, 0.0);
    const auto during = run(tr, *sim, 0.5, 0.3);
    for (std::size_t k = 0; k < 6; ++k) {
      if (k == c)
        EXPECT_NEAR(during[k], 2.0, 0.4) << kTactileChannels[c];
      else
        EXPECT_LT(during[k], 0.05) << "pressing " << kTactileChannels[c] << " read on " << kTactileChannels[k];
    }
    // The FSR circuit: about 5*2/(2+1.5) = 2.86 V on that channel.
    EXPECT_NEAR(tactile_voltage(*sim, c), 2.857, 0.5) << kTactileChannels[c];
    const auto after = run(tr, *sim, 0.3, 0.1);
    for (double f : after) EXPECT_DOUBLE_EQ(f, 0.0);
    EXPECT_FALSE(trainer_busy(tr, sim_time(*sim)));
  }
}

// A squeeze presses two pads at once, the finger on one and the thumb on the other; a
// tap is the finger's alone; each finger presses one pad at a time.
TEST(Trainer, ASqueezePressesTwoPadsAndATapOne) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  squeeze(tr, *sim, "finger_inner", "thumb_inner", 0.2, 2.0, 0.6);
  ASSERT_EQ(tr.touches.size(), 2u);
  const auto before = run(tr, *sim, 0.2, 0.1);
  for (double f : before) EXPECT_DOUBLE_EQ(f, 0.0);
  const auto during = run(tr, *sim, 0.5, 0.3);
  for (std::size_t k = 0; k < 6; ++k) {
    if (k == 0 || k == 2)
      EXPECT_NEAR(during[k], 2.0, 0.4) << kTactileChannels[k];
    else
      EXPECT_LT(during[k], 0.05) << "the squeeze read on " << kTactileChannels[k];
  }
  const auto after = run(tr, *sim, 0.3, 0.1);
  for (double f : after) EXPECT_DOUBLE_EQ(f, 0.0);
  EXPECT_FALSE(trainer_busy(tr, sim_time(*sim)));
  // A tap: one pad, the finger's; the thumb stays parked.
  const double t = sim_time(*sim) + 0.05;
  tap(tr, *sim, "finger_outer", t, 2.0);
  ASSERT_EQ(tr.touches.size(), 1u);
  EXPECT_EQ(tr.touches[0].finger, 0u);
  const double* thumb0 = sim->model->qpos0 + tr.fingers[1].qpos;
  double peak[6] = {};
  for (int i = 0; i < 200; ++i) {
    hold_posture(*sim, 0.1, false);
    trainer_step(tr, *sim, 1);
    for (std::size_t c = 0; c < 6; ++c) peak[c] = std::max(peak[c], tactile_force(*sim, c));
    ASSERT_EQ(0, std::memcmp(sim->data->qpos + tr.fingers[1].qpos, thumb0, 3 * sizeof(mjtNum)));
  }
  EXPECT_GT(peak[3], 1.0);
  for (std::size_t c : {0u, 1u, 2u, 4u, 5u}) EXPECT_LT(peak[c], 0.05) << kTactileChannels[c];
}

TEST(Trainer, OverlappingTouchesOfAFingerAreRefusedAndNothingScheduled) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  squeeze(tr, *sim, "finger_inner", "thumb_inner", 1.0, 2.0, 0.5);
  EXPECT_THROW(tap(tr, *sim, "finger_outer", 1.2, 1.0), InputError);  // the finger is busy
  EXPECT_THROW(squeeze(tr, *sim, "paddle_inner", "thumb_outer", 1.4, 1.0, 0.5), InputError);
  EXPECT_THROW(squeeze(tr, *sim, "finger_outer", "finger_outer", 2.0, 1.0, 0.5), InputError);  // one pad, two fingers
  EXPECT_THROW(squeeze(tr, *sim, "finger_outer", "palm", 2.0, 1.0, 0.5), InputError);
  EXPECT_THROW(squeeze(tr, *sim, "finger_outer", "thumb_outer", 2.0, 50.0, 0.5), InputError);
  EXPECT_EQ(tr.touches.size(), 2u);
  tap(tr, *sim, "finger_outer", 1.5, 1.0);  // just after the squeeze: fine
  squeeze(tr, *sim, "paddle_inner", "thumb_outer", 2.0, 1.0, 0.5);
  EXPECT_EQ(tr.touches.size(), 5u);
}

TEST(Trainer, TapIsBrief) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  tap(tr, *sim, "paddle_inner", 0.1, 3.0);
  EXPECT_TRUE(trainer_busy(tr, 0.0));
  double peak = 0;
  int touching_steps = 0;
  for (int i = 0; i < 400; ++i) {
    hold_posture(*sim, 0.1, false);
    trainer_step(tr, *sim, 1);
    const double f = tactile_force(*sim, 4);
    peak = std::max(peak, f);
    if (f > 0.1) ++touching_steps;
  }
  EXPECT_GT(peak, 2.0);
  EXPECT_GT(touching_steps, 50);
  EXPECT_LE(touching_steps, 100);  // tap_duration 0.1 s = 100 steps
}

TEST(Trainer, GrabMovesTheArmToThePostureAndLetsGo) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  const std::array<double, 6> posture = {0.7, 0.3, 0.2, 1.0, 0.2, -0.3};
  grab_arm(tr, *sim, "right", 0.1, posture, 1.5, 0.6);
  run(tr, *sim, 2.1, 0.0, /*arm_floppy=*/true);  // the robot's arm is limp: the trainer moves it
  const std::array<std::string_view, 6> joints = {"r_sh_a", "r_sh_b", "r_sh_c", "r_elbow", "r_wr_a", "r_wr_b"};
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(joint_angle(*sim, joints[j]), posture[j], 0.05) << joints[j];
  EXPECT_EQ(sim->model->eq_active[tr.grab_eq_right], 1);
  run(tr, *sim, 1.5, 0.0, true);  // let go: the limp arm falls back
  EXPECT_EQ(sim->model->eq_active[tr.grab_eq_right], 0);
  EXPECT_LT(joint_angle(*sim, "r_sh_a"), posture[0] - 0.2);
}

// Held at the hand alone, the light wrist took up the difference against the robot's own
// posture control and the shoulder and elbow stopped short (r_sh_a −0.23 and r_elbow 0 for
// this posture); held at the forearm too, the arm is where the trainer puts it.
TEST(Trainer, GrabHoldsTheArmAtTheGuidedAnglesAgainstItsPostureControl) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  const std::array<double, 6> posture = {-0.4, 0.5, 0.0, 0.3, 0.0, 0.0};
  grab_arm(tr, *sim, "right", 0.1, posture, 2.0, 1.0);
  run(tr, *sim, 2.8);  // the robot holds its rest posture (a PD toward 0) throughout
  const std::array<std::string_view, 6> joints = {"r_sh_a", "r_sh_b", "r_sh_c", "r_elbow", "r_wr_a", "r_wr_b"};
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(joint_angle(*sim, joints[j]), posture[j], 0.03) << joints[j];
  EXPECT_EQ(sim->model->eq_active[tr.grab_forearm_eq_right], 1);
  run(tr, *sim, 0.5);
  EXPECT_EQ(sim->model->eq_active[tr.grab_forearm_eq_right], 0);
}

TEST(Trainer, PresentsAToyAtAPlaceInViewAndWithdrawsIt) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  const std::array<double, 3> rest = {body_pos(*sim, "red_ball")[0], body_pos(*sim, "red_ball")[1],
                                      body_pos(*sim, "red_ball")[2]};
  run(tr, *sim, 1.0);
  ASSERT_TRUE(toy_asleep(*sim, "red_ball"));  // lying still on the table
  // Where the toy should go: 0.6 m out, 0.25 rad left, 0.1 rad down, in the head frame.
  const double* c = sim->data->site_xpos + 3 * sim->head_center_site_id;
  const double* R = sim->data->site_xmat + 9 * sim->head_center_site_id;
  const double pan = 0.25, tilt = -0.1, d = 0.6;
  const double local[3] = {d * std::cos(tilt) * std::cos(pan), d * std::cos(tilt) * std::sin(pan), d * std::sin(tilt)};
  double goal[3];
  for (int r = 0; r < 3; ++r) goal[r] = c[r] + R[3 * r] * local[0] + R[3 * r + 1] * local[1] + R[3 * r + 2] * local[2];
  present_object(tr, *sim, "red_ball", 1.0, pan, tilt, d, 1.0, 1.0);
  const int ball = require_id(*sim, mjOBJ_GEOM, "red_ball");
  const int robot = require_id(*sim, mjOBJ_GEOM, "r_forearm"), table = require_id(*sim, mjOBJ_GEOM, "table_top");
  const mjModel* m = sim->model.get();
  auto collides = [&](int other) {
    return (m->geom_conaffinity[ball] & m->geom_contype[other]) || (m->geom_contype[ball] & m->geom_conaffinity[other]);
  };
  EXPECT_TRUE(collides(robot) && !collides(table));  // asleep
  run(tr, *sim, 1.5);  // mid-hold
  EXPECT_FALSE(toy_asleep(*sim, "red_ball"));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(body_pos(*sim, "red_ball")[k], goal[k], 0.02) << k;
  EXPECT_FALSE(collides(robot) || collides(table));  // carried: it passes through everything
  run(tr, *sim, 2.0);  // withdrawn and put down
  EXPECT_FALSE(trainer_busy(tr, sim_time(*sim)));
  EXPECT_TRUE(collides(robot) && collides(table));
  // Back on the table where it was (it may roll a little once put down).
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(body_pos(*sim, "red_ball")[k], rest[k], 0.03) << k;
  EXPECT_NEAR(body_pos(*sim, "red_ball")[2], rest[2], 0.005);
  run(tr, *sim, 1.0);  // lying still again, it sleeps again
  EXPECT_TRUE(toy_asleep(*sim, "red_ball"));
  EXPECT_TRUE(collides(robot) && !collides(table));
}

// Held at a world place the palm reaches (palm_at: forward kinematics on a posture), the
// toy is there mid-hold, and the palm's distance to it is what palm_distance says; a
// place beyond the arm's reach, or a posture out of range, is refused and nothing scheduled.
TEST(Trainer, HoldsAToyWhereThePalmReachesAndRefusesAPlaceOutOfReach) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  run(tr, *sim, 0.5);
  const auto place = palm_at(tr, *sim, {0.8, 0.2, 0.0, 1.0, 0.0, 0.0});
  const auto s = right_shoulder(*sim);
  EXPECT_LE(std::hypot(place[0] - s[0], place[1] - s[1], place[2] - s[2]), kArmReachM);
  const double palm_now = palm_distance(*sim, "red_ball");
  present_object_at(tr, *sim, "red_ball", 0.6, place, 0.5, 1.0);
  run(tr, *sim, 1.5);  // mid-hold
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(body_pos(*sim, "red_ball")[k], place[k], 0.02) << k;
  const double* palm = sim->data->geom_xpos + 3 * require_id(*sim, mjOBJ_GEOM, "r_palm");
  const double* ball = body_pos(*sim, "red_ball");
  EXPECT_NEAR(palm_distance(*sim, "red_ball"), std::hypot(palm[0] - ball[0], palm[1] - ball[1], palm[2] - ball[2]), 1e-12);
  EXPECT_NE(palm_distance(*sim, "red_ball"), palm_now);
  run(tr, *sim, 1.5);
  const auto n = tr.presents.size();
  const std::array<double, 3> far = {s[0] + 0.7, s[1], s[2]};
  EXPECT_THROW(present_object_at(tr, *sim, "red_ball", sim_time(*sim) + 0.1, far, 0.5, 1.0), InputError);
  EXPECT_THROW(present_object_at(tr, *sim, "red_ball", sim_time(*sim) + 0.1, {NAN, 0, 0}, 0.5, 1.0), InputError);
  EXPECT_THROW(present_object_at(tr, *sim, "cat", sim_time(*sim) + 0.1, place, 0.5, 1.0), InputError);
  EXPECT_THROW(palm_at(tr, *sim, {9, 0, 0, 0, 0, 0}), InputError);
  EXPECT_THROW(palm_distance(*sim, "cat"), InputError);
  EXPECT_EQ(tr.presents.size(), n);
}

TEST(Trainer, MovingTheTableTakesItsToysAlong) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  run(tr, *sim, 0.3);  // the toys settle on the table
  const double ball_x = body_pos(*sim, "red_ball")[0], ball_z = body_pos(*sim, "red_ball")[2];
  const double table_x = body_pos(*sim, "table")[0];
  EXPECT_THROW(move_table(tr, *sim, 0.2), InputError);  // inside the robot
  present_object(tr, *sim, "red_ball", sim_time(*sim) + 0.5, 0, 0, 0.5, 0.5, 0.5);
  EXPECT_THROW(move_table(tr, *sim, 1.0), InputError);  // a presentation is scheduled
  EXPECT_NEAR(body_pos(*sim, "table")[0], table_x, 1e-12);  // refused: unchanged
  tr.presents.clear();
  move_table(tr, *sim, table_x + 0.25);
  run(tr, *sim, 1.0);
  EXPECT_NEAR(body_pos(*sim, "table")[0], table_x + 0.25, 1e-12);
  EXPECT_NEAR(body_pos(*sim, "red_ball")[0], ball_x + 0.25, 0.01);
  EXPECT_NEAR(body_pos(*sim, "red_ball")[2], ball_z, 0.005);  // still lying on it
}

TEST(Trainer, PersonWalksAlongThePathFacingTheRobot) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  walk_person(tr, {{0.0, 2.0, 1.0}, {2.0, 2.0, -1.0}, {3.0, 3.0, -1.0}});
  run(tr, *sim, 1.0);  // last applied at t = 0.999
  const double* p = body_pos(*sim, "person");
  EXPECT_NEAR(p[0], 2.0, 1e-9);
  EXPECT_NEAR(p[1], 1.0 - 2.0 * 0.999 / 2.0, 1e-9);
  // Facing the robot: the body's x axis points back toward the origin.
  const double* q = sim->data->xquat + 4 * require_id(*sim, mjOBJ_BODY, "person");
  const double yaw = 2 * std::atan2(q[3], q[0]);
  EXPECT_NEAR(std::cos(yaw), -2.0 / std::hypot(2.0, p[1]), 1e-6);
  run(tr, *sim, 3.0);
  EXPECT_NEAR(body_pos(*sim, "person")[0], 3.0, 1e-9);  // stands at the end
}

TEST(Trainer, BadInputRefusedAndNothingScheduled) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  squeeze(tr, *sim, "finger_inner", 1.0, 2.0, 0.5);
  EXPECT_THROW(squeeze(tr, *sim, "palm", 2.0, 2.0, 0.5), InputError);
  EXPECT_THROW(squeeze(tr, *sim, "finger_inner", 2.0, nan, 0.5), InputError);
  EXPECT_THROW(squeeze(tr, *sim, "finger_inner", 2.0, 0.0, 0.5), InputError);
  EXPECT_THROW(squeeze(tr, *sim, "finger_inner", 2.0, 50.0, 0.5), InputError);
  EXPECT_THROW(squeeze(tr, *sim, "finger_inner", 2.0, 1.0, -0.5), InputError);
  EXPECT_THROW(squeeze(tr, *sim, "finger_inner", 1.2, 1.0, 0.5), InputError);  // overlaps
  EXPECT_EQ(tr.touches.size(), 1u);
  run(tr, *sim, 0.05);
  EXPECT_THROW(tap(tr, *sim, "thumb_inner", 0.0, 1.0), InputError);  // in the past
  EXPECT_THROW(grab_arm(tr, *sim, "middle", 1.0, {0, 0, 0, 0, 0, 0}, 1, 1), InputError);
  EXPECT_THROW(grab_arm(tr, *sim, "right", 1.0, {0, 0, 0, -1.0, 0, 0}, 1, 1), InputError);  // elbow < 0
  EXPECT_THROW(grab_arm(tr, *sim, "left", 1.0, {0, 0, nan, 0.5, 0, 0}, 1, 1), InputError);
  EXPECT_THROW(grab_arm(tr, *sim, "left", 1.0, {0, 0, 0, 0.5, 0, 0}, 0, 1), InputError);
  EXPECT_TRUE(tr.grabs.empty());
  EXPECT_THROW(present_object(tr, *sim, "blue_whale", 1.0, 0, 0, 0.5, 1, 1), InputError);
  EXPECT_THROW(present_object(tr, *sim, "red_ball", 1.0, 0, 0, 5.0, 1, 1), InputError);
  EXPECT_THROW(present_object(tr, *sim, "red_ball", 1.0, nan, 0, 0.5, 1, 1), InputError);
  EXPECT_TRUE(tr.presents.empty());
  walk_person(tr, {{0.0, 2.0, 0.0}, {1.0, 2.0, 1.0}});
  EXPECT_THROW(walk_person(tr, {{0.0, 2.0, 0.0}, {0.0, 2.0, 1.0}}), InputError);
  EXPECT_THROW(walk_person(tr, {{0.0, 0.1, 0.0}}), InputError);
  EXPECT_EQ(tr.walk.size(), 2u);
  EXPECT_EQ(tr.walk[1].y, 1.0);
  EXPECT_THROW(trainer_step(tr, *sim, -3), InputError);
}

TEST(Trainer, SameScheduleSameSeedIsBitForBitIdentical) {
  auto a = make_cog_sim(CogSimParams{}), b = make_cog_sim(CogSimParams{});
  Trainer ta = make_trainer(*a), tb = make_trainer(*b);
  for (auto p : {std::pair{a.get(), &ta}, std::pair{b.get(), &tb}}) {
    squeeze(*p.second, *p.first, "thumb_outer", 0.05, 1.5, 0.2);
    grab_arm(*p.second, *p.first, "left", 0.1, {0.5, 0.2, 0, 0.8, 0, 0}, 0.3, 0.1);
    present_object(*p.second, *p.first, "green_tube", 0.1, 0.1, 0.0, 0.7, 0.2, 0.1);
    walk_person(*p.second, {{0.0, 2.0, 1.0}, {1.0, 1.5, -1.0}});
    run(*p.second, *p.first, 0.6);
  }
  EXPECT_EQ(0, std::memcmp(a->data->qpos, b->data->qpos, sizeof(mjtNum) * a->model->nq));
  EXPECT_EQ(0, std::memcmp(a->data->qvel, b->data->qvel, sizeof(mjtNum) * a->model->nv));
  EXPECT_EQ(0, std::memcmp(a->data->sensordata, b->data->sensordata, sizeof(mjtNum) * a->model->nsensordata));
}

}  // namespace cog::devices

namespace cog::devices {

TEST(Trainer, ClosingThePaddleOnAHeldToyReadsOnPaddleInner) {
  // Not the trainer's finger this time: the pads also feel the world. The trainer holds
  // the green tube beside the paddle's inner face; the robot closes the paddle on it.
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  mjModel* m = sim->model.get();
  mjData* d = sim->data.get();
  const int pad = require_id(*sim, mjOBJ_SITE, "pad_paddle_inner_2");
  const double* P = d->site_xpos + 3 * pad;
  const double* R = d->site_xmat + 9 * pad;
  double where[3];
  for (int k = 0; k < 3; ++k) where[k] = P[k] + 0.03 * R[3 * k + 1];  // 3 cm off the face, along its normal
  const int tube = require_id(*sim, mjOBJ_JOINT, "green_tube");
  double* q = d->qpos + m->jnt_qposadr[tube];
  for (int k = 0; k < 3; ++k) q[k] = where[k];
  const int mocap = tr.present_mocap;
  for (int k = 0; k < 3; ++k) d->mocap_pos[3 * mocap + k] = where[k];
  for (int k = 0; k < 4; ++k) d->mocap_quat[4 * mocap + k] = q[3 + k];
  m->eq_active[require_id(*sim, mjOBJ_EQUALITY, "present_green_tube")] = 1;
  mj_forward(m, d);
  double mean[6] = {};
  for (int i = 0; i < 800; ++i) {
    for (std::size_t j = 0; j < kTorqueJoints.size(); ++j) {
      const auto name = kTorqueJoints[j];
      const double kp = j >= kFirstEncoderJoint ? 800.0 : 60.0, kd = j >= kFirstEncoderJoint ? 80.0 : 3.0;
      set_torque(*sim, name, name == "r_paddle" ? 0.3 : (name == "r_thumb" ? 0.0 : -kp * joint_angle(*sim, name) - kd * joint_velocity(*sim, name)));
    }
    trainer_step(tr, *sim, 1);
    if (i >= 600)
      for (std::size_t c = 0; c < 6; ++c) mean[c] += tactile_force(*sim, c) / 200;
  }
  EXPECT_GT(mean[4], 1.0);  // paddle_inner presses the tube
  for (std::size_t c : {0u, 1u, 2u, 3u, 5u}) EXPECT_LT(mean[c], 0.05) << kTactileChannels[c];
  EXPECT_GT(joint_angle(*sim, "r_paddle"), 0.1);  // it closed until the tube stopped it
  EXPECT_LT(joint_angle(*sim, "r_paddle"), joint_range(*sim, "r_paddle")[1] - 0.1);
}

}  // namespace cog::devices

namespace cog::devices {
namespace {

// Regression: toys carried on the trainer's weld through the table, each other and the
// flailing arm were launched off the table and, presentations later, blew up the solver
// (the red ball's QACC; MuJoCo reset the sim). 60 presentations while the arm swings.
TEST(Trainer, ManyPresentationsWithTheArmSwingingStayStableAndPutToysBack) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  const std::array<double, 3> rest = {body_pos(*sim, "red_ball")[0], body_pos(*sim, "red_ball")[1],
                                      body_pos(*sim, "red_ball")[2]};
  Rng rng(3);
  std::array<double, 6> target{};
  for (int k = 0; k < 60; ++k) {
    present_object(tr, *sim, k % 2 ? "green_tube" : "red_ball", sim_time(*sim) + 0.01, 0.0, 0.1, 0.15, 0.4, 1.0);
    for (auto& a : target) a = rng.uniform(-0.3, 1.2);
    for (int i = 0; i < 2000; ++i) {
      for (std::size_t j = 0; j < kTorqueJoints.size(); ++j) {
        const auto name = kTorqueJoints[j];
        const auto r = joint_range(*sim, name);
        const double q = j < 6 ? std::clamp(target[j], r[0], r[1]) : 0.0;
        const double kp = j >= kFirstEncoderJoint ? 800.0 : 60.0, kd = j >= kFirstEncoderJoint ? 80.0 : 3.0;
        set_torque(*sim, name, kp * (q - joint_angle(*sim, name)) - kd * joint_velocity(*sim, name));
      }
      trainer_step(tr, *sim, 1);
    }
    ASSERT_EQ(sim->data->warning[mjWARN_BADQACC].number + sim->data->warning[mjWARN_BADQPOS].number, 0) << "presentation " << k;
  }
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(body_pos(*sim, "red_ball")[k], rest[k], 0.05) << k;  // still on the table
  EXPECT_NEAR(body_pos(*sim, "red_ball")[2], rest[2], 0.01);
}

}  // namespace
}  // namespace cog::devices
