#pragma once
// Cog's joints and virtual muscles as meso sees them: the joint order of θ, the muscle
// order of the command masks, and both skeletal models of the same muscle set.
//
// Joints (index: name), radians:
//   0 r_sh_a  1 r_sh_b  2 r_sh_c  3 r_elbow  4 r_wr_a  5 r_wr_b      right arm
//   6 l_sh_a  7 l_sh_b  8 l_sh_c  9 l_elbow 10 l_wr_a 11 l_wr_b      left arm
//  12 r_thumb 13 r_paddle                                            right hand
//  14 hip_a  15 hip_b  16 yoke                                       torso
// (The head is position-controlled and has no virtual muscles, thesis §3.2.)
//
// Muscles (index: name, joints spanned): bit i of a command mask addresses muscle i.
//   0 ShA (r_sh_a)  1 ShB (r_sh_b)  2 ShC (r_sh_c)  3 El (r_elbow)  4 WrA (r_wr_a)
//   5 WrB (r_wr_b)  — the Table 7.1 right-arm muscles, in the thesis' column order
//   6 Biceps (r_sh_a and r_elbow: a polyarticulate antagonist pair, biceps/triceps
//     long head; its length grows with flexion of both joints)
//   7 Paddle (r_paddle)  8 Thumb (r_thumb)  — Table 7.1 hand order (Paddle, Thumb)
//   9 HipA (hip_a) 10 HipB (hip_b) 11 Yoke (yoke)
//  12 LShA 13 LShB 14 LShC 15 LEl 16 LWrA 17 LWrB  — left arm
// Sign convention: a positive muscle velocity lengthens the muscle's set point and
// so drives its joints in the positive direction (Table 7.1: "Sa+" raises the arm).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "meso/complex_coupling.hpp"
#include "meso/simple_coupling.hpp"

namespace cog::meso {

inline constexpr int kCogJoints = 17;
inline constexpr int kCogMuscles = 18;
/// Segment lengths of the arm model (m): shoulder to elbow, elbow to wrist, wrist to palm.
inline constexpr double kCogUpperArmM = 0.28;
inline constexpr double kCogForearmM = 0.26;
inline constexpr double kCogHandM = 0.08;

/// Joint names in θ order.
const std::array<std::string, kCogJoints>& cog_joint_names();
/// Muscle names in mask order.
const std::array<std::string, kCogMuscles>& cog_muscle_names();
/// Index of a joint / muscle by name; throws cog::InputError if unknown.
int cog_joint(const std::string& name);
int cog_muscle(const std::string& name);

/// Mechanical range of each joint (rad), used to place the complex model's anchors and
/// by the experiments: {low, high}.
const std::array<std::array<double, 2>, kCogJoints>& cog_joint_ranges();
/// Torque limit of each joint's motor (N·m).
Eigen::VectorXd cog_torque_limits();

/// Pulley radii of the simple model (muscles × joints, units/rad): 1 on each muscle's
/// own joint; Biceps 0.6 on r_sh_a and 0.5 on r_elbow.
Eigen::MatrixXd cog_simple_radii();
/// The simple skeletal model of Cog (θ0 = 0).
std::shared_ptr<const SimpleCoupling> cog_simple_coupling();
/// The complex skeletal model of Cog: the kinematic tree of torso, arms and hand with
/// anchors for every muscle (dimensions in cog_body.cpp). Length units are chosen so
/// each muscle's moment arm on its main joint matches the simple model at θ = 0.
std::shared_ptr<const ComplexCoupling> cog_complex_coupling();

}  // namespace cog::meso
