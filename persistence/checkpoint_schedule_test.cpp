#include "persistence/checkpoint_schedule.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "common/check.hpp"

namespace cog::persistence {
namespace {

TEST(Schedule, DueAfterOnePeriodOfRobotMinutes) {
  CheckpointScheduleParams p{5.0};  // every 5 robot minutes = 300 s
  CheckpointScheduleState s{100.0};
  EXPECT_FALSE(checkpoint_due(p, s, 100.0));
  EXPECT_FALSE(checkpoint_due(p, s, 399.5));
  EXPECT_TRUE(checkpoint_due(p, s, 400.0));
  EXPECT_DOUBLE_EQ(seconds_until_due(p, s, 250.0), 150.0);
  EXPECT_DOUBLE_EQ(seconds_until_due(p, s, 900.0), 0.0);
  note_checkpoint(s, 410.0);
  EXPECT_DOUBLE_EQ(s.last_robot_time_s, 410.0);
  EXPECT_FALSE(checkpoint_due(p, s, 709.0));
  EXPECT_TRUE(checkpoint_due(p, s, 710.0));
}

TEST(Schedule, LongGapGivesOneCheckpointThenAFullPeriod) {
  CheckpointScheduleParams p{1.0};
  CheckpointScheduleState s{0.0};
  EXPECT_TRUE(checkpoint_due(p, s, 1000.0));
  note_checkpoint(s, 1000.0);
  EXPECT_FALSE(checkpoint_due(p, s, 1059.0));
  EXPECT_TRUE(checkpoint_due(p, s, 1060.0));
}

TEST(Schedule, RefusesBadInputAndChangesNothing) {
  CheckpointScheduleState s{50.0};
  EXPECT_THROW(checkpoint_due({0.0}, s, 60.0), InputError);
  EXPECT_THROW(checkpoint_due({-1.0}, s, 60.0), InputError);
  EXPECT_THROW(checkpoint_due({std::numeric_limits<double>::infinity()}, s, 60.0), InputError);
  EXPECT_THROW(checkpoint_due({1.0}, s, 49.0), InputError);  // time went backwards
  EXPECT_THROW(checkpoint_due({1.0}, s, std::numeric_limits<double>::quiet_NaN()), InputError);
  EXPECT_THROW(note_checkpoint(s, 10.0), InputError);
  EXPECT_THROW(seconds_until_due({1.0}, s, 10.0), InputError);
  EXPECT_DOUBLE_EQ(s.last_robot_time_s, 50.0);
}

}  // namespace
}  // namespace cog::persistence
