#include "devices/vocabulary.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::devices {

TEST(Vocabulary, OrdersAreTheSharedOnes) {
  EXPECT_EQ(kTorqueJoints[0], "r_sh_a");
  EXPECT_EQ(kTorqueJoints[5], "r_wr_b");
  EXPECT_EQ(kTorqueJoints[6], "l_sh_a");
  EXPECT_EQ(kTorqueJoints[12], "r_thumb");
  EXPECT_EQ(kTorqueJoints[13], "r_paddle");
  EXPECT_EQ(kTorqueJoints[kFirstEncoderJoint], "hip_a");
  EXPECT_EQ(kTorqueJoints[16], "yoke");
  EXPECT_EQ(kHeadJoints[0], "neck_pan");
  EXPECT_EQ(kHeadJoints[6], "eye_r_pan");
  EXPECT_EQ(kTactileChannels[3], "finger_outer");
  EXPECT_EQ(kCameras[2], "left_narrow");
}

TEST(Vocabulary, IndexLookups) {
  EXPECT_EQ(torque_joint_index("r_elbow"), 3u);
  EXPECT_EQ(torque_joint_index("yoke"), 16u);
  EXPECT_EQ(head_joint_index("eye_tilt"), 4u);
  EXPECT_EQ(tactile_channel_index("paddle_inner"), 4u);
  EXPECT_EQ(camera_index("right_narrow"), 3u);
}

TEST(Vocabulary, UnknownNamesRefused) {
  EXPECT_THROW(torque_joint_index("r_knee"), InputError);
  EXPECT_THROW(torque_joint_index("neck_pan"), InputError);  // a head joint, not torque
  EXPECT_THROW(head_joint_index("r_sh_a"), InputError);
  EXPECT_THROW(tactile_channel_index("palm"), InputError);
  EXPECT_THROW(camera_index("center_wide"), InputError);
  EXPECT_THROW(camera_index(""), InputError);
}

}  // namespace cog::devices
