#include "supervision/restart_intensity.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::supervision {

void validate_intensity(int max_restarts, double period_s) {
  COG_REQUIRE(max_restarts >= 0,
              "restart intensity: max_restarts must be >= 0, got " << max_restarts);
  COG_REQUIRE(std::isfinite(period_s) && period_s > 0.0,
              "restart intensity: period must be a finite number of seconds > 0, got " << period_s);
}

RestartIntensity::RestartIntensity(int max_restarts, double period_s)
    : max_restarts_(max_restarts), period_s_(period_s) {
  validate_intensity(max_restarts, period_s);
}

bool RestartIntensity::record(double now_s) {
  COG_CHECK(std::isfinite(now_s), "restart time must be finite");
  COG_CHECK(times_.empty() || now_s >= times_.back(),
            "restart time went backwards: " << now_s << " < " << times_.back());
  while (!times_.empty() && now_s - times_.front() > period_s_) times_.pop_front();
  times_.push_back(now_s);
  return times_.size() <= static_cast<std::size_t>(max_restarts_);
}

}  // namespace cog::supervision
