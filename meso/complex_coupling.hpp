#pragma once
// Complex coupling (thesis §3.3.1, Appendix A): the skeleton is a kinematic tree of
// links with six parameters each — (x, y, z) of the joint in its parent's frame, α and
// β orienting the joint axis, and the joint angle θ — and a muscle is a line of force
// between two anchor points on different links. Its length is the anchors' distance;
// its torque on joint j is F·(p_A × p_B)_z / l in frame j (A on the proximal side),
// which equals F·∂l/∂θ_j. A precompiled fast path replaces the thesis' muscle compiler
// mesoc: l² is exactly multilinear in (1, cos θ_j, sin θ_j) of the joints a muscle
// spans, so its 3^N coefficients are fitted once and l, ∂l/∂θ follow in closed form.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "meso/skeletal_model.hpp"

namespace cog::meso {

/// One link of the tree. Child-to-parent transform: p_parent = q + Ry(β)·Rx(α)·Rz(θ)·p_child.
struct Link {
  std::string name;
  int parent = -1;                           // parent link index; -1 = the ground frame
  int joint = -1;                            // index into θ of this link's joint; -1 = rigid
  Eigen::Vector3d q = Eigen::Vector3d::Zero();  // m, origin (joint position) in the parent frame
  double alpha = 0;                          // rad, constant rotation about x
  double beta = 0;                           // rad, constant rotation about y
};

/// A kinematic tree; parents come before children.
struct Skeleton {
  std::vector<Link> links;
  int num_joints = 0;
};

/// A point fixed to a link (link = -1: the ground frame), coordinates in metres.
struct Anchor {
  int link = -1;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

/// A virtual muscle between two anchors. length_unit_m converts metres to the length
/// units shared with the simple model (lengths are reported as metres / length_unit_m).
struct ComplexMuscle {
  std::string name;
  Anchor a, b;
  double length_unit_m = 1.0;
};

/// Rotation Ry(β)·Rx(α)·Rz(θ) of a link relative to its parent.
Eigen::Matrix3d link_rotation(double alpha, double beta, double theta);

/// Poses of all links in the ground frame at θ: rotation and origin per link.
void forward_kinematics(const Skeleton& sk, const Eigen::VectorXd& theta, std::vector<Eigen::Matrix3d>& rot,
                        std::vector<Eigen::Vector3d>& origin);

/// Builds a Skeleton from where joints and axes are at the home posture (θ = 0),
/// given in ground coordinates; computes each link's six parameters.
class SkeletonBuilder {
 public:
  explicit SkeletonBuilder(int num_joints);
  /// Adds a link; returns its index. origin_w (m) and axis_w (unit-free) are in ground
  /// coordinates at home. Throws cog::InputError on a bad parent/joint or zero axis.
  int add_link(const std::string& name, int parent, int joint, const Eigen::Vector3d& origin_w,
               const Eigen::Vector3d& axis_w);
  /// An anchor on `link` at the ground-frame home position p_w (m).
  Anchor anchor(int link, const Eigen::Vector3d& p_w) const;
  /// Index of a link by name; throws cog::InputError if absent.
  int link(const std::string& name) const;
  const Skeleton& skeleton() const { return sk_; }

 private:
  Skeleton sk_;
  std::vector<Eigen::Matrix3d> rot_;
  std::vector<Eigen::Vector3d> org_;
};

class ComplexCoupling final : public SkeletalModel {
 public:
  /// Validates the tree (parents before children, each joint index used once) and the
  /// muscles (anchors on different links, length unit > 0) and fits the fast path.
  /// Throws cog::InputError on bad input or a muscle spanning more than 5 joints.
  ComplexCoupling(Skeleton sk, std::vector<ComplexMuscle> muscles);
  int num_joints() const override { return sk_.num_joints; }
  int num_muscles() const override { return static_cast<int>(muscles_.size()); }
  std::string kind() const override { return "complex"; }
  /// Fast path: closed-form l and ∂l/∂θ from the fitted coefficients.
  void evaluate(const Eigen::VectorXd& theta, Eigen::VectorXd& lengths,
                Eigen::MatrixXd& moment_arms) const override;
  /// Direct path (Appendix A): transforms the anchors into each spanned joint's frame
  /// and takes (p_A × p_B)_z / l. Same units as evaluate().
  void evaluate_direct(const Eigen::VectorXd& theta, Eigen::VectorXd& lengths,
                       Eigen::MatrixXd& moment_arms) const;
  /// Anchor positions of muscle m in the ground frame at θ (m).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> anchors_world(int m, const Eigen::VectorXd& theta) const;
  /// θ indices of the joints muscle m spans.
  const std::vector<int>& spanned_joints(int m) const { return compiled_[m].joints; }
  const Skeleton& skeleton() const { return sk_; }
  const std::vector<ComplexMuscle>& muscles() const { return muscles_; }

 private:
  struct Span {
    int link;
    bool a_distal;  // true if anchor A is on the far side of this joint from the ground-ward path
  };
  struct Compiled {
    std::vector<int> joints;     // θ indices
    std::vector<double> coeff;   // 3^N coefficients of l² (m²)
  };
  Skeleton sk_;
  std::vector<ComplexMuscle> muscles_;
  std::vector<std::vector<Span>> spans_;
  std::vector<Compiled> compiled_;
};

}  // namespace cog::meso
