#pragma once
// The skeletal model (thesis §3.3): muscle lengths l(θ) and joint torques τ(F, θ).
// Both of the thesis' models sit behind this interface so msprings can switch between
// them at run time. Lengths are in "length units" chosen so that a muscle with moment
// arm 1 changes length by 1 unit per radian; forces are then in N·m per unit and
// stiffness in N·m per unit (N·m/rad for a unit moment arm).
#include <Eigen/Core>
#include <string>

namespace cog::meso {

class SkeletalModel {
 public:
  virtual ~SkeletalModel() = default;
  /// Number of joint angles θ the model reads.
  virtual int num_joints() const = 0;
  /// Number of muscles it models.
  virtual int num_muscles() const = 0;
  /// "simple" or "complex".
  virtual std::string kind() const = 0;
  /// Muscle lengths l(θ) (units) and moment arms R = ∂l/∂θ (units/rad, muscles × joints).
  /// θ must have num_joints() finite entries (checked by callers such as msprings).
  virtual void evaluate(const Eigen::VectorXd& theta, Eigen::VectorXd& lengths,
                        Eigen::MatrixXd& moment_arms) const = 0;
};

/// Joint torques τ = Rᵀ F (N·m) from moment arms R (muscles × joints) and muscle forces F.
inline Eigen::VectorXd joint_torques(const Eigen::MatrixXd& moment_arms, const Eigen::VectorXd& forces) {
  return moment_arms.transpose() * forces;
}

}  // namespace cog::meso
