#include "devices/hand.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "devices/cog_sim.hpp"

namespace cog::devices {

TEST(Hand, GestureTorquesAndNames) {
  EXPECT_EQ(gesture_torques(HandGesture::reaching, 0.2), (std::array<double, 2>{-0.2, -0.2}));
  EXPECT_EQ(gesture_torques(HandGesture::grasping, 0.2), (std::array<double, 2>{0.2, 0.2}));
  EXPECT_EQ(gesture_torques(HandGesture::pinching, 0.2), (std::array<double, 2>{0.2, -0.2}));
  EXPECT_EQ(gesture_torques(HandGesture::pointing, 0.2), (std::array<double, 2>{-0.2, 0.2}));
  EXPECT_EQ(gesture_from_name("pinching"), HandGesture::pinching);
  EXPECT_EQ(gesture_name(HandGesture::pointing), "pointing");
  EXPECT_THROW(gesture_from_name("waving"), InputError);
  EXPECT_THROW(gesture_torques(HandGesture::grasping, 0.0), InputError);
  EXPECT_THROW(gesture_torques(HandGesture::grasping, std::nan("")), InputError);
}

TEST(Hand, GesturesReachTheStopsInTheSim) {
  for (HandGesture g : {HandGesture::reaching, HandGesture::grasping, HandGesture::pinching, HandGesture::pointing}) {
    auto sim = make_cog_sim(CogSimParams{});
    const auto tau = gesture_torques(g, 0.3);
    for (int i = 0; i < 800; ++i) {
      for (const char* j : {"hip_a", "hip_b", "yoke"})
        set_torque(*sim, j, -800.0 * joint_angle(*sim, j) - 80.0 * joint_velocity(*sim, j));
      set_torque(*sim, "r_thumb", tau[0]);
      set_torque(*sim, "r_paddle", tau[1]);
      step(*sim, 1);
    }
    const auto tr = joint_range(*sim, "r_thumb"), pr = joint_range(*sim, "r_paddle");
    EXPECT_NEAR(joint_angle(*sim, "r_thumb"), tau[0] > 0 ? tr[1] : tr[0], 0.03) << gesture_name(g);
    EXPECT_NEAR(joint_angle(*sim, "r_paddle"), tau[1] > 0 ? pr[1] : pr[0], 0.03) << gesture_name(g);
  }
}

}  // namespace cog::devices
