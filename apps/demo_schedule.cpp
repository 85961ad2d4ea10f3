#include "apps/demo_schedule.hpp"

#include <algorithm>
#include <numeric>

#include "common/check.hpp"

namespace cog::apps {

std::vector<std::size_t> start_order(const std::vector<double>& expected_s) {
  std::vector<std::size_t> order(expected_s.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return expected_s[a] > expected_s[b]; });
  return order;
}

std::vector<LaneSlot> plan_lanes(const std::vector<double>& expected_s, int lanes) {
  COG_CHECK(lanes >= 1, "plan_lanes: lanes must be >= 1, got " << lanes);
  std::vector<double> free_at(static_cast<std::size_t>(lanes), 0.0);
  std::vector<LaneSlot> plan(expected_s.size());
  for (const auto i : start_order(expected_s)) {
    const auto lane = static_cast<std::size_t>(std::min_element(free_at.begin(), free_at.end()) - free_at.begin());
    plan[i] = {lane, free_at[lane], free_at[lane] + expected_s[i]};
    free_at[lane] = plan[i].end_s;
  }
  return plan;
}

double plan_wall_s(const std::vector<LaneSlot>& plan) {
  double wall = 0;
  for (const auto& s : plan) wall = std::max(wall, s.end_s);
  return wall;
}

int lane_count(std::optional<long> requested, long online_cpus, std::size_t stages) {
  if (requested) COG_REQUIRE(*requested >= 1, "--jobs must be at least 1, got " << *requested);
  const long want = requested ? *requested : online_cpus;
  const long most = static_cast<long>(std::max<std::size_t>(stages, 1));
  return static_cast<int>(std::clamp(want, 1L, most));
}

}  // namespace cog::apps
