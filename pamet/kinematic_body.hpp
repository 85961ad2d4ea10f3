#pragma once
// pamet's stand-in body (pure, no CAF): Cog's right arm and hand as eight kinematic joints
// for runs without MuJoCo. Joint velocity is `gain` × the commanded muscle velocity of the
// joint's meso muscle; an uncommanded joint relaxes to 0; a guiding hand pulls the joints
// it holds to its targets; potentiometer noise; limits ±limit. Joints: ShA ShB ShC El WrA
// WrB (the arm), Paddle Thumb (the hand). The module is pamet/kinematic-body
// (modules/kinds_bodies.cpp).
#include <array>
#include <cstdint>
#include <vector>

#include "common/rng.hpp"
#include "pamet/mover.hpp"

namespace cog::pamet {

/// Constants of the stand-in.
struct KinematicBodyParams {
  double relax = 0.2;        // 1/s: an uncommanded joint decays to 0 at this rate
  double noise = 0.0005;     // rad: σ of the potentiometer noise added at every step
  double gain = 0.1;         // (rad/s) per unit of commanded muscle velocity
  double guide_rate = 3.0;   // 1/s: a guiding hand pulls a joint to its target at this rate
  double limit = 1.2;        // rad: every joint stays within ±limit
};
/// Throws cog::InputError unless every value is finite, relax, noise, gain >= 0 and
/// guide_rate, limit > 0.
void validate(const KinematicBodyParams& p);

/// The eight joint angles (rad), arm then hand.
struct KinematicBodyState {
  std::array<double, 8> q{};
};

/// The meso muscle (mask bit and velocity slot) that drives each joint.
constexpr std::array<int, 8> kKinematicMuscleOf = {0, 1, 2, 3, 4, 5, 7, 8};

/// Advances dt seconds. `command`: the live muscle command (nullptr: none; a joint moves
/// only if its muscle's bit is set and the command has its velocity). `guide`: the
/// guiding hand's 8 targets (rad) then 8 weights (> 0: that joint is held), or empty.
/// Throws cog::InputError on dt <= 0, a guide of another size, or a non-finite velocity
/// or guide value the step would use (state unchanged).
void step_kinematic_body(const KinematicBodyParams& p, KinematicBodyState& s, const MaskedMuscleCommand* command,
                         const std::vector<double>& guide, double dt, Rng& rng);

}  // namespace cog::pamet
