#pragma once
// Test fixtures of the transform tests: a Cog-like right arm seen by a camera, with known
// parameters, and random poses of it in the babbling box.
#include <vector>

#include "common/rng.hpp"
#include "pamet/kinematic_approximator.hpp"

namespace cog::pamet::fixtures {

/// Three shoulder axes at one point, the elbow, the hand; the hand in view of a camera of
/// focal 70 px (for pixels), with small joint-zero offsets.
inline KinematicApprox cog_arm(KinematicOutput out = KinematicOutput::kPixels) {
  KinematicParams p;
  p.axes = {{0, -1, 0}, {-1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
  p.output = out;
  auto a = make_kinematic_approx(p);
  a.offset = {0.05, -0.02, 0.1, 0.0};
  a.link = {{0, 0, 0}, {0, 0, 0}, {0, 0, -0.28}, {0, 0.01, -0.30}};
  a.base_rot = {1.9, 0.4, -0.3};
  a.base_pos = {-0.34, -0.2, 0.75};
  a.focal = 70;
  a.fitted = true;
  return a;
}

/// A pose uniform in the box the tests babble in (rad).
inline std::vector<double> random_pose(Rng& rng) {
  return {rng.uniform(0.2, 1.4), rng.uniform(0.0, 0.7), rng.uniform(-0.6, 0.6), rng.uniform(0.3, 1.6)};
}

}  // namespace cog::pamet::fixtures
