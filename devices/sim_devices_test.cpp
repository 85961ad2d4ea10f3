#include "devices/sim_devices.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "devices/trainer.hpp"

namespace cog::devices {

TEST(SimDevices, TorqueBoardDrivesTheSimThroughTheInterface) {
  auto sim = make_cog_sim(CogSimParams{});
  std::unique_ptr<TorqueBoard> board = std::make_unique<SimTorqueBoard>(*sim);
  EXPECT_DOUBLE_EQ(board->torque_limit("r_elbow"), 10.0);
  std::vector<double> tau(kTorqueJoints.size(), 0.0);
  tau[3] = 4.0;  // r_elbow
  board->command_torques(tau);
  step(*sim, 300);
  EXPECT_GT(joint_angle(*sim, "r_elbow"), 0.2);
  EXPECT_NEAR(delivered_torque(*sim, "r_elbow"), 4.0, 1e-6);
  EXPECT_NEAR(board->encoder("hip_a"), joint_angle(*sim, "hip_a"), 0.5e-4 + 1e-12);
  EXPECT_THROW(board->encoder("r_elbow"), InputError);
  EXPECT_THROW(board->command_torque("r_elbow", std::nan("")), InputError);
  EXPECT_DOUBLE_EQ(sim->commanded_nm[3], 4.0);
}

TEST(SimDevices, AdBoardReadsPotsAndTactileVolts) {
  auto sim = make_cog_sim(CogSimParams{});
  SimAdBoard ad(*sim);
  set_joint_angle(*sim, "r_sh_b", 0.4);
  const auto pots = ad.pots();
  ASSERT_EQ(pots.size(), kNumPotJoints);
  EXPECT_NEAR(pots[1], 0.4, 0.01);  // 5 sd of the 2 mrad noise
  EXPECT_NE(ad.pot("r_sh_b"), ad.pot("r_sh_b"));  // fresh noise each read
  EXPECT_THROW(ad.pot("yoke"), InputError);
  for (double v : ad.tactile()) EXPECT_LT(v, 0.05);
  Trainer tr = make_trainer(*sim);
  squeeze(tr, *sim, "paddle_outer", 0.0, 3.0, 0.5);
  for (int i = 0; i < 400; ++i) {
    for (auto j : kTorqueJoints) set_torque(*sim, j, -60.0 * joint_angle(*sim, j) - 3.0 * joint_velocity(*sim, j));
    trainer_step(tr, *sim, 1);
  }
  const auto v = ad.tactile();
  EXPECT_NEAR(v[5], 5.0 * 3.0 / (3.0 + 1.5), 0.5);  // 3.33 V
  EXPECT_LT(v[4], 0.05);
}

TEST(SimDevices, HeadBoardAndGyro) {
  auto sim = make_cog_sim(CogSimParams{});
  SimHeadBoard head(*sim);
  SimGyro gyro(*sim);
  head.command_velocity("neck_pan", 0.4);
  for (int i = 0; i < 500; ++i) {
    for (auto j : {"hip_a", "hip_b", "yoke"}) set_torque(*sim, j, -800.0 * joint_angle(*sim, j) - 80.0 * joint_velocity(*sim, j));
    step(*sim, 1);
  }
  EXPECT_NEAR(head.encoder_velocity("neck_pan"), 0.4, 0.05);
  EXPECT_NEAR(head.encoder("neck_pan"), 0.2, 0.03);
  EXPECT_NEAR(gyro.read().angular_velocity[2], 0.4, 0.05);
  EXPECT_THROW(head.encoder("r_elbow"), InputError);
  EXPECT_THROW(head.command_position("neck_yaw", 0.0), InputError);
}

TEST(SimDevices, CameraNamesChecked) {
  auto sim = make_cog_sim(CogSimParams{});
  Renderer r(*sim);
  SimCamera cam(*sim, r, "right_wide");
  EXPECT_EQ(cam.name(), "right_wide");
  const Image im = cam.grab();
  EXPECT_EQ(im.width, 128);
  EXPECT_EQ(im.rgb.size(), 128u * 128u * 3u);
  EXPECT_THROW(SimCamera(*sim, r, "right_medium"), InputError);
}

}  // namespace cog::devices
