#pragma once
// The shared robot vocabulary: names and orders of Cog's joints, tactile channels and
// cameras. Every board, reader and message that lists joints uses these orders.
#include <array>
#include <cstddef>
#include <string_view>

namespace cog::devices {

/// Torque-controlled joints (MEI boards, series-elastic): right arm, left arm, right
/// hand, torso. Angles in radians, torques in N*m.
inline constexpr std::array<std::string_view, 17> kTorqueJoints = {
    "r_sh_a", "r_sh_b", "r_sh_c", "r_elbow", "r_wr_a", "r_wr_b",
    "l_sh_a", "l_sh_b", "l_sh_c", "l_elbow", "l_wr_a", "l_wr_b",
    "r_thumb", "r_paddle",
    "hip_a", "hip_b", "yoke"};

/// Joints with potentiometers at the spring output (read through the A/D board):
/// the arms and the hand (the first 14 of kTorqueJoints).
inline constexpr std::size_t kNumPotJoints = 14;

/// Joints with optical encoders on the torque boards: the torso (last 3 of kTorqueJoints).
inline constexpr std::size_t kFirstEncoderJoint = 14;

/// Position-controlled head joints (radians), in the shared order.
inline constexpr std::array<std::string_view, 7> kHeadJoints = {
    "neck_pan", "neck_tilt", "neck_roll", "neck_lean", "eye_tilt", "eye_l_pan", "eye_r_pan"};

/// The six tactile signals, one per inner and outer surface of each digit.
inline constexpr std::array<std::string_view, 6> kTactileChannels = {
    "thumb_inner", "thumb_outer", "finger_inner", "finger_outer", "paddle_inner", "paddle_outer"};

/// The four cameras (two per eye); each gives 128x128 RGB.
inline constexpr std::array<std::string_view, 4> kCameras = {
    "left_wide", "right_wide", "left_narrow", "right_narrow"};

/// The toys of the room (free bodies of the model): red_ball, green_tube, yellow_block,
/// purple_cube. The trainer can present each; a toy lying still sleeps (cog_sim.hpp).
inline constexpr std::array<std::string_view, 4> kToys = {"red_ball", "green_tube", "yellow_block", "purple_cube"};

/// Camera image size in pixels.
inline constexpr int kImageSize = 128;

/// Index of a torque joint in kTorqueJoints; throws cog::InputError for an unknown name.
std::size_t torque_joint_index(std::string_view name);
/// Index of a head joint in kHeadJoints; throws cog::InputError for an unknown name.
std::size_t head_joint_index(std::string_view name);
/// Index of a tactile channel in kTactileChannels; throws cog::InputError if unknown.
std::size_t tactile_channel_index(std::string_view name);
/// Index of a camera in kCameras; throws cog::InputError for an unknown name.
std::size_t camera_index(std::string_view name);

}  // namespace cog::devices
