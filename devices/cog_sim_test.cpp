#include "devices/cog_sim.hpp"

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::devices {
namespace {

std::unique_ptr<CogSim> make_sim(std::uint64_t seed = 7) {
  CogSimParams p;
  p.seed = seed;
  return make_cog_sim(p);
}

// Hold the torso upright with a stiff PD through its torque motors (as meso would).
void hold_torso(CogSim& sim) {
  for (const char* j : {"hip_a", "hip_b", "yoke"})
    set_torque(sim, j, -800.0 * joint_angle(sim, j) - 80.0 * joint_velocity(sim, j));
}

// Run `seconds` of robot time, calling `control` before each 1 ms physics step.
void run(CogSim& sim, double seconds, const std::function<void(CogSim&)>& control) {
  const int n = static_cast<int>(std::lround(seconds / sim.model->opt.timestep));
  for (int i = 0; i < n; ++i) {
    control(sim);
    step(sim, 1);
  }
}

const double* body_pos(const CogSim& sim, const char* body) {
  return sim.data->xpos + 3 * require_id(sim, mjOBJ_BODY, body);
}

}  // namespace

TEST(CogSim, ModelLoadsWithCogsJointsActuatorsSensorsAndCameras) {
  auto sim = make_sim();
  const mjModel* m = sim->model.get();
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  for (auto j : kTorqueJoints) {
    const int jid = require_id(*sim, mjOBJ_JOINT, j);
    EXPECT_EQ(m->jnt_type[jid], mjJNT_HINGE) << j;
    EXPECT_TRUE(m->jnt_limited[jid]) << j;
    EXPECT_GT(torque_limit(*sim, j), 0.0) << j;
    EXPECT_EQ(m->actuator_gaintype[require_id(*sim, mjOBJ_ACTUATOR, j)], mjGAIN_FIXED) << j;
  }
  for (auto j : kHeadJoints) EXPECT_TRUE(m->jnt_limited[require_id(*sim, mjOBJ_JOINT, j)]) << j;
  // 24 robot joints + the slaved finger + 4 toys' and the trainer finger's and thumb's free joints.
  EXPECT_EQ(m->njnt, 24 + 1 + 6);
  EXPECT_EQ(m->nu, 24);
  std::size_t pads = 0;
  for (const auto& ch : sim->pad_sensor_adr) pads += ch.size();
  EXPECT_EQ(pads, 22u);  // thesis: 22 FSR pads wired into six signals
  for (auto c : kCameras) EXPECT_GE(require_id(*sim, mjOBJ_CAMERA, c), 0) << c;
  EXPECT_DOUBLE_EQ(m->cam_fovy[require_id(*sim, mjOBJ_CAMERA, "left_wide")], 120.0);
  EXPECT_DOUBLE_EQ(m->cam_fovy[require_id(*sim, mjOBJ_CAMERA, "right_narrow")], 15.0);
  EXPECT_EQ(m->vis.global.offwidth, 128);
  EXPECT_EQ(m->vis.global.offheight, 128);
  EXPECT_EQ(m->vis.quality.offsamples, 0);
}

TEST(CogSim, JointOrderInQposFollowsTheSharedArmOrder) {
  auto sim = make_sim();
  const mjModel* m = sim->model.get();
  // Within each arm the chain is shoulder a, b, c, elbow, wrist a, b.
  for (std::size_t base : {0u, 6u})
    for (std::size_t k = 1; k < 6; ++k)
      EXPECT_LT(m->jnt_qposadr[sim->torque_joint_id[base + k - 1]], m->jnt_qposadr[sim->torque_joint_id[base + k]]);
}

TEST(CogSim, SeaLagsTheCommandedTorque) {
  auto sim = make_sim();
  set_torque(*sim, "r_elbow", 5.0);
  step(*sim, 1);
  EXPECT_NEAR(delivered_torque(*sim, "r_elbow"), 5.0 * 0.1586837051, 1e-9);
  EXPECT_DOUBLE_EQ(sim->data->ctrl[sim->torque_actuator_id[3]], delivered_torque(*sim, "r_elbow"));
  step(*sim, 99);
  EXPECT_NEAR(delivered_torque(*sim, "r_elbow"), 5.0, 1e-6);
}

TEST(CogSim, TorqueBeyondTheLimitSaturates) {
  auto sim = make_sim();
  set_torque(*sim, "r_wr_a", 1000.0);
  EXPECT_DOUBLE_EQ(sim->commanded_nm[4], torque_limit(*sim, "r_wr_a"));
  set_torque(*sim, "r_wr_a", -1000.0);
  EXPECT_DOUBLE_EQ(sim->commanded_nm[4], -torque_limit(*sim, "r_wr_a"));
}

TEST(CogSim, LargeTorqueStopsAtTheMechanicalStop) {
  auto sim = make_sim();
  const auto r = joint_range(*sim, "r_elbow");
  run(*sim, 2.0, [](CogSim& s) { hold_torso(s); set_torque(s, "r_elbow", 10.0); });
  EXPECT_NEAR(joint_angle(*sim, "r_elbow"), r[1], 0.03);
  EXPECT_LT(joint_angle(*sim, "r_elbow"), r[1] + 0.03);
  run(*sim, 2.0, [](CogSim& s) { hold_torso(s); set_torque(s, "r_elbow", -10.0); });
  EXPECT_NEAR(joint_angle(*sim, "r_elbow"), r[0], 0.03);
  // The whole torso falls onto its hip stop when nothing holds it.
  auto free_sim = make_sim();
  step(*free_sim, 3000);
  const auto hr = joint_range(*free_sim, "hip_a");
  EXPECT_GT(std::fabs(joint_angle(*free_sim, "hip_a")), std::fabs(hr[0]) - 0.03);
  EXPECT_LT(std::fabs(joint_angle(*free_sim, "hip_a")), std::fabs(hr[0]) + 0.03);
}

TEST(CogSim, TorqueMovesTheJointTheRightWay) {
  // Shoulder flexion raises the right arm forward (+x), abduction raises it out (-y).
  auto sim = make_sim();
  const double x0 = body_pos(*sim, "r_hand")[0], y0 = body_pos(*sim, "r_hand")[1];
  run(*sim, 2.0, [](CogSim& s) { hold_torso(s); set_torque(s, "r_sh_a", 6.0); });
  EXPECT_GT(joint_angle(*sim, "r_sh_a"), 0.3);
  EXPECT_GT(body_pos(*sim, "r_hand")[0], x0 + 0.15);
  auto sim2 = make_sim();
  run(*sim2, 1.0, [](CogSim& s) { hold_torso(s); set_torque(s, "r_sh_b", 6.0); });
  EXPECT_GT(joint_angle(*sim2, "r_sh_b"), 0.3);
  EXPECT_LT(body_pos(*sim2, "r_hand")[1], y0 - 0.1);
  // Left abduction raises the left arm out to the left (+y).
  auto sim3 = make_sim();
  const double ly0 = body_pos(*sim3, "l_hand")[1];
  run(*sim3, 1.0, [](CogSim& s) { hold_torso(s); set_torque(s, "l_sh_b", 6.0); });
  EXPECT_GT(body_pos(*sim3, "l_hand")[1], ly0 + 0.1);
  // Negative torque moves the other way.
  auto sim4 = make_sim();
  run(*sim4, 0.5, [](CogSim& s) { hold_torso(s); set_torque(s, "r_sh_a", -10.0); });
  EXPECT_LT(joint_angle(*sim4, "r_sh_a"), -0.2);
}

TEST(CogSim, ThumbMotorDrivesTheLinkedFinger) {
  auto sim = make_sim();
  run(*sim, 0.5, [](CogSim& s) { hold_torso(s); set_torque(s, "r_thumb", 0.3); });
  const double thumb = joint_angle(*sim, "r_thumb");
  const double finger = sim->data->qpos[sim->model->jnt_qposadr[require_id(*sim, mjOBJ_JOINT, "r_finger")]];
  EXPECT_GT(thumb, 0.3);
  EXPECT_NEAR(finger, thumb, 0.02);
  EXPECT_NEAR(joint_angle(*sim, "r_paddle"), 0.0, 0.1);  // paddle is on its own motor
}

TEST(CogSim, NanTorqueRefusedAndNothingApplied) {
  auto a = make_sim(), b = make_sim();
  set_torque(*a, "r_elbow", 2.0);
  set_torque(*b, "r_elbow", 2.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(set_torque(*a, "r_elbow", nan), InputError);
  EXPECT_THROW(set_torque(*a, "r_sh_a", std::numeric_limits<double>::infinity()), InputError);
  std::vector<double> all(kTorqueJoints.size(), 1.0);
  all[9] = nan;
  EXPECT_THROW(set_torques(*a, all), InputError);
  EXPECT_THROW(set_torques(*a, std::vector<double>(5, 1.0)), InputError);
  EXPECT_EQ(a->commanded_nm, b->commanded_nm);
  step(*a, 50);
  step(*b, 50);
  EXPECT_EQ(0, std::memcmp(a->data->qpos, b->data->qpos, sizeof(mjtNum) * a->model->nq));
}

TEST(CogSim, UnknownNamesRefused) {
  auto sim = make_sim();
  EXPECT_THROW(set_torque(*sim, "r_knee", 1.0), InputError);
  EXPECT_THROW(set_torque(*sim, "neck_pan", 1.0), InputError);  // head is position-controlled
  EXPECT_THROW(joint_angle(*sim, "tail"), InputError);
  EXPECT_THROW(joint_velocity(*sim, ""), InputError);
  EXPECT_THROW(pot_angle(*sim, "hip_a"), InputError);  // torso has encoders, not pots
  EXPECT_THROW(encoder_angle(*sim, "r_elbow"), InputError);
  EXPECT_THROW(set_head_position(*sim, "r_sh_a", 0.1), InputError);
  EXPECT_THROW(set_head_velocity(*sim, "eye_c_pan", 0.1), InputError);
  EXPECT_THROW(tactile_force(*sim, 6), InputError);
  EXPECT_THROW(require_id(*sim, mjOBJ_CAMERA, "center"), InputError);
  EXPECT_THROW(set_joint_angle(*sim, "r_elbow", 5.0), InputError);  // outside its range
  EXPECT_THROW(step(*sim, -1), InputError);
}

TEST(CogSim, BadParamsRefused) {
  CogSimParams p;
  p.model_path = "no/such/cog.xml";
  EXPECT_THROW(make_cog_sim(p), InputError);
  CogSimParams q;
  q.pot_noise_rad = -1;
  EXPECT_THROW(make_cog_sim(q), InputError);
  CogSimParams r;
  r.timestep_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(make_cog_sim(r), InputError);
}

TEST(CogSim, PotentiometerNoiseHasTheConfiguredSpread) {
  auto sim = make_sim();
  set_joint_angle(*sim, "r_elbow", 0.8);
  double sum = 0, sq = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double e = pot_angle(*sim, "r_elbow") - 0.8;
    sum += e;
    sq += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.002 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sq / n), 0.002, 0.0002);
}

TEST(CogSim, EncodersAreQuantized) {
  auto sim = make_sim();
  set_joint_angle(*sim, "yoke", 0.123456);
  EXPECT_NEAR(encoder_angle(*sim, "yoke"), 0.1235, 1e-12);
  set_joint_angle(*sim, "neck_pan", -0.31234);
  EXPECT_NEAR(encoder_angle(*sim, "neck_pan"), -0.3123, 1e-12);
}

TEST(CogSim, HeadServosFollowPositionAndVelocityCommands) {
  auto sim = make_sim();
  set_head_position(*sim, "neck_pan", 0.5);
  set_head_velocity(*sim, "eye_l_pan", 0.2);
  run(*sim, 1.0, hold_torso);
  EXPECT_NEAR(joint_angle(*sim, "neck_pan"), 0.5, 0.02);
  EXPECT_NEAR(sim->head_target_rad[5], 0.2, 1e-9);  // 0.2 rad/s for 1 s
  EXPECT_NEAR(joint_angle(*sim, "eye_l_pan"), 0.2, 0.03);
  // The target stops at the range end.
  set_head_velocity(*sim, "eye_l_pan", 5.0);
  run(*sim, 1.0, hold_torso);
  EXPECT_DOUBLE_EQ(sim->head_target_rad[5], joint_range(*sim, "eye_l_pan")[1]);
  // Out-of-range positions clamp; NaN refused and nothing changes.
  set_head_position(*sim, "neck_tilt", 9.0);
  EXPECT_DOUBLE_EQ(sim->head_target_rad[1], joint_range(*sim, "neck_tilt")[1]);
  EXPECT_THROW(set_head_position(*sim, "neck_tilt", std::nan("")), InputError);
  EXPECT_DOUBLE_EQ(sim->head_target_rad[1], joint_range(*sim, "neck_tilt")[1]);
}

TEST(CogSim, GyroSeesHeadTiltAndPanRate) {
  CogSimParams p;
  p.gyro_incl_noise_rad = 0;
  p.gyro_rate_noise_rad_s = 0;
  auto sim = make_cog_sim(p);
  set_head_position(*sim, "neck_tilt", 0.3);
  run(*sim, 1.0, hold_torso);
  GyroReading g = read_gyro(*sim);
  // Forward lean of hip and neck pitches the nose down; neck tilt pitches it up.
  EXPECT_NEAR(g.pitch, joint_angle(*sim, "neck_tilt") - joint_angle(*sim, "neck_lean") - joint_angle(*sim, "hip_a"), 0.01);
  EXPECT_NEAR(g.pitch, 0.3, 0.02);
  EXPECT_NEAR(g.roll, 0.0, 0.02);
  set_head_velocity(*sim, "neck_pan", 0.5);
  run(*sim, 0.3, hold_torso);
  g = read_gyro(*sim);
  // Panning left at 0.5 rad/s with the head pitched up 0.3: rate about head z = 0.5 cos(0.3)
  EXPECT_NEAR(g.angular_velocity[2], 0.5 * std::cos(0.3), 0.05);
}

TEST(CogSim, NoTouchAtRest) {
  auto sim = make_sim();
  run(*sim, 0.5, hold_torso);
  for (std::size_t c = 0; c < kTactileChannels.size(); ++c) {
    EXPECT_DOUBLE_EQ(tactile_force(*sim, c), 0.0) << kTactileChannels[c];
    EXPECT_LT(tactile_voltage(*sim, c), 0.05);
  }
}

TEST(CogSim, SameSeedIsBitForBitIdentical) {
  auto a = make_sim(11), b = make_sim(11), c = make_sim(12);
  std::vector<double> pa, pb, pc;
  for (auto* s : {a.get(), b.get(), c.get()}) {
    auto& out = s == a.get() ? pa : (s == b.get() ? pb : pc);
    run(*s, 0.6, [&](CogSim& x) {
      hold_torso(x);
      set_torque(x, "r_sh_a", 8.0 + 2.0 * x.data->time);
      set_torque(x, "l_elbow", 3.0);
      out.push_back(pot_angle(x, "r_sh_a"));
      out.push_back(read_gyro(x).angular_velocity[1]);
      out.push_back(tactile_voltage(x, 2));
    });
    set_head_velocity(*s, "neck_pan", 0.3);
    step(*s, 100);
  }
  const mjModel* m = a->model.get();
  EXPECT_EQ(0, std::memcmp(a->data->qpos, b->data->qpos, sizeof(mjtNum) * m->nq));
  EXPECT_EQ(0, std::memcmp(a->data->qvel, b->data->qvel, sizeof(mjtNum) * m->nv));
  EXPECT_EQ(0, std::memcmp(a->data->sensordata, b->data->sensordata, sizeof(mjtNum) * m->nsensordata));
  EXPECT_EQ(0, std::memcmp(a->data->ctrl, b->data->ctrl, sizeof(mjtNum) * m->nu));
  EXPECT_EQ(pa, pb);
  EXPECT_EQ(a->delivered_nm, b->delivered_nm);
  // Another seed: same physics (noise is not fed back here), different readings.
  EXPECT_EQ(0, std::memcmp(a->data->qpos, c->data->qpos, sizeof(mjtNum) * m->nq));
  EXPECT_NE(pa, pc);
}

// The toys settle on the table and sleep: exactly still, no contacts with the table; the
// robot, which never reaches the table here, moves as with the toys awake.
TEST(CogSim, ToysLyingStillSleepWithoutChangingTheRobot) {
  auto sim = make_sim(5);
  CogSimParams awake_params;
  awake_params.seed = 5;
  awake_params.toys_sleep = false;
  auto awake = make_cog_sim(awake_params);
  auto drive = [](CogSim& s) {
    hold_torso(s);
    set_torque(s, "r_sh_a", 3.0 * std::sin(4.0 * s.data->time));
  };
  for (auto t : kToys) EXPECT_FALSE(toy_asleep(*sim, t)) << t;
  run(*sim, 1.0, drive);
  run(*awake, 1.0, drive);
  for (auto t : kToys) {
    EXPECT_TRUE(toy_asleep(*sim, t)) << t;
    EXPECT_FALSE(toy_asleep(*awake, t)) << t;
  }
  EXPECT_EQ(sim->data->ncon, 0);
  EXPECT_GT(awake->data->ncon, 4);
  const std::vector<double> q(sim->data->qpos, sim->data->qpos + sim->model->nq);
  run(*sim, 0.5, drive);
  run(*awake, 0.5, drive);
  for (auto t : kToys) {  // exactly where they fell asleep, and about where the awake ones lie
    const int adr = sim->model->jnt_qposadr[require_id(*sim, mjOBJ_JOINT, t)];
    for (int k = 0; k < 7; ++k) EXPECT_EQ(sim->data->qpos[adr + k], q[adr + k]) << t;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sim->data->qpos[adr + k], awake->data->qpos[adr + k], 1e-3) << t;
  }
  // Not bit for bit: MuJoCo solves all constraints at once, and the toys' contacts shift
  // the solver's iterates (tolerance 1e-8) under the robot's joint limits too.
  for (auto j : kTorqueJoints) EXPECT_NEAR(joint_angle(*sim, j), joint_angle(*awake, j), 1e-6) << j;
}

// A sleeping toy wakes when something touches it, when it is moved from outside and when
// an equality holds it; awake it moves by the physics (the block dropped on the cube
// comes to lie on it) and sleeps again once still.
TEST(CogSim, ASleepingToyWakesWhenTouchedMovedOrHeld) {
  auto sim = make_sim();
  run(*sim, 1.0, hold_torso);
  ASSERT_TRUE(toy_asleep(*sim, "purple_cube"));
  mjModel* m = sim->model.get();
  const int cube = m->jnt_qposadr[require_id(*sim, mjOBJ_JOINT, "purple_cube")];
  const int block = m->jnt_qposadr[require_id(*sim, mjOBJ_JOINT, "yellow_block")];
  const double cube_x = sim->data->qpos[cube];
  sim->data->qpos[block] = cube_x;  // 4.5 cm above the cube, upright
  sim->data->qpos[block + 1] = sim->data->qpos[cube + 1];
  sim->data->qpos[block + 2] = sim->data->qpos[cube + 2] + 0.1;
  for (int k = 0; k < 4; ++k) sim->data->qpos[block + 3 + k] = k == 0;
  run(*sim, 0.002, hold_torso);
  EXPECT_FALSE(toy_asleep(*sim, "yellow_block"));  // moved from outside
  EXPECT_TRUE(toy_asleep(*sim, "purple_cube"));
  bool cube_woke = false;
  for (int i = 0; i < 400 && !cube_woke; ++i) run(*sim, 0.001, hold_torso), cube_woke = !toy_asleep(*sim, "purple_cube");
  EXPECT_TRUE(cube_woke) << "the falling block never touched the cube";
  run(*sim, 3.0, hold_torso);
  EXPECT_TRUE(toy_asleep(*sim, "purple_cube"));
  EXPECT_TRUE(toy_asleep(*sim, "yellow_block"));
  // The block lies on the cube (half-sizes 0.03 and 0.025), which took its weight.
  EXPECT_NEAR(sim->data->qpos[block + 2] - sim->data->qpos[cube + 2], 0.055, 2e-3);
  EXPECT_NEAR(sim->data->qpos[block], cube_x, 2e-3);
  m->eq_active[require_id(*sim, mjOBJ_EQUALITY, "present_red_ball")] = 1;
  run(*sim, 0.002, hold_torso);
  EXPECT_FALSE(toy_asleep(*sim, "red_ball"));
  run(*sim, 1.0, hold_torso);
  EXPECT_FALSE(toy_asleep(*sim, "red_ball")) << "held, it must not sleep";
  EXPECT_THROW(toy_asleep(*sim, "blue_whale"), InputError);
  EXPECT_THROW(wake_toy(*sim, "blue_whale"), InputError);
}

TEST(CogSim, RestoringASnapshotRepeatsTheFutureBitForBit) {
  auto sim = make_sim(5);
  auto drive = [](CogSim& s) {
    hold_torso(s);
    set_torque(s, "r_sh_a", 5.0 * std::sin(10.0 * s.data->time));
    set_torque(s, "r_elbow", 2.0);
  };
  run(*sim, 0.2, drive);
  const CogSimSnapshot snap = snapshot(*sim);
  run(*sim, 0.3, drive);
  const bool slept = toy_asleep(*sim, "red_ball");
  const std::vector<double> q1(sim->data->qpos, sim->data->qpos + sim->model->nq);
  const double pot1 = pot_angle(*sim, "r_sh_a");
  restore(*sim, snap);
  EXPECT_DOUBLE_EQ(sim_time(*sim), snap.data->time);
  EXPECT_FALSE(toy_asleep(*sim, "red_ball"));  // the toys' sleep was restored too
  run(*sim, 0.3, drive);
  const std::vector<double> q2(sim->data->qpos, sim->data->qpos + sim->model->nq);
  EXPECT_EQ(q1, q2);
  EXPECT_EQ(slept, toy_asleep(*sim, "red_ball"));
  EXPECT_EQ(pot1, pot_angle(*sim, "r_sh_a"));  // the noise stream was restored too
  CogSimSnapshot empty;
  EXPECT_THROW(restore(*sim, empty), InputError);
  EXPECT_EQ(q2, std::vector<double>(sim->data->qpos, sim->data->qpos + sim->model->nq));
}

}  // namespace cog::devices
