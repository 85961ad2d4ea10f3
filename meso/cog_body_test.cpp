#include "meso/cog_body.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"

using namespace cog::meso;

TEST(CogBody, NamesAndOrder) {
  EXPECT_EQ(cog_joint("r_sh_a"), 0);
  EXPECT_EQ(cog_joint("r_wr_b"), 5);
  EXPECT_EQ(cog_joint("l_sh_a"), 6);
  EXPECT_EQ(cog_joint("r_thumb"), 12);
  EXPECT_EQ(cog_joint("yoke"), 16);
  EXPECT_EQ(cog_muscle("ShA"), 0);
  EXPECT_EQ(cog_muscle("WrB"), 5);
  EXPECT_EQ(cog_muscle("Biceps"), 6);
  EXPECT_EQ(cog_muscle("Paddle"), 7);
  EXPECT_EQ(cog_muscle("Thumb"), 8);
  EXPECT_EQ(cog_muscle("LWrB"), 17);
  EXPECT_THROW(cog_joint("neck_pan"), cog::InputError);
  EXPECT_THROW(cog_muscle("Deltoid"), cog::InputError);
}

TEST(CogBody, ModelsAgreeAtHome) {
  auto simple = cog_simple_coupling();
  auto complex = cog_complex_coupling();
  ASSERT_EQ(simple->num_muscles(), kCogMuscles);
  ASSERT_EQ(complex->num_muscles(), kCogMuscles);
  ASSERT_EQ(complex->num_joints(), kCogJoints);
  Eigen::VectorXd ls, lc;
  Eigen::MatrixXd Rs, Rc;
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(kCogJoints);
  simple->evaluate(home, ls, Rs);
  complex->evaluate(home, lc, Rc);
  // Every mono muscle: the same unit moment arm on its own joint; nothing elsewhere.
  for (int m = 0; m < kCogMuscles; ++m) {
    if (m == 6) continue;
    for (int j = 0; j < kCogJoints; ++j) EXPECT_NEAR(Rc(m, j), Rs(m, j), 1e-9) << m << "," << j;
  }
  // Biceps: matched on the elbow, and a same-sign moment arm on the shoulder.
  EXPECT_NEAR(Rc(6, 3), 0.5, 1e-9);
  EXPECT_GT(Rc(6, 0), 0.3);
  EXPECT_EQ(complex->spanned_joints(6).size(), 4u);  // r_sh_a, r_sh_b, r_sh_c, r_elbow
}

TEST(CogBody, PositiveJointMotionLengthensOwnMuscle) {
  auto complex = cog_complex_coupling();
  const auto& ranges = cog_joint_ranges();
  Eigen::VectorXd l;
  Eigen::MatrixXd R;
  // At the middle of each joint's range, the mono muscle's moment arm is positive.
  const int own[kCogMuscles] = {0, 1, 2, 3, 4, 5, -1, 13, 12, 14, 15, 16, 6, 7, 8, 9, 10, 11};
  for (int m = 0; m < kCogMuscles; ++m) {
    if (own[m] < 0) continue;
    Eigen::VectorXd th = Eigen::VectorXd::Zero(kCogJoints);
    th[own[m]] = 0.5 * (ranges[own[m]][0] + ranges[own[m]][1]);
    complex->evaluate(th, l, R);
    EXPECT_GT(R(m, own[m]), 0.5) << cog_muscle_names()[m];
  }
}

TEST(CogBody, FastPathMatchesDirectOnCog) {
  auto complex = cog_complex_coupling();
  Eigen::VectorXd th(kCogJoints);
  for (int j = 0; j < kCogJoints; ++j) th[j] = 0.3 * std::sin(1.7 * j + 0.4);
  Eigen::VectorXd lf, ld;
  Eigen::MatrixXd Rf, Rd;
  complex->evaluate(th, lf, Rf);
  complex->evaluate_direct(th, ld, Rd);
  EXPECT_LT((lf - ld).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((Rf - Rd).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(CogBody, ComplexMonoMusclesKeepTheirSignOverTheRange) {
  // The anchors are placed so a mono muscle's line of force never crosses its joint's
  // axis inside the joint's range (only the two-joint Biceps shows Figure 3-7's flaw).
  auto complex = cog_complex_coupling();
  const auto& ranges = cog_joint_ranges();
  const int own[kCogMuscles] = {0, 1, 2, 3, 4, 5, -1, 13, 12, 14, 15, 16, 6, 7, 8, 9, 10, 11};
  Eigen::VectorXd l;
  Eigen::MatrixXd R;
  for (int m = 0; m < kCogMuscles; ++m) {
    if (own[m] < 0) continue;
    for (int i = 0; i <= 50; ++i) {
      Eigen::VectorXd th = Eigen::VectorXd::Zero(kCogJoints);
      th[own[m]] = ranges[own[m]][0] + (ranges[own[m]][1] - ranges[own[m]][0]) * i / 50.0;
      complex->evaluate(th, l, R);
      EXPECT_GT(R(m, own[m]), 0.0) << cog_muscle_names()[m] << " at " << th[own[m]];
    }
  }
}
