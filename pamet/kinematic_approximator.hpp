#pragma once
// A tight kinematic transform (thesis §7.4, Appendix B.2's "tight" model): a serial chain
// of revolute joints seen through a camera, with a few parameters per link, fitted by
// weighted Levenberg-Marquardt. The body plan (each joint's axis in its parent link's
// frame) is a constant of the params; learned are, per joint, its zero offset φ_k and the
// link vector t_k to the next joint (the last to the tracked point), plus the chain base's
// pose in the output frame and, for images, the focal length:
//   G_0 = R_base, G_k = G_{k−1}·Rot(u_k, x_k + φ_k), p(x) = b + Σ_k G_k t_k,
//   pixels: y = (c_x + f p_x/p_z, c_y + f p_y/p_z) (frame x right, y down, z forward);
//   gaze:   y = (atan2(p_y, p_x), atan2(p_z, |p_xy|)) (frame x forward, y left, z up; rad);
//   point:  y = p;
//   gaze_distance: y = (pan, tilt, |p|) (the gaze's frame; rad, rad, m: what a tracker
//           with vergence reports, eye/vision's STATE.tracker).
// From pixels alone the chain's scale is not observable: lengths are in the units of the
// start ranges ("m" nominally), predictions and the Jacobian ∂y/∂x do not depend on it.
#include <array>
#include <cstdint>
#include <vector>

#include "pamet/samples.hpp"

namespace cog::pamet {

/// What a kinematic chain's tracked point is observed as.
enum class KinematicOutput : std::uint8_t { kPixels = 0, kGaze = 1, kPoint = 2, kGazeDistance = 3 };
/// Output dimension of an observation kind (2, 2, 3, 3).
std::size_t output_dim(KinematicOutput o);

/// Constants of a kinematic approximator: the body plan and the fit's settings.
struct KinematicParams {
  std::vector<std::array<double, 3>> axes;  // joint k's axis in link k−1's frame (unit, 1..10 joints)
  KinematicOutput output = KinematicOutput::kPixels;
  double cx = 63.5, cy = 63.5;         // principal point (px), pixels only
  double focal_start_px = 64;          // focal length at a start (px), > 0
  int starts = 8;                      // random starts of a first fit, ≥ 1
  std::size_t start_samples = 200;     // evenly spread samples each start is fitted on, ≥ 10
  int start_iterations = 25;           // LM iterations per start, ≥ 1
  int iterations = 20;                 // LM iterations on all samples after the starts, ≥ 1
  int refit_iterations = 5;            // LM iterations of a refit from the fitted chain (EM's M-steps), ≥ 1
  double link_min = 0.05, link_max = 0.4;      // link-length range at a start (m), 0 < min ≤ max
  double distance_min = 0.3, distance_max = 1.2;  // base's distance from the origin at a start (m)
  std::uint64_t seed = 1;              // the starts' generator
};
/// Throws cog::InputError unless usable.
void validate(const KinematicParams& p);

/// A kinematic approximator: its params and the learned chain.
struct KinematicApprox {
  KinematicParams params;
  std::vector<double> offset;               // φ_k (rad)
  std::vector<std::array<double, 3>> link;  // t_k in link k's frame (m)
  std::array<double, 3> base_rot{};         // R_base as a rotation vector (rad)
  std::array<double, 3> base_pos{};         // b, joint 1's position in the output frame (m)
  double focal = 0;                         // f (px), pixels only
  bool fitted = false;
  double rms = 0;                           // weighted RMS residual per output value of the last fit
};

/// An unfitted approximator (throws InputError on bad params).
KinematicApprox make_kinematic_approx(const KinematicParams& p);
bool is_fitted(const KinematicApprox& a);
/// Throws InputError unless a's learned values match its params and are finite.
void validate(const KinematicApprox& a);
/// Weighted LM fit (inputs: one angle per joint, rad; outputs of the params' kind). A first
/// fit runs params.starts random starts on a subsample and refines the best on all samples;
/// a fitted approximator is refined from where it is (refit_iterations). Bad input throws,
/// a unchanged.
void fit(KinematicApprox& a, const SampleSet& s, const std::vector<double>& w);
/// ŷ at joint angles x (rad).
std::vector<double> predict(const KinematicApprox& a, const std::vector<double>& x);
/// ∂ŷ/∂x (dy × joints, row-major).
std::vector<double> jacobian(const KinematicApprox& a, const std::vector<double>& x);
/// The tracked point p(x) in the output frame (m), before the observation.
std::array<double, 3> chain_point(const KinematicApprox& a, const std::vector<double>& x);

}  // namespace cog::pamet
