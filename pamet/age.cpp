#include "pamet/age.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {

const std::vector<WakeAge>& default_wake_ages() {
  static const std::vector<WakeAge> t{{"proto-mover-modeller", 0.0},
                                      {"proto-controller", 0.05},
                                      {"proto-action-modeller", 0.05},
                                      {"proto-trigger-modeller", 0.05},
                                      {"proto-transform-modeller", 0.1}};
  return t;
}

double wake_age(const std::vector<WakeAge>& table, const std::string& module) {
  for (const auto& w : table)
    if (w.module == module) return w.age_days;
  throw InputError("age: unknown proto-module '" + module + "'");
}

bool is_awake(const std::vector<WakeAge>& table, const std::string& module, double age_days) {
  COG_REQUIRE(std::isfinite(age_days) && age_days >= 0, "age: robot age must be finite and >= 0");
  return age_days >= wake_age(table, module);
}

}  // namespace cog::pamet
