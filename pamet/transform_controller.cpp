#include "pamet/transform_controller.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"
#include "pamet/stats.hpp"
#include "pamet/transform.hpp"

namespace cog::pamet {

void validate(const TransformControlParams& p) {
  COG_REQUIRE(std::isfinite(p.rcond) && p.rcond >= 0 && p.rcond < 1, "transform controller: rcond must be in [0, 1)");
  COG_REQUIRE(std::isfinite(p.max_speed) && p.max_speed > 0, "transform controller: max_speed must be > 0");
  COG_REQUIRE(std::isfinite(p.gain) && p.gain > 0, "transform controller: gain must be > 0");
}

std::vector<double> joint_velocity(const TransformControlParams& p, const Approximator& f, const std::vector<double>& x,
                                   const std::vector<double>& ydot) {
  validate(p);
  const auto jac = jacobian(f, x);  // checks f and x
  const std::size_t cols = x.size(), rows = jac.size() / cols;
  COG_REQUIRE(ydot.size() == rows, "transform controller: ẏ has " << ydot.size() << " values, y has " << rows);
  auto xdot = solve_min_norm(jac, rows, cols, ydot, p.rcond);  // checks ẏ
  double peak = 0;
  for (double v : xdot) peak = std::max(peak, std::abs(v));
  if (peak > p.max_speed)
    for (double& v : xdot) v *= p.max_speed / peak;
  return xdot;
}

std::vector<double> velocity_toward(const TransformControlParams& p, const Approximator& f, const std::vector<double>& x,
                                    const std::vector<double>& y_goal) {
  validate(p);
  const auto y = predict(f, x);
  COG_REQUIRE(y_goal.size() == y.size(), "transform controller: goal has " << y_goal.size() << " values, y has " << y.size());
  require_finite(y_goal, "transform controller goal");
  std::vector<double> ydot(y.size());
  for (std::size_t k = 0; k < y.size(); ++k) ydot[k] = p.gain * (y_goal[k] - y[k]);
  return joint_velocity(p, f, x, ydot);
}

}  // namespace cog::pamet
