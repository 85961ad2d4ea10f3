#include <gtest/gtest.h>

#include "apps/demo_schedule.hpp"
#include "common/check.hpp"

namespace cog::apps {
namespace {

TEST(DemoSchedule, StartsLongestFirstAndKeepsTableOrderOnTies) {
  EXPECT_EQ(start_order({10, 300, 40, 300, 5}), (std::vector<std::size_t>{1, 3, 2, 0, 4}));
  EXPECT_TRUE(start_order({}).empty());
}

TEST(DemoSchedule, PlansTwoLanesThatFinishTogether) {
  // 300 + 300 on two lanes, then 120 / 60 / 60 fill the gaps: 420 s for 840 s of work.
  const auto plan = plan_lanes({60, 300, 120, 300, 60}, 2);
  ASSERT_EQ(plan.size(), 5u);
  EXPECT_EQ(plan[1].lane, 0u);  // the first 300 s stage
  EXPECT_EQ(plan[3].lane, 1u);  // the second, beside it
  EXPECT_DOUBLE_EQ(plan[2].start_s, 300);
  EXPECT_DOUBLE_EQ(plan[0].start_s, 300);
  EXPECT_DOUBLE_EQ(plan[4].start_s, 360);
  EXPECT_DOUBLE_EQ(plan_wall_s(plan), 420);
}

TEST(DemoSchedule, OneLaneIsTheSumAndManyLanesTheLongest) {
  const std::vector<double> cost{60, 300, 120};
  EXPECT_DOUBLE_EQ(plan_wall_s(plan_lanes(cost, 1)), 480);
  EXPECT_DOUBLE_EQ(plan_wall_s(plan_lanes(cost, 8)), 300);
  EXPECT_DOUBLE_EQ(plan_wall_s(plan_lanes({}, 2)), 0);
  EXPECT_THROW(plan_lanes(cost, 0), InvariantError);
}

TEST(DemoSchedule, LaneCountDefaultsToTheCpusWithinOneAndTheStages) {
  EXPECT_EQ(lane_count(std::nullopt, 2, 10), 2);
  EXPECT_EQ(lane_count(std::nullopt, 64, 10), 10);
  EXPECT_EQ(lane_count(std::nullopt, 0, 10), 1);  // sysconf's failure (-1) or 0 still runs
  EXPECT_EQ(lane_count(std::nullopt, -1, 10), 1);
  EXPECT_EQ(lane_count(3, 2, 10), 3);
  EXPECT_EQ(lane_count(30, 2, 10), 10);
  EXPECT_EQ(lane_count(1, 2, 0), 1);
  EXPECT_THROW(lane_count(0, 2, 10), InputError);
  EXPECT_THROW(lane_count(-2, 2, 10), InputError);
}

}  // namespace
}  // namespace cog::apps
