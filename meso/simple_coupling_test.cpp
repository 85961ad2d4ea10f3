#include "meso/simple_coupling.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"

using namespace cog::meso;

TEST(SimpleCoupling, LengthsAndTorquesHandComputed) {
  Eigen::MatrixXd r(2, 2);
  r << 1.0, 0.0,   // mono on joint 0
      0.5, -2.0;   // two-joint muscle
  SimpleCoupling sc(r, Eigen::Vector2d(0.1, -0.2));
  Eigen::VectorXd l;
  Eigen::MatrixXd R;
  sc.evaluate(Eigen::Vector2d(0.6, 0.3), l, R);
  // l0 = 1·(0.6-0.1) = 0.5; l1 = 0.5·0.5 - 2·0.5 = -0.75
  EXPECT_NEAR(l[0], 0.5, 1e-15);
  EXPECT_NEAR(l[1], -0.75, 1e-15);
  // τ0 = 3·1 + 4·0.5 = 5; τ1 = 4·(-2) = -8
  const Eigen::VectorXd tau = joint_torques(R, Eigen::Vector2d(3.0, 4.0));
  EXPECT_NEAR(tau[0], 5.0, 1e-15);
  EXPECT_NEAR(tau[1], -8.0, 1e-15);
  EXPECT_EQ(sc.kind(), "simple");
}

TEST(SimpleCoupling, BadInputRefused) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(SimpleCoupling(r, Eigen::Vector3d::Zero()), cog::InputError);
  Eigen::MatrixXd rn = r;
  rn(0, 1) = NAN;
  EXPECT_THROW(SimpleCoupling(rn, Eigen::Vector2d::Zero()), cog::InputError);
  Eigen::MatrixXd rz = r;
  rz(1, 1) = 0;
  EXPECT_THROW(SimpleCoupling(rz, Eigen::Vector2d::Zero()), cog::InputError);
  EXPECT_THROW(SimpleCoupling(Eigen::MatrixXd(0, 0), Eigen::VectorXd()), cog::InputError);
}
