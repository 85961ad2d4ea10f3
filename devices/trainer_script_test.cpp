#include "devices/trainer_script.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::devices {
namespace {
const char* kScript = R"({"actions": [
  {"type": "squeeze", "channel": "thumb_inner", "t": 1.0, "force": 2.0, "duration": 0.5},
  {"type": "tap", "channel": "paddle_outer", "t": 2.0, "force": 1.0},
  {"type": "grab_arm", "arm": "right", "t": 3.0, "posture": [0.7, 0.3, 0.2, 1.0, 0.2, -0.3], "move": 1.5, "hold": 0.5},
  {"type": "present", "object": "red_ball", "t": 5.0, "pan": 0.2, "tilt": -0.1, "distance": 0.6, "move": 1.0, "hold": 2.0},
  {"type": "walk", "path": [[0.0, 2.0, 1.0], [4.0, 2.0, -1.0]]},
  {"type": "squeeze", "channel": "finger_inner", "thumb_channel": "thumb_inner", "t": 6.0, "force": 2.0, "duration": 0.5}
]})";
}  // namespace

TEST(TrainerScript, SchedulesEveryAction) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  EXPECT_EQ(apply_trainer_script(tr, *sim, nlohmann::json::parse(kScript)), 6u);
  ASSERT_EQ(tr.touches.size(), 4u);
  EXPECT_EQ(tr.touches[0].channel, 0u);
  EXPECT_DOUBLE_EQ(tr.touches[0].t_end, 1.5);
  EXPECT_EQ(tr.touches[1].channel, 5u);
  EXPECT_DOUBLE_EQ(tr.touches[1].t_end, 2.0 + tr.params.tap_duration_s);
  EXPECT_EQ(tr.touches[2].channel, 2u);  // the finger on finger_inner
  EXPECT_EQ(tr.touches[2].finger, 0u);
  EXPECT_EQ(tr.touches[3].channel, 0u);  // the thumb on thumb_inner
  EXPECT_EQ(tr.touches[3].finger, 1u);
  ASSERT_EQ(tr.grabs.size(), 1u);
  EXPECT_DOUBLE_EQ(tr.grabs[0].posture[3], 1.0);
  ASSERT_EQ(tr.presents.size(), 1u);
  EXPECT_EQ(tr.presents[0].object, "red_ball");
  EXPECT_DOUBLE_EQ(tr.presents[0].distance, 0.6);
  ASSERT_EQ(tr.walk.size(), 2u);
  EXPECT_DOUBLE_EQ(tr.walk[1].y, -1.0);
}

TEST(TrainerScript, MalformedScriptsChangeNothing) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  squeeze(tr, *sim, "finger_outer", 10.0, 1.0, 1.0);
  const char* bad[] = {
      R"([1, 2])",
      R"({"actions": 3})",
      R"({"actions": [{"type": "squeeze", "channel": "thumb_inner", "t": 1.0, "force": 2.0}]})",
      R"({"actions": [{"type": "squeeze", "channel": 7, "t": 1.0, "force": 2.0, "duration": 1}]})",
      R"({"actions": [{"type": "dance", "t": 1.0}]})",
      R"({"actions": [{"type": "tap", "channel": "thumb_inner", "t": 1.0, "force": 2.0},
                      {"type": "grab_arm", "arm": "right", "t": 3.0, "posture": [0, 0, 0], "move": 1, "hold": 1}]})",
      R"({"actions": [{"type": "tap", "channel": "thumb_inner", "t": 1.0, "force": 2.0},
                      {"type": "present", "object": "red_ball", "t": 5, "pan": 0, "tilt": 0, "distance": 9,
                       "move": 1, "hold": 1}]})",
      R"({"actions": [{"type": "walk", "path": [[0, 2, 1], [0, 2, 1]]}]})",
      R"({"actions": [{"type": "tap", "channel": "thumb_inner", "t": 10.5, "force": 2.0}]})",  // overlaps
      R"({"actions": [{"type": "squeeze", "channel": "finger_inner", "thumb_channel": "finger_inner", "t": 1.0,
                       "force": 2.0, "duration": 1}]})",  // one pad, two fingers
      R"({"actions": [{"type": "squeeze", "channel": "finger_inner", "thumb_channel": 2, "t": 1.0, "force": 2.0,
                       "duration": 1}]})",
  };
  for (const char* s : bad) {
    EXPECT_THROW(apply_trainer_script(tr, *sim, nlohmann::json::parse(s)), InputError) << s;
    EXPECT_EQ(tr.touches.size(), 1u) << s;
    EXPECT_TRUE(tr.grabs.empty()) << s;
    EXPECT_TRUE(tr.presents.empty()) << s;
    EXPECT_TRUE(tr.walk.empty()) << s;
  }
}

}  // namespace cog::devices
