// Measurements on a synthetic lesson log (no robot): what each kind computes by hand.
#include "scenarios/measure.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "scenarios/scenario_file.hpp"

namespace cog::pamet {
namespace {

// A shaping lesson's raise, elbow (joint 3): `old` is an actor a restored robot brought
// (born before the lesson, at 100 s), `shaped` one the lesson made at 1,000 s and refined.
struct ShapingLog {
  scenario::Scenario s = parse_scenario(
      "name: \"x\" phases { name: \"p\" duration_s: 900 } "
      "measurements { name: \"raise_rad\" goal_shift { group: \"arm\" joint: 3 } }",
      "shaping.textproto");
  std::shared_ptr<ModelRegistry> reg = std::make_shared<ModelRegistry>();
  ScenarioTrainer tr{1, reg};
  ShapingLog(bool restored) {
    if (restored) {
      tr.goals["_PCA/old"] = {"arm", {0.5, 0, 0, 0.3, 0, 0}, {0.5, 0, 0, 0.25, 0, 0}, 1500, 4};
      reg->events.push_back({100, "action-model", "_PCA/old", ""});
    }
    tr.goals["_PCA/shaped"] = {"arm", {0.5, 0, 0, 0.3, 0, 0}, {0.5, 0, 0, 0.55, 0, 0}, 1400, 6};
    reg->events.push_back({1000, "action-model", "_PCA/shaped", ""});
  }
  double raise(double lesson_start) {
    LessonLog log{s, tr, *reg, {{lesson_start, lesson_start + 900}}, "body:STATE.arm", "body:STATE.hand"};
    nlohmann::json extra;
    return measure(log, s.measurements(0), extra);
  }
};

TEST(Measure, GoalShiftCountsTheActorsTheLessonMade) {
  EXPECT_NEAR(ShapingLog(false).raise(900), 0.25, 1e-12);  // a new robot: its one shaped actor
  // A restored robot: the old actor (refined last, its elbow lowered) is not the shaped one.
  EXPECT_NEAR(ShapingLog(true).raise(900), 0.25, 1e-12);
  // A test that made no actor (a life's retention): all the group's actors, the oldest's
  // first goal to the newest-refined's last, as before.
  EXPECT_NEAR(ShapingLog(true).raise(2000), 0.25 - 0.3, 1e-12);
}

}  // namespace
}  // namespace cog::pamet
