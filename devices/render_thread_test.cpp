#include "devices/render_thread.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "devices/trainer.hpp"

namespace cog::devices {
namespace {

void hold_torso(CogSim& sim) {
  for (const char* j : {"hip_a", "hip_b", "yoke"})
    set_torque(sim, j, -800.0 * joint_angle(sim, j) - 80.0 * joint_velocity(sim, j));
}

// The thread draws the sim as it was when the views were taken, however far the physics
// has gone on since: the frames equal a Renderer's at that moment.
TEST(RenderThread, DrawsTheMomentOfSubmitWhileThePhysicsGoesOn) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  present_object(tr, *sim, "red_ball", 0.0, 0.2, -0.1, 0.4, 0.3, 1.0);
  Renderer here(*sim);
  RenderThread thread(*sim, {"right_wide", "left_wide"});
  EXPECT_FALSE(thread.gl_renderer().empty());
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 150; ++i) hold_torso(*sim), trainer_step(tr, *sim, 1);
    const Image right = here.render(*sim, "right_wide"), left = here.render(*sim, "left_wide");
    thread.submit(*sim);
    EXPECT_TRUE(thread.pending());
    for (int i = 0; i < 50; ++i) hold_torso(*sim), trainer_step(tr, *sim, 1);  // the ball moves on
    const auto& frames = thread.collect();
    EXPECT_FALSE(thread.pending());
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0].rgb, right.rgb) << "frame " << k;
    EXPECT_EQ(frames[1].rgb, left.rgb) << "frame " << k;
    EXPECT_NE(here.render(*sim, "right_wide").rgb, right.rgb) << "the ball did not move";
  }
}

TEST(RenderThread, OneJobAtATime) {
  auto sim = make_cog_sim(CogSimParams{});
  RenderThread thread(*sim, {"left_narrow"});
  EXPECT_THROW(thread.collect(), InputError);
  thread.submit(*sim);
  EXPECT_THROW(thread.submit(*sim), InputError);
  EXPECT_EQ(thread.collect().at(0).rgb.size(), 128u * 128u * 3u);
  thread.submit(*sim);  // left in flight: the destructor waits for it
}

TEST(RenderThread, RefusesBadCameras) {
  auto sim = make_cog_sim(CogSimParams{});
  EXPECT_THROW(RenderThread(*sim, {}), InputError);
  EXPECT_THROW(RenderThread(*sim, {"left_wide", "third_eye"}), InputError);
}

}  // namespace
}  // namespace cog::devices
