// The scenario trainer against a scripted effector, without a body: a guide rule with
// after_action and only_after rewards an action only when its cue was shown with it; with
// ended_near only an action that ended at the posture (and a WITH_REWARD toy comes along).
#include "scenarios/trainer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <google/protobuf/text_format.h>

namespace cog::pamet {
namespace {

// Takes every guide and touch; refuses presentations while `refuse_shows` is set.
struct ScriptedEffector : TrainerEffector {
  bool refuse_shows = false;
  int guides = 0, shows = 0;
  bool touch(const std::vector<std::size_t>&, double, double, double) override { return true; }
  double present(const std::string&, double from, double, double now) override {
    if (refuse_shows) return std::nan("");
    ++shows;
    return std::max(from, now) + 0.4;  // in view after a 0.4 s carry, as on Cog
  }
  bool guide(const std::vector<double>&, double, double, double) override { return ++guides, true; }
};

scenario::Phase cue_phase() {
  scenario::Phase p;
  const bool ok = google::protobuf::TextFormat::ParseFromString(R"pb(
    name: "cue" duration_s: 100
    rules { present { object: "red_ball" when: ACTION_ONSET delay_s: 0.2 duration_s: 2 } }
    rules { guide { posture { group: "arm" joints: [0.5, 0, 0, 0.7, 0, 0] } after_action: true move_s: 0.5
                    hold_s: 1 only_after: "red_ball" cue_window_s: 6 } })pb", &p);
  EXPECT_TRUE(ok);
  return p;
}

int count(const ScenarioTrainer& tr, const std::string& kind) {
  int n = 0;
  for (const auto& e : tr.events) n += e.kind == kind;
  return n;
}

// One action from t0 to t0 + 3 s that leaves the arm at `arm`, then 5 s of quiet,
// stepping the trainer at 50 Hz.
void act_once(ScenarioTrainer& tr, ModelRegistry& reg, double t0, std::vector<double> arm = std::vector<double>(6, 0.0)) {
  for (double t = t0; t < t0 + 8; t += 0.02) {
    reg.actors["_PCA/0x1"].active = t < t0 + 3;
    tr.step({t, arm, std::vector<double>(2, 0.0)});
  }
}

TEST(ScenarioTrainer, RewardsOnlyTheActionsItCued) {
  auto reg = std::make_shared<ModelRegistry>();
  reg->actors["_PCA/0x1"] = {};
  ScenarioTrainer tr(1, reg);
  auto fx = std::make_shared<ScriptedEffector>();
  tr.set_effector(fx);
  tr.begin_phase(0, cue_phase(), 0.0, 100.0);
  fx->refuse_shows = true;  // the hands are busy with another toy: this action goes uncued
  act_once(tr, *reg, 1.0);
  EXPECT_EQ(fx->shows, 0);
  EXPECT_EQ(fx->guides, 0);
  EXPECT_EQ(count(tr, "reward"), 0);
  fx->refuse_shows = false;  // the ball is shown at the next onset: that action is rewarded
  act_once(tr, *reg, 10.0);
  EXPECT_EQ(fx->shows, 1);
  EXPECT_EQ(count(tr, "present:red_ball"), 1);
  EXPECT_EQ(fx->guides, 1);
  EXPECT_EQ(count(tr, "guide"), 1);
  EXPECT_EQ(count(tr, "reward"), 1);
}

TEST(ScenarioTrainer, EndedNearRewardsOnlyTheActionItTeaches) {
  scenario::Phase p;
  ASSERT_TRUE(google::protobuf::TextFormat::ParseFromString(R"pb(
    name: "ball" duration_s: 100
    rules { guide { posture { group: "arm" joints: [-0.4, 0.5, 0, 0.3, 0, 0] axes: [0, 1, 3] } after_action: true
                    ended_near: true move_s: 0.5 hold_s: 1 } }
    rules { present { object: "red_ball" when: WITH_REWARD duration_s: 2 } })pb", &p));
  auto reg = std::make_shared<ModelRegistry>();
  reg->actors["_PCA/0x1"] = {};
  ScenarioTrainer tr(1, reg);
  auto fx = std::make_shared<ScriptedEffector>();
  tr.set_effector(fx);
  tr.begin_phase(0, p, 0.0, 100.0);
  act_once(tr, *reg, 1.0, {0.5, 0, 0, 0.7, 0, 0});  // ended forward: not the posture taught
  EXPECT_EQ(fx->guides, 0);
  EXPECT_EQ(count(tr, "reward"), 0);
  EXPECT_EQ(fx->shows, 0);
  act_once(tr, *reg, 10.0, {-0.4, 0.5, 0.2, 0.3, 0, 0});  // ended outward (axis 2 is not the posture's)
  EXPECT_EQ(fx->guides, 1);
  EXPECT_EQ(count(tr, "reward"), 1);
  EXPECT_EQ(fx->shows, 1);  // the ball comes with the squeeze
  EXPECT_EQ(count(tr, "present:red_ball"), 1);
}

}  // namespace
}  // namespace cog::pamet
