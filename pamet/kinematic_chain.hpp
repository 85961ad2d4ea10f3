#pragma once
// The working form of a kinematic approximator's chain and its Levenberg-Marquardt fit
// (internal to kinematic_approximator.cpp; see kinematic_approximator.hpp for the model).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "pamet/kinematic_approximator.hpp"
#include "pamet/samples.hpp"

namespace cog::pamet::chain {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// The rotation by angle (rad) about a unit axis.
Matrix3d rot(const Vector3d& axis, double angle);
/// An array as a vector.
Vector3d vec(const std::array<double, 3>& a);
/// [v]×, the cross-product matrix.
Matrix3d skew(const Vector3d& v);
/// The rotation by the angle of cosine c and sine s about the unit axis u (Rodrigues).
Matrix3d rodrigues(const Vector3d& u, double c, double s);

// The chain in working form.
/// The learned chain (kinematic_approximator.hpp's parameters) with R_base as a matrix.
struct Chain {
  Matrix3d r_base = Matrix3d::Identity();
  Vector3d base = Vector3d::Zero();
  std::vector<Vector3d> link;
  std::vector<double> offset;
  double focal = 0;
  std::vector<double> offset_cs;  // cos φ_k, sin φ_k (kept by prepare())
  void prepare();  // fills offset_cs from offset
};

/// cos x_k, sin x_k of each sample's joint angles (2n per sample), computed once per fit.
std::vector<double> trig_table(const SampleSet& s);
/// Forward kinematics at joint angles given by their cosines and sines (cs: 2n values); if
/// given, also each joint's world axis ω_k, position o_k and the frame G_k it turns.
Vector3d forward(const KinematicParams& p, const Chain& c, const double* cs, std::vector<Vector3d>* omega = nullptr,
                 std::vector<Vector3d>* origin = nullptr, std::vector<Matrix3d>* frame = nullptr);
/// The same at joint angles x (rad).
Vector3d forward_at(const KinematicParams& p, const Chain& c, const std::vector<double>& x,
                    std::vector<Vector3d>* omega = nullptr, std::vector<Vector3d>* origin = nullptr);
/// Whether the observation of p is defined (in front of the camera, off the gaze pole).
bool observable(KinematicOutput o, const Vector3d& p);
/// y = h(p); optionally ∂y/∂p (dy × 3) and ∂y/∂f (pixels).
void observe(const KinematicParams& prm, double focal, const Vector3d& p, double* y, Eigen::Matrix<double, 3, 3>* dp,
             double* df);
/// Weighted squared error over the samples idx; +inf where an observation is undefined,
/// there or at any sample of `visible` (no accepted step hides a sample behind the camera).
double cost(const KinematicParams& p, const Chain& c, const SampleSet& s, const std::vector<double>& cs,
            const std::vector<double>& w, const std::vector<std::size_t>& idx, const std::vector<std::size_t>& visible);
/// Levenberg-Marquardt (Marquardt's diagonal scaling) from c over the samples idx, keeping
/// `visible` observable; returns the final cost.
double levenberg_marquardt(const KinematicParams& p, Chain& c, const SampleSet& s, const std::vector<double>& cs,
                           const std::vector<double>& w, const std::vector<std::size_t>& idx,
                           const std::vector<std::size_t>& visible, int iterations);

}  // namespace cog::pamet::chain
