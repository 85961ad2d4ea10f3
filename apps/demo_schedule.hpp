#pragma once
// The demo's lanes: how many stages run at once, and in which order they start so that
// the lanes finish together (longest first; greedy list scheduling). Pure: no processes.
#include <cstddef>
#include <optional>
#include <vector>

namespace cog::apps {

/// The order to start stages in: indices into `expected_s` (each stage's expected wall
/// time, s), longest first; stages of equal cost keep their table order.
std::vector<std::size_t> start_order(const std::vector<double>& expected_s);

/// One stage's place in a plan: its lane (0-based) and its expected start and end (s from
/// the demo's start).
struct LaneSlot {
  std::size_t lane = 0;
  double start_s = 0, end_s = 0;
};

/// The plan of `lanes` lanes (>= 1): stages start in start_order, each on the lane that
/// frees first (the lowest-numbered on a tie). One slot per stage, in table order.
std::vector<LaneSlot> plan_lanes(const std::vector<double>& expected_s, int lanes);

/// A plan's expected wall time (s): when its last stage ends (0 for no stages).
double plan_wall_s(const std::vector<LaneSlot>& plan);

/// The lane count: `requested` (--jobs) or else `online_cpus`, at most `stages` and at
/// least 1. Throws cog::InputError when `requested` is below 1.
int lane_count(std::optional<long> requested, long online_cpus, std::size_t stages);

}  // namespace cog::apps
