#include "pamet/actor.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {

void validate(const ActorParams& p) {
  COG_REQUIRE(std::isfinite(p.gain) && p.gain > 0, "actor: gain must be > 0");
  COG_REQUIRE(std::isfinite(p.max_speed) && p.max_speed > 0, "actor: max_speed must be > 0");
  COG_REQUIRE(std::isfinite(p.threshold) && p.threshold > 0, "actor: threshold must be > 0");
  COG_REQUIRE(std::isfinite(p.timeout_s) && p.timeout_s > 0, "actor: timeout_s must be > 0");
  COG_REQUIRE(std::isfinite(p.initial_rate) && p.initial_rate >= 0, "actor: initial_rate must be >= 0");
  COG_REQUIRE(std::isfinite(p.rate_decay_s) && p.rate_decay_s > 0, "actor: rate_decay_s must be > 0");
  COG_REQUIRE(std::isfinite(p.deadline_s) && p.deadline_s > 0, "actor: deadline_s must be > 0");
}

ActorState init_actor(double t) {
  COG_REQUIRE(std::isfinite(t), "actor: non-finite creation time");
  ActorState s;
  s.created_t = t;
  return s;
}

double actor_random_rate(const ActorParams& p, const ActorState& s, double t) {
  const double age = std::max(0.0, t - s.created_t);
  return p.initial_rate * std::exp(-age / p.rate_decay_s);
}

std::vector<double> actor_goal(const ActionModel& m, const std::vector<double>& goal_param) {
  std::vector<double> g = goal_offset(m);
  if (m.kind == ActionKind::kPositionParameter) {
    COG_REQUIRE(goal_param.size() == g.size(), "actor: goal parameter has " << goal_param.size() << " axes, model "
                                                                            << g.size());
    for (std::size_t k = 0; k < g.size(); ++k) g[k] += goal_param[k];
  }
  return g;
}

ActorOutput step_actor(const ActorParams& p, const ActionModel& m, ActorState& s, double t, double dt,
                       const std::vector<double>& state, const std::vector<double>& goal_param, bool external,
                       Rng& rng) {
  validate(p);
  COG_REQUIRE(std::isfinite(t) && std::isfinite(dt) && dt > 0, "actor: bad time or dt");
  COG_REQUIRE(state.size() == m.axes.size(), "actor: state has " << state.size() << " axes, model " << m.axes.size());
  require_finite(state, "actor state");
  if (m.kind == ActionKind::kPositionParameter) require_finite(goal_param, "actor goal parameter");
  const std::vector<double> goal = actor_goal(m, goal_param);  // validates m and goal_param
  ActorOutput out;
  out.velocity.assign(state.size(), 0.0);
  if (s.expired) { out.expired = true; return out; }

  if (external) s.proven = true;
  if (!s.proven && t - s.created_t > p.deadline_s) {
    s.expired = true;
    s.pursuing = false;
    out.expired = true;
    return out;
  }
  if (external && !s.external_prev) { s.pursuing = true; s.pursuit_start_t = t; }
  s.external_prev = external;
  if (!s.pursuing && !external) {
    const double prob = 1.0 - std::exp(-actor_random_rate(p, s, t) * dt);
    if (rng.uniform() < prob) {
      s.pursuing = true;
      s.pursuit_start_t = t;
      out.self_activated = true;
    }
  }
  double err_max = 0, n2 = 0;
  for (std::size_t k = 0; k < state.size(); ++k) {
    if (!m.axes[k]) continue;
    const double e = goal[k] - state[k];
    err_max = std::max(err_max, std::fabs(e));
    out.velocity[k] = p.gain * e;
    n2 += out.velocity[k] * out.velocity[k];
  }
  if (s.pursuing && (err_max < p.threshold || t - s.pursuit_start_t >= p.timeout_s)) s.pursuing = false;
  out.active = s.pursuing || external;
  if (!out.active) {
    out.velocity.assign(state.size(), 0.0);
    return out;
  }
  const double n = std::sqrt(n2);
  if (n > p.max_speed)
    for (double& v : out.velocity) v *= p.max_speed / n;
  return out;
}

}  // namespace cog::pamet
