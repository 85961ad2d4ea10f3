#include "supervision/strategy.hpp"

#include <cmath>

#include "common/check.hpp"
#include "supervision/restart_intensity.hpp"

namespace cog::supervision {

std::string to_string(Strategy x) {
  switch (x) {
    case Strategy::one_for_one: return "one_for_one";
    case Strategy::one_for_all: return "one_for_all";
    case Strategy::rest_for_one: return "rest_for_one";
    case Strategy::simple_one_for_one: return "simple_one_for_one";
  }
  return "?";
}

std::string to_string(RestartType x) {
  switch (x) {
    case RestartType::permanent: return "permanent";
    case RestartType::transient: return "transient";
    case RestartType::temporary: return "temporary";
  }
  return "?";
}

std::string to_string(ChildType x) { return x == ChildType::worker ? "worker" : "supervisor"; }

std::string to_string(ExitKind x) {
  switch (x) {
    case ExitKind::normal: return "normal";
    case ExitKind::shutdown: return "shutdown";
    case ExitKind::crash: return "crash";
  }
  return "?";
}

Strategy parse_strategy(const std::string& name) {
  for (auto s : {Strategy::one_for_one, Strategy::one_for_all, Strategy::rest_for_one,
                 Strategy::simple_one_for_one})
    if (to_string(s) == name) return s;
  COG_REQUIRE(false, "unknown supervision strategy '" << name
                                                      << "' (one_for_one, one_for_all, rest_for_one, simple_one_for_one)");
}

RestartType parse_restart_type(const std::string& name) {
  for (auto r : {RestartType::permanent, RestartType::transient, RestartType::temporary})
    if (to_string(r) == name) return r;
  COG_REQUIRE(false, "unknown restart type '" << name << "' (permanent, transient, temporary)");
}

void validate(const SupervisorFlags& flags) {
  COG_REQUIRE(!flags.name.empty(), "supervisor flags: name must not be empty");
  validate_intensity(flags.max_restarts, flags.period_s);
  COG_REQUIRE(std::isfinite(flags.tree_timeout_s) && flags.tree_timeout_s > 0.0,
              "supervisor flags: tree timeout must be a finite number of seconds > 0, got "
                  << flags.tree_timeout_s);
}

bool should_restart(RestartType type, ExitKind kind) {
  switch (type) {
    case RestartType::permanent: return true;
    case RestartType::transient: return kind == ExitKind::crash;
    case RestartType::temporary: return false;
  }
  return false;
}

RestartPlan plan_restart(Strategy strategy, const std::vector<ChildView>& children, std::size_t dead,
                         ExitKind kind) {
  COG_REQUIRE(dead < children.size(),
              "plan_restart: child index " << dead << " out of range (" << children.size() << " children)");
  RestartPlan plan;
  const RestartType type = children[dead].restart;
  if (!should_restart(type, kind)) {
    if (type == RestartType::temporary) plan.remove.push_back(dead);
    return plan;
  }
  plan.restart = true;
  std::size_t first = dead;
  std::size_t last = dead + 1;  // affected range [first, last)
  if (strategy == Strategy::one_for_all) {
    first = 0;
    last = children.size();
  } else if (strategy == Strategy::rest_for_one) {
    last = children.size();
  }
  for (std::size_t i = last; i-- > first;) {
    if (i == dead || !children[i].running) continue;
    plan.stop.push_back(i);
    if (children[i].restart == RestartType::temporary) plan.remove.push_back(i);
  }
  for (std::size_t i = first; i < last; ++i) {
    if (children[i].restart == RestartType::temporary) continue;
    plan.start.push_back(i);
  }
  return plan;
}

std::vector<std::size_t> shutdown_order(const std::vector<ChildView>& children) {
  std::vector<std::size_t> order;
  for (std::size_t i = children.size(); i-- > 0;)
    if (children[i].running) order.push_back(i);
  return order;
}

}  // namespace cog::supervision
