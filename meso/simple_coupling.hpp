#pragma once
// Simple coupling (thesis §3.3.2, Figure 3-8): each muscle is a cable over pulleys of
// radius r_jm on the joints it spans: τ_j = Σ_m F_m r_jm, l_m = Σ_j r_jm (θ_j − θ0_j).
#include "meso/skeletal_model.hpp"

namespace cog::meso {

class SimpleCoupling final : public SkeletalModel {
 public:
  /// radii: muscles × joints pulley radii (units/rad; 1 = one unit per radian);
  /// theta0: per-joint offset angles θ0 (rad). Throws cog::InputError on non-finite
  /// values, mismatched sizes or a muscle with no non-zero radius.
  SimpleCoupling(Eigen::MatrixXd radii, Eigen::VectorXd theta0);
  int num_joints() const override { return static_cast<int>(radii_.cols()); }
  int num_muscles() const override { return static_cast<int>(radii_.rows()); }
  std::string kind() const override { return "simple"; }
  void evaluate(const Eigen::VectorXd& theta, Eigen::VectorXd& lengths,
                Eigen::MatrixXd& moment_arms) const override;
  /// The pulley radii (muscles × joints).
  const Eigen::MatrixXd& radii() const { return radii_; }

 private:
  Eigen::MatrixXd radii_;
  Eigen::VectorXd theta0_;
};

}  // namespace cog::meso
