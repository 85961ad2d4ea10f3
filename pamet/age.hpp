#pragma once
// Age gating (thesis §5.4.1): proto-modules hibernate until the robot reaches a set age
// (robot days). The thesis gives no numbers; the table below is our choice, sized so the
// movers explore long enough (≥ 200 s of activity per mover, §7.1) before the
// proto-controller wakes. The age module broadcasts age once per robot second.
#include <string>
#include <vector>

namespace cog::pamet {

/// One row: a proto-module and the age (robot days) at which it wakes.
struct WakeAge {
  std::string module;   // e.g. "proto-controller"
  double age_days = 0;  // wakes when age >= this
};

/// The default wake table:
///   proto-mover-modeller 0 d (at once), proto-controller 0.05 d (72 robot-min),
///   proto-action-modeller 0.05 d, proto-trigger-modeller 0.05 d,
///   proto-transform-modeller 0.1 d (144 robot-min).
/// The action and trigger proto-modules also need a controller / an actor to exist.
const std::vector<WakeAge>& default_wake_ages();

/// Wake age of `module` in `table`; throws cog::InputError for an unknown module.
double wake_age(const std::vector<WakeAge>& table, const std::string& module);
/// Whether `module` is awake at robot age `age_days` (finite, >= 0).
bool is_awake(const std::vector<WakeAge>& table, const std::string& module, double age_days);

/// Robot seconds per robot day.
constexpr double kSecondsPerDay = 86400.0;

}  // namespace cog::pamet
