#pragma once
// A transform as a controller (thesis §6.4): a velocity ẏ wanted in y-space becomes the
// joint velocity ẋ of least norm with J(x)·ẋ = ẏ, J = ∂f/∂x, through the SVD
// (`solve_min_norm`); directions J cannot move in (singular values below rcond·σ_max)
// are left alone. Slew limits keep the step bounded, as the arm's own do in the thesis.
#include <vector>

#include "pamet/approximator.hpp"

namespace cog::pamet {

/// Constants of a transform controller.
struct TransformControlParams {
  double rcond = 1e-3;       // relative singular-value cutoff, in [0, 1)
  double max_speed = 1.0;    // largest |ẋ|∞ sent (units of x per s), > 0; the whole vector is scaled
  double gain = 2.0;         // 1/s: ẏ = gain·(y_goal − f(x)) for goal-directed use, > 0
};
/// Throws cog::InputError unless usable.
void validate(const TransformControlParams& p);

/// ẋ (units of x/s) realising ẏ (units of y/s) at x, least norm, scaled to max_speed.
std::vector<double> joint_velocity(const TransformControlParams& p, const Approximator& f, const std::vector<double>& x,
                                   const std::vector<double>& ydot);
/// ẋ that drives f(x) toward y_goal: joint_velocity of gain·(y_goal − f(x)).
std::vector<double> velocity_toward(const TransformControlParams& p, const Approximator& f, const std::vector<double>& x,
                                    const std::vector<double>& y_goal);

}  // namespace cog::pamet
