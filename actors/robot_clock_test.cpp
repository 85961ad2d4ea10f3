#include "actors/robot_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::actors {
namespace {

TEST(RobotClock, RunsAtItsScale) {
  RobotClock c(4.0);
  EXPECT_DOUBLE_EQ(c.robot_time(0.0), 0.0);
  EXPECT_DOUBLE_EQ(c.robot_time(2.5), 10.0);
  EXPECT_DOUBLE_EQ(c.clock_seconds(10.0), 2.5);
  EXPECT_FALSE(c.paused());
}

TEST(RobotClock, ANewScaleKeepsRobotTimeContinuous) {
  RobotClock c(2.0);
  c.set_scale(10.0, 3.0);                      // robot time 6 s at clock 3 s
  EXPECT_DOUBLE_EQ(c.robot_time(3.0), 6.0);
  EXPECT_DOUBLE_EQ(c.robot_time(4.0), 16.0);  // then 10 robot s per clock s
  EXPECT_DOUBLE_EQ(c.scale(), 10.0);
  EXPECT_DOUBLE_EQ(c.clock_seconds(1.0), 0.1);
}

TEST(RobotClock, PausedRobotTimeStandsStillAndRunsOnFromThere) {
  RobotClock c(2.0);
  c.pause(5.0);  // robot 10 s
  EXPECT_TRUE(c.paused());
  EXPECT_DOUBLE_EQ(c.robot_time(5.0), 10.0);
  EXPECT_DOUBLE_EQ(c.robot_time(100.0), 10.0);
  c.pause(50.0);  // again: nothing changes
  EXPECT_DOUBLE_EQ(c.robot_time(100.0), 10.0);
  c.set_scale(3.0, 60.0);  // a new scale while paused: still paused
  EXPECT_DOUBLE_EQ(c.robot_time(70.0), 10.0);
  c.run(100.0);
  EXPECT_FALSE(c.paused());
  EXPECT_DOUBLE_EQ(c.robot_time(101.0), 13.0);
  c.run(101.0);  // running already: nothing changes
  EXPECT_DOUBLE_EQ(c.robot_time(102.0), 16.0);
}

TEST(RobotClock, ContinuesFromARestoredTimeNeverBackwards) {
  RobotClock c(1.0);
  c.continue_from(100.0, 10.0);
  EXPECT_DOUBLE_EQ(c.robot_time(10.0), 100.0);
  EXPECT_DOUBLE_EQ(c.robot_time(12.0), 102.0);
  c.continue_from(50.0, 12.0);  // behind: nothing changes
  EXPECT_DOUBLE_EQ(c.robot_time(12.0), 102.0);
  c.pause(12.0);
  c.continue_from(200.0, 13.0);  // paused: it stands at the restored time
  EXPECT_DOUBLE_EQ(c.robot_time(20.0), 200.0);
}

TEST(RobotClock, ABadScaleIsRefusedAndChangesNothing) {
  RobotClock c(2.0);
  for (double k : {0.0, -1.0, kMaxTimeScale + 1, std::nan(""), HUGE_VAL}) {
    try {
      c.set_scale(k, 1.0);
      ADD_FAILURE() << k << " was taken";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("the time scale must be in (0, 100]"), std::string::npos) << e.what();
    }
  }
  EXPECT_DOUBLE_EQ(c.scale(), 2.0);
  EXPECT_DOUBLE_EQ(c.robot_time(3.0), 6.0);
}

TEST(RobotClock, DescribesItself) {
  RobotClock c(8.0);
  EXPECT_EQ(describe_clock(c, 1.5), "robot time 12 s, time scale x8, running");
  c.pause(2.0);
  EXPECT_EQ(describe_clock(c, 3.0), "robot time 16 s, time scale x8, paused");
}

}  // namespace
}  // namespace cog::actors
