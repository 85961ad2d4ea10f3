// The life's file, its retention test, its rows; the one learner's table; a lesson's
// `until` counting only what it added.
#include "scenarios/life.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "scenarios/learner.hpp"
#include "scenarios/measure.hpp"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {
namespace {

const std::string kLessons =
    "name: \"t\" groups: \"arm\" groups: \"hand\" stimuli: \"tactile\" stimuli: \"visual\"\n"
    "lessons { scenario: \"movers.textproto\" }\n"
    "lessons { scenario: \"pointing.textproto\" test_from: \"test\" criteria { measurement: \"hit_rate\" op: \">=\" value: 0.95 } }\n"
    "lessons { scenario: \"toys.textproto\" fast: true test_from: \"test\" }\n";

TEST(Life, TheRetentionTestReplaysEachSkillsTestAndItsRegistryMeasurements) {
  const auto life = parse_life(kLessons, scenarios_dir());
  ASSERT_EQ(life.steps.size(), 3u);
  EXPECT_EQ(life.steps[1].skill, "pointing");
  const auto r = retention_scenario(life.life, life.steps, false);
  std::vector<std::string> phases, measurements;
  for (const auto& p : r.phases()) phases.push_back(p.name());
  for (const auto& m : r.measurements()) measurements.push_back(m.name());
  EXPECT_EQ(phases, (std::vector<std::string>{"pointing/test", "pointing/quiet", "toys/test"}));
  EXPECT_EQ(r.phases(0).duration_s(), 900);  // pointing full
  EXPECT_EQ(r.phases(2).duration_s(), 600);  // toys fast
  auto has = [&](const std::string& n) { return std::find(measurements.begin(), measurements.end(), n) != measurements.end(); };
  EXPECT_TRUE(has("movers/precision") && has("movers/elbow_r2") && has("pointing/hit_rate") && has("pointing/false_rate"));
  EXPECT_TRUE(has("toys/correct_rate") && has("toys/ball_outward"));
  EXPECT_FALSE(has("pointing/rewards") || has("toys/rewards"));  // nothing is rewarded in a test
  for (const auto& m : r.measurements())
    if (m.name() == "toys/correct_rate") EXPECT_EQ(m.pooled().of(0), "toys/ball_outward");
    else if (m.name() == "pointing/hit_rate") EXPECT_EQ(m.phase(), "pointing/test");
  EXPECT_EQ(r.groups_size(), 2);
  EXPECT_EQ(r.stimuli_size(), 2);
}

TEST(Life, RowsJudgeTheCriteriaOnTheirOwnSkill) {
  const auto life = parse_life(kLessons, scenarios_dir());
  const nlohmann::json m{{"pointing/hit_rate", 0.9}, {"pointing/false_rate", 0.0}, {"movers/thumb_r2", nullptr}};
  const auto row = skill_row(life.steps[1], m, "pointing/");
  EXPECT_FALSE(row["pass"].get<bool>());
  EXPECT_EQ(row["measurements"].size(), 2u);
  EXPECT_TRUE(skill_row(life.steps[1], {{"hit_rate", 1.0}}, "")["pass"].get<bool>());
  scenario::Criterion c;
  c.set_op("<");
  c.set_value(1);
  EXPECT_TRUE(criterion_met(c, 0.5));
  EXPECT_FALSE(criterion_met(c, nullptr));
}

TEST(Life, BadLivesAreRefusedWithAClearLine) {
  auto refused = [](const std::string& text, const std::string& says) {
    try {
      parse_life(text, scenarios_dir());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("name: \"x\"", "no lessons");
  refused("lessons { scenario: \"nope.textproto\" }", "nope.textproto");
  refused("lessons { scenario: \"pointing.textproto\" } lessons { scenario: \"pointing.textproto\" }", "two lessons");
  refused("lessons { scenario: \"pointing.textproto\" test_from: \"nap\" }", "test_from 'nap'");
  refused("lessons { scenario: \"pointing.textproto\" criteria { measurement: \"hit_rate\" op: \"~\" } }", "op must be");
  refused("lessons { scenario: \"pointing.textproto\" criteria { measurement: \"joy\" op: \">\" } }", "no measurement 'joy'");
  refused("stimuli: \"smell\" lessons { scenario: \"pointing.textproto\" }", "unknown stimulus");
  refused("lessons { bogus: 1 }", "not a Life");
}

TEST(Learner, OneTableFastAndCogVariants) {
  const auto full = learner_params(kKinematicBody, false), fast = learner_params(kKinematicBody, true);
  EXPECT_EQ(full.at("proto-mover-modeller.child.batch_s"), "200");
  EXPECT_EQ(fast.at("proto-mover-modeller.child.batch_s"), "30");
  EXPECT_EQ(full.count("proto-trigger-modeller.on.visual.lag_min_s"), 0u);
  EXPECT_EQ(learner_params(kCogBody, true).at("proto-trigger-modeller.on.visual.lag_min_s"), "0.5");
  for (const auto& s : learner_settings()) EXPECT_FALSE(s.why.empty()) << s.key;
  EXPECT_THROW(learner_params("wheel", false), InputError);
  // The shipped lessons set no learner settings.
  for (const char* name : {"movers", "pointing", "postures", "visual-triggers", "shaping", "pointing-ball", "toys"}) {
    const auto s = load_scenario(scenarios_dir() + "/" + name + ".textproto");
    for (const auto* m : {&s.params(), &s.fast_params(), &s.cog_params()})
      for (const auto& [k, v] : *m)
        EXPECT_EQ(k.rfind("body.", 0), 0u) << name << ": " << k;
  }
}

TEST(Lesson, UntilCountsWhatTheLessonAdded) {
  ModelRegistry before, now;
  before.actors["_PCA/a"] = {};
  now.actors["_PCA/a"] = {};
  EXPECT_TRUE(until_met("actors>=1", now));
  EXPECT_FALSE(until_met("actors>=1", now, before));
  now.actors["_PCA/b"] = {};
  EXPECT_TRUE(until_met("actors>=1", now, before));
  EXPECT_FALSE(until_met("actors>=2", now, before));
}

}  // namespace
}  // namespace cog::pamet
