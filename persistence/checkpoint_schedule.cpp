#include "persistence/checkpoint_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::persistence {

namespace {
void require_now(const CheckpointScheduleState& state, double now_s) {
  COG_REQUIRE(std::isfinite(now_s), "checkpoint schedule: robot time must be finite, got " << now_s);
  COG_REQUIRE(now_s >= state.last_robot_time_s, "checkpoint schedule: robot time " << now_s
                                                    << " s is before the last checkpoint at "
                                                    << state.last_robot_time_s << " s");
}
}  // namespace

void validate(const CheckpointScheduleParams& params) {
  COG_REQUIRE(std::isfinite(params.period_robot_min) && params.period_robot_min > 0,
              "checkpoint schedule: period must be finite and > 0 robot minutes, got " << params.period_robot_min);
}

bool checkpoint_due(const CheckpointScheduleParams& params, const CheckpointScheduleState& state, double now_s) {
  validate(params);
  require_now(state, now_s);
  return now_s - state.last_robot_time_s >= params.period_robot_min * 60.0;
}

void note_checkpoint(CheckpointScheduleState& state, double now_s) {
  require_now(state, now_s);
  state.last_robot_time_s = now_s;
}

double seconds_until_due(const CheckpointScheduleParams& params, const CheckpointScheduleState& state, double now_s) {
  validate(params);
  require_now(state, now_s);
  return std::max(0.0, state.last_robot_time_s + params.period_robot_min * 60.0 - now_s);
}

}  // namespace cog::persistence
