#include "meso/complex_coupling.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"

using namespace cog::meso;

namespace {
// One revolute joint at the origin about ground z; A on the ground, B on the link.
ComplexCoupling one_joint(double unit = 1.0) {
  Skeleton sk;
  sk.num_joints = 1;
  sk.links.push_back(Link{"forearm", -1, 0, Eigen::Vector3d::Zero(), 0.0, 0.0});
  ComplexMuscle m{"m", Anchor{-1, Eigen::Vector3d(-0.25, 0.03, 0)}, Anchor{0, Eigen::Vector3d(0.05, 0.03, 0)}, unit};
  return ComplexCoupling(sk, {m});
}

// A 3-joint arm in space with a two-joint muscle and a muscle across a branch.
ComplexCoupling branched() {
  SkeletonBuilder b(4);
  const int torso = b.add_link("torso", -1, 0, {0, 0, 0}, {0, 0, 1});
  const int sh = b.add_link("shoulder", torso, 1, {0, -0.2, 0.5}, {0, -1, 0});
  const int el = b.add_link("forearm", sh, 2, {0, -0.2, 0.2}, {0.3, -1, 0.1});
  const int lsh = b.add_link("left", torso, 3, {0, 0.2, 0.5}, {1, 0, 0});
  std::vector<ComplexMuscle> ms;
  ms.push_back({"mono", b.anchor(torso, {-0.05, -0.2, 0.45}), b.anchor(sh, {-0.04, -0.2, 0.3}), 0.05});
  ms.push_back({"bi", b.anchor(torso, {-0.06, -0.2, 0.52}), b.anchor(el, {-0.04, -0.21, 0.18}), 0.04});
  ms.push_back({"cross", b.anchor(sh, {0.03, -0.2, 0.3}), b.anchor(lsh, {0.03, 0.2, 0.3}), 0.1});
  ms.push_back({"ground", b.anchor(-1, {0.1, 0.0, -0.1}), b.anchor(el, {0.02, -0.2, 0.0}), 0.03});
  return ComplexCoupling(b.skeleton(), ms);
}
}  // namespace

TEST(ComplexCoupling, OneJointHandComputed) {
  auto cc = one_joint();
  Eigen::VectorXd l;
  Eigen::MatrixXd R;
  for (bool fast : {false, true}) {
    auto eval = [&](double th) {
      if (fast) cc.evaluate(Eigen::VectorXd::Constant(1, th), l, R);
      else cc.evaluate_direct(Eigen::VectorXd::Constant(1, th), l, R);
    };
    eval(0.0);
    EXPECT_NEAR(l[0], 0.30, 1e-12);
    EXPECT_NEAR(R(0, 0), -0.009 / 0.30, 1e-12);  // (A×B)_z / l
    eval(M_PI / 2);
    EXPECT_NEAR(l[0], std::sqrt(0.0488), 1e-12);
    EXPECT_NEAR(R(0, 0), -0.0116 / std::sqrt(0.0488), 1e-12);
  }
}

TEST(ComplexCoupling, LengthUnitScalesBoth) {
  auto cc = one_joint(0.03);
  Eigen::VectorXd l;
  Eigen::MatrixXd R;
  cc.evaluate(Eigen::VectorXd::Constant(1, 0.0), l, R);
  EXPECT_NEAR(l[0], 10.0, 1e-10);
  EXPECT_NEAR(R(0, 0), -1.0, 1e-10);
}

TEST(ComplexCoupling, SpansFollowTheTree) {
  auto cc = branched();
  EXPECT_EQ(cc.spanned_joints(0), (std::vector<int>{1}));
  EXPECT_EQ(cc.spanned_joints(1), (std::vector<int>{2, 1}));
  EXPECT_EQ(cc.spanned_joints(2), (std::vector<int>{1, 3}));  // up one arm, down the other
  EXPECT_EQ(cc.spanned_joints(3), (std::vector<int>{2, 1, 0}));
}

TEST(ComplexCoupling, BuilderReproducesHomePositions) {
  SkeletonBuilder b(2);
  const int l0 = b.add_link("a", -1, 0, {0.1, 0.2, 0.3}, {0, -1, 0});
  const int l1 = b.add_link("b", l0, 1, {0.1, 0.2, 0.0}, {-1, 0, 0});
  const Anchor an = b.anchor(l1, {0.4, 0.5, 0.6});
  std::vector<Eigen::Matrix3d> rot;
  std::vector<Eigen::Vector3d> org;
  forward_kinematics(b.skeleton(), Eigen::Vector2d::Zero(), rot, org);
  EXPECT_NEAR((org[l1] - Eigen::Vector3d(0.1, 0.2, 0.0)).norm(), 0, 1e-12);
  EXPECT_NEAR((rot[l1].col(2) - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((rot[l0].col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((org[l1] + rot[l1] * an.p - Eigen::Vector3d(0.4, 0.5, 0.6)).norm(), 0, 1e-12);
  // Rotating joint 0 (axis -y) by +90° swings a point below it toward +x.
  forward_kinematics(b.skeleton(), Eigen::Vector2d(M_PI / 2, 0), rot, org);
  const Eigen::Vector3d below = org[l0] + rot[l0] * b.anchor(l0, {0.1, 0.2, 0.0}).p;
  EXPECT_NEAR((below - Eigen::Vector3d(0.4, 0.2, 0.3)).norm(), 0, 1e-12);
}

TEST(ComplexCoupling, FastPathMatchesDirectAndFiniteDifference) {
  auto cc = branched();
  cog::Rng rng(42);
  Eigen::VectorXd lf, ld, lp, lm;
  Eigen::MatrixXd Rf, Rd, Rtmp;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd th(4);
    for (int j = 0; j < 4; ++j) th[j] = rng.uniform(-3.0, 3.0);
    cc.evaluate(th, lf, Rf);
    cc.evaluate_direct(th, ld, Rd);
    ASSERT_LT((lf - ld).cwiseAbs().maxCoeff(), 1e-9) << trial;
    ASSERT_LT((Rf - Rd).cwiseAbs().maxCoeff(), 1e-9) << trial;
    // Moment arm = ∂l/∂θ (central differences).
    for (int j = 0; j < 4; ++j) {
      Eigen::VectorXd tp = th, tm = th;
      tp[j] += 1e-6;
      tm[j] -= 1e-6;
      cc.evaluate_direct(tp, lp, Rtmp);
      cc.evaluate_direct(tm, lm, Rtmp);
      const Eigen::VectorXd fd = (lp - lm) / 2e-6;
      ASSERT_LT((fd - Rd.col(j)).cwiseAbs().maxCoeff(), 1e-5) << "joint " << j << " trial " << trial;
    }
  }
}

TEST(ComplexCoupling, BadInputRefused) {
  Skeleton sk;
  sk.num_joints = 1;
  sk.links.push_back(Link{"x", -1, 0, Eigen::Vector3d::Zero(), 0, 0});
  const Anchor g{-1, Eigen::Vector3d(1, 0, 0)}, on{0, Eigen::Vector3d(0, 1, 0)};
  EXPECT_THROW(ComplexCoupling(sk, {}), cog::InputError);
  EXPECT_THROW(ComplexCoupling(sk, {{"same", on, on, 1.0}}), cog::InputError);
  EXPECT_THROW(ComplexCoupling(sk, {{"unit", g, on, 0.0}}), cog::InputError);
  EXPECT_THROW(ComplexCoupling(sk, {{"nan", g, Anchor{0, Eigen::Vector3d(NAN, 0, 0)}, 1.0}}), cog::InputError);
  Skeleton bad = sk;
  bad.links.push_back(Link{"dup", 0, 0, Eigen::Vector3d::Zero(), 0, 0});  // joint 0 twice
  EXPECT_THROW(ComplexCoupling(bad, {{"m", g, on, 1.0}}), cog::InputError);
  Skeleton rigid;
  rigid.num_joints = 1;
  rigid.links.push_back(Link{"r", -1, -1, Eigen::Vector3d::Zero(), 0, 0});
  EXPECT_THROW(ComplexCoupling(rigid, {{"m", g, Anchor{0, Eigen::Vector3d(0, 1, 0)}, 1.0}}), cog::InputError);
  SkeletonBuilder b(1);
  EXPECT_THROW(b.add_link("z", -1, 0, {0, 0, 0}, {0, 0, 0}), cog::InputError);
  EXPECT_THROW(b.add_link("p", 3, 0, {0, 0, 0}, {0, 0, 1}), cog::InputError);
  EXPECT_THROW(b.link("nobody"), cog::InputError);
}

TEST(ComplexCoupling, MuscleSpanningTooManyJointsRefused) {
  SkeletonBuilder b(6);
  int l = -1;
  for (int j = 0; j < 6; ++j) l = b.add_link("l" + std::to_string(j), l, j, {0.1 * j, 0, 0}, {0, 0, 1});
  const ComplexMuscle m{"long", b.anchor(-1, {0, 0.05, 0}), b.anchor(l, {0.6, 0.05, 0}), 1.0};
  EXPECT_THROW(ComplexCoupling(b.skeleton(), {m}), cog::InputError);
}
