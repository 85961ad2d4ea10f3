#pragma once
// The one-finger toy robot of thesis §5.1 (pure, no CAF): one joint θ pulled by a muscle
// whose set point x is driven in velocity; without a command the muscle goes limp (x
// follows θ, the finger stays where it is). The trainer's hand can move it (a guide pulls
// θ to a target). Six tactile channels (the hand's order, scenario.proto) report the
// touches the trainer makes, plus sensor noise. The module is pamet/finger-body
// (modules/finger_body.hpp).
#include <vector>

#include "common/rng.hpp"

namespace cog::pamet {

/// Constants of the finger.
struct FingerParams {
  double lo = -1.5, hi = 1.0;  // joint limits (rad): curled .. past pointing
  double spring = 8.0;         // θ follows x at this rate (1/s)
  double rest = -0.6;          // initial posture (rad)
  double guide_rate = 3.0;     // a guiding hand pulls θ to its target at this rate (1/s)
  double noise = 0.01;         // tactile sensor noise, uniform in [0, noise)
};
/// Throws cog::InputError unless the params are usable (finite, lo < rest < hi, rates > 0, noise >= 0).
void validate(const FingerParams& p);

/// Changing state: joint angle and muscle set point (rad).
struct FingerState {
  double theta = -0.6, x = -0.6;
};

/// Advances dt seconds. `driven`: a muscle command is live; `velocity`: its set-point
/// velocity (rad/s); `guide`: the trainer's hand's target (rad; NaN: not guiding, it
/// overrides the muscle). `touch`: the trainer's six touch levels (empty: none). Returns
/// the six tactile readings (touch clamped to [0, 1] + noise). Throws InputError on a
/// non-finite velocity or touch, or a touch of another size (state unchanged).
std::vector<double> step_finger(const FingerParams& p, FingerState& s, bool driven, double velocity, double guide,
                                const std::vector<double>& touch, double dt, Rng& rng);

}  // namespace cog::pamet
