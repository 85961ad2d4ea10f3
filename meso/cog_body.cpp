#include "meso/cog_body.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "common/check.hpp"

namespace cog::meso {
namespace {

// Home posture (all θ = 0): standing upright, arms hanging. Ground frame x forward,
// y to the robot's left, z up, origin at the hip gimbal. Metres.
constexpr double kShoulderY = 0.20;   // half the shoulder width
constexpr double kYokeZ = 0.30;       // yoke pivot above the hip
constexpr double kShoulderZ = 0.55;   // shoulder joints above the hip
constexpr double kUpperArm = kCogUpperArmM;
constexpr double kForearm = kCogForearmM;

struct MonoSpec {
  int muscle, joint;
  double rho;  // m, anchor distance from the joint axis (the anchors sit 0.1·rho apart along it)
};

Eigen::Vector3d perpendicular(const Eigen::Vector3d& u) {
  Eigen::Vector3d ref = std::abs(u.x()) > 0.9 ? Eigen::Vector3d(0, 0, -1) : Eigen::Vector3d(1, 0, 0);
  return (ref - ref.dot(u) * u).normalized();
}

}  // namespace

const std::array<std::string, kCogJoints>& cog_joint_names() {
  static const std::array<std::string, kCogJoints> n = {
      "r_sh_a", "r_sh_b", "r_sh_c", "r_elbow", "r_wr_a", "r_wr_b", "l_sh_a", "l_sh_b", "l_sh_c",
      "l_elbow", "l_wr_a", "l_wr_b", "r_thumb", "r_paddle", "hip_a", "hip_b", "yoke"};
  return n;
}

const std::array<std::string, kCogMuscles>& cog_muscle_names() {
  static const std::array<std::string, kCogMuscles> n = {
      "ShA", "ShB", "ShC", "El", "WrA", "WrB", "Biceps", "Paddle", "Thumb",
      "HipA", "HipB", "Yoke", "LShA", "LShB", "LShC", "LEl", "LWrA", "LWrB"};
  return n;
}

int cog_joint(const std::string& name) {
  const auto& n = cog_joint_names();
  for (int i = 0; i < kCogJoints; ++i)
    if (n[i] == name) return i;
  COG_REQUIRE(false, "unknown joint '" << name << "'");
  return -1;
}

int cog_muscle(const std::string& name) {
  const auto& n = cog_muscle_names();
  for (int i = 0; i < kCogMuscles; ++i)
    if (n[i] == name) return i;
  COG_REQUIRE(false, "unknown muscle '" << name << "'");
  return -1;
}

const std::array<std::array<double, 2>, kCogJoints>& cog_joint_ranges() {
  static const std::array<std::array<double, 2>, kCogJoints> r = {{
      {-0.5, 2.5}, {0.0, 1.6}, {-1.0, 1.0}, {0.0, 2.6}, {-1.0, 1.0}, {-1.5, 1.5},  // right arm
      {-0.5, 2.5}, {0.0, 1.6}, {-1.0, 1.0}, {0.0, 2.6}, {-1.0, 1.0}, {-1.5, 1.5},  // left arm
      {0.0, 1.5}, {0.0, 1.5},                                                      // hand
      {-0.4, 0.4}, {-0.3, 0.3}, {-1.0, 1.0}}};                                     // torso
  return r;
}

Eigen::VectorXd cog_torque_limits() {
  Eigen::VectorXd t(kCogJoints);
  t << 15, 15, 8, 10, 3, 3,  // right arm
      15, 15, 8, 10, 3, 3,   // left arm
      1.0, 1.0,              // hand
      40, 40, 20;            // torso
  return t;
}

Eigen::MatrixXd cog_simple_radii() {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(kCogMuscles, kCogJoints);
  const int own[kCogMuscles] = {0, 1, 2, 3, 4, 5, -1, 13, 12, 14, 15, 16, 6, 7, 8, 9, 10, 11};
  for (int m = 0; m < kCogMuscles; ++m)
    if (own[m] >= 0) r(m, own[m]) = 1.0;
  r(6, 0) = 0.6;  // Biceps on r_sh_a
  r(6, 3) = 0.5;  // Biceps on r_elbow
  return r;
}

std::shared_ptr<const SimpleCoupling> cog_simple_coupling() {
  return std::make_shared<const SimpleCoupling>(cog_simple_radii(), Eigen::VectorXd::Zero(kCogJoints));
}

std::shared_ptr<const ComplexCoupling> cog_complex_coupling() {
  using V = Eigen::Vector3d;
  SkeletonBuilder b(kCogJoints);
  // Torso: hip pitch (+ leans forward), hip roll, yoke rotation about the vertical.
  const int hip_a = b.add_link("hip_a", -1, 14, V(0, 0, 0), V(0, 1, 0));
  const int hip_b = b.add_link("hip_b", hip_a, 15, V(0, 0, 0), V(1, 0, 0));
  const int yoke = b.add_link("yoke", hip_b, 16, V(0, 0, kYokeZ), V(0, 0, 1));
  // Arms: side s = -1 right, +1 left. Flexion axes -y raise the hanging arm forward;
  // abduction raises it outward; humeral and wrist rotation about the limb's axis.
  int link_of_joint[kCogJoints];
  link_of_joint[14] = hip_a;
  link_of_joint[15] = hip_b;
  link_of_joint[16] = yoke;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? -1.0 : 1.0;
    const int j0 = side == 0 ? 0 : 6;
    const std::string p = side == 0 ? "r_" : "l_";
    const V sh(0, s * kShoulderY, kShoulderZ), el = sh - V(0, 0, kUpperArm), wr = el - V(0, 0, kForearm);
    int l = yoke;
    l = link_of_joint[j0 + 0] = b.add_link(p + "sh_a", l, j0 + 0, sh, V(0, -1, 0));
    l = link_of_joint[j0 + 1] = b.add_link(p + "sh_b", l, j0 + 1, sh, V(s, 0, 0));
    l = link_of_joint[j0 + 2] = b.add_link(p + "upper_arm", l, j0 + 2, sh, V(0, 0, s));
    l = link_of_joint[j0 + 3] = b.add_link(p + "forearm", l, j0 + 3, el, V(0, -1, 0));
    l = link_of_joint[j0 + 4] = b.add_link(p + "wr_a", l, j0 + 4, wr, V(-s, 0, 0));
    l = link_of_joint[j0 + 5] = b.add_link(p + "hand", l, j0 + 5, wr, V(0, 0, s));
    if (side == 0) {
      link_of_joint[12] = b.add_link("r_thumb", l, 12, wr + V(0.02, 0, -0.05), V(1, 0, 0));
      link_of_joint[13] = b.add_link("r_paddle", l, 13, wr + V(0.0, -0.01, -0.06), V(-1, 0, 0));
    }
  }
  const auto& sk = b.skeleton();
  const auto& ranges = cog_joint_ranges();
  const auto& names = cog_muscle_names();
  // Monoarticulate muscles: A on the parent link at angle 0 about the joint axis, B on
  // the joint's link at the same distance rho, ahead by Δ0 = π/2 − mid(range). The
  // chord's moment arm is about rho·cos((Δ0 + θ)/2): it keeps one sign (l grows with θ)
  // while 0 < Δ0 + θ < π, i.e. over the joint's range when that is narrower than π.
  const MonoSpec mono[] = {{0, 0, 0.05},   {1, 1, 0.05},   {2, 2, 0.04},   {3, 3, 0.04},   {4, 4, 0.025},
                           {5, 5, 0.02},   {7, 13, 0.015}, {8, 12, 0.015}, {9, 14, 0.08},  {10, 15, 0.08},
                           {11, 16, 0.08}, {12, 6, 0.05},  {13, 7, 0.05},  {14, 8, 0.04},  {15, 9, 0.04},
                           {16, 10, 0.025}, {17, 11, 0.02}};
  std::vector<ComplexMuscle> ms(kCogMuscles);
  std::vector<int> main_joint(kCogMuscles);
  std::vector<Eigen::Matrix3d> rot;
  std::vector<Eigen::Vector3d> org;
  forward_kinematics(sk, Eigen::VectorXd::Zero(kCogJoints), rot, org);
  for (const auto& m : mono) {
    const int link = link_of_joint[m.joint];
    const V o = org[link], u = rot[link].col(2), e1 = perpendicular(u);
    const double mid = 0.5 * (ranges[m.joint][0] + ranges[m.joint][1]);
    const double d0 = M_PI / 2 - mid;
    const V a = o + m.rho * e1 - 0.05 * m.rho * u;
    const V bb = o + m.rho * (Eigen::AngleAxisd(d0, u) * e1) + 0.05 * m.rho * u;
    ms[m.muscle] = ComplexMuscle{names[m.muscle], b.anchor(sk.links[link].parent, a), b.anchor(link, bb), 1.0};
    main_joint[m.muscle] = m.joint;
  }
  // Biceps: from behind the right shoulder on the yoke to the olecranon on the forearm.
  {
    const V sh(0, -kShoulderY, kShoulderZ), el = sh - V(0, 0, kUpperArm);
    ms[6] = ComplexMuscle{"Biceps", b.anchor(yoke, sh + V(-0.05, 0, -0.03)),
                          b.anchor(link_of_joint[3], el + V(-0.035, 0, -0.01)), 1.0};
    main_joint[6] = 3;
  }
  // Length units: moment arm on the main joint at home equals the simple model's radius.
  const ComplexCoupling metres(sk, ms);
  Eigen::VectorXd l;
  Eigen::MatrixXd R;
  metres.evaluate_direct(Eigen::VectorXd::Zero(kCogJoints), l, R);
  const Eigen::MatrixXd radii = cog_simple_radii();
  for (int m = 0; m < kCogMuscles; ++m) {
    const double arm = R(m, main_joint[m]);
    COG_CHECK(arm > 1e-4, "cog complex model: muscle " << names[m] << " has no moment arm at home");
    ms[m].length_unit_m = arm / radii(m, main_joint[m]);
  }
  return std::make_shared<const ComplexCoupling>(sk, ms);
}

}  // namespace cog::meso
