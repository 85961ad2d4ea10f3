// The scenario runner: parsing and refusals, and the fast variants of chapter 7's
// experiments through the real modules with their criteria.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "common/check.hpp"
#include "scenarios/experiments.hpp"
#include "scenarios/life.hpp"
#include "scenarios/runner.hpp"

namespace cog::pamet {
namespace {

ExperimentContext fast_ctx() {
  ExperimentContext c;
  c.fast = true;
  c.seed = 1;
  const char* bin = std::getenv("COG_BINARY_DIR");
  c.out_dir = std::string(bin ? bin : std::filesystem::temp_directory_path().string()) + "/experiments-fast";
  return c;
}

nlohmann::json run_fast(const std::string& name, const std::string& body = "") {
  ExperimentRegistry reg;
  register_pamet_experiments(reg);
  auto ctx = fast_ctx();
  ctx.body = body;
  auto j = reg.get(name).run(ctx);
  std::cout << name << " (fast): " << j.dump() << "\n";
  return j;
}

TEST(Scenario, BadInputIsRefusedWithAClearLine) {
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 } bogus: 3"), InputError);
  try {
    parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { guide { posture { group: \"leg\" } } } }", "f.textproto");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.textproto: phase 'p': posture group must be arm or hand, got 'leg'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_scenario("name: \"x\""), InputError);  // no phases
  EXPECT_THROW(parse_scenario("name: \"x\" params { key: \"nobody.x\" value: \"1\" } phases { name: \"p\" duration_s: 1 }"),
               InputError);
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { present { object: \"cat\" when: ACTION_ONSET } } }"),
               InputError);
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 } measurements { name: \"m\" phase: \"q\" count { what: \"rewards\" } }"),
               InputError);
  EXPECT_THROW(load_scenario("/nonexistent/x.textproto"), InputError);
  // Touch cues name a tactile channel; bodies are cog or kinematic; the cog body's trainer guides only the arm.
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { present { object: \"tap:elbow\" when: ACTION_ONSET } } }"),
               InputError);
  EXPECT_NO_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { present { object: \"tap:finger_outer\" when: ACTION_ONSET } } }"));
  EXPECT_THROW(parse_scenario("name: \"x\" body: \"wooden\" phases { name: \"p\" duration_s: 1 }"), InputError);
  // A guide's stretch needs after_action and posture_end; a dwell is not negative.
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { guide { posture { group: \"arm\" "
                              "joints: [0, 0, 0, 0, 0, 0] } stretch_rad: 0.1 } } }"),
               InputError);
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { reward_at_posture { posture { "
                              "group: \"hand\" joints: [0, 0] } dwell_s: -1 } } }"),
               InputError);
  // only_after and ended_near qualify after_action; only_after names a toy; pooled pools follows measurements named before it.
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { guide { posture { group: \"arm\" "
                              "joints: [0, 0, 0, 0, 0, 0] } ended_near: true } } }"),
               InputError);
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { guide { posture { group: \"arm\" "
                              "joints: [0, 0, 0, 0, 0, 0] } after_action: true only_after: \"cat\" } } }"),
               InputError);
  const std::string follows = "measurements { name: \"f\" follows { posture { group: \"hand\" joints: [0, 0] } stimulus: \"tap\" } } ";
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 } measurements { name: \"m\" pooled { of: \"f\" } } " +
                              follows),
               InputError);
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 } " + follows +
                              "measurements { name: \"m\" pooled { } }"),
               InputError);
  EXPECT_NO_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 } " + follows +
                                 "measurements { name: \"m\" pooled { of: \"f\" } }"));
  {
    ScenarioOptions o;
    o.body = "cog";
    const auto s = parse_scenario(
        "name: \"x\" phases { name: \"p\" duration_s: 1 rules { guide { posture { group: \"hand\" joints: [0, 0] } } } }");
    EXPECT_THROW(run_scenario(s, o), InputError);
  }
  // A per-body posture has the group's size and Cog's reach; on Cog it replaces joints everywhere, elsewhere not.
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { reward_at_posture { posture { "
                              "group: \"hand\" joints: [0, 0] cog_joints: [0.5] } } } }"),
               InputError);
  EXPECT_THROW(parse_scenario("name: \"x\" phases { name: \"p\" duration_s: 1 rules { reward_at_posture { posture { "
                              "group: \"hand\" joints: [0, 0] cog_joints: [2, 0] } } } }"),
               InputError);
  {
    const auto s = parse_scenario(
        "name: \"x\" phases { name: \"p\" duration_s: 1 rules { reward_at_posture { posture { group: \"hand\" joints: "
        "[0.25, -0.25] cog_joints: [0.75, -0.05] } } } } measurements { name: \"m\" follows { posture { group: \"hand\" "
        "joints: [0.25, -0.25] cog_joints: [0.75, -0.05] } stimulus: \"tap\" } }");
    const auto cog = for_body(s, "cog"), kin = for_body(s, "kinematic");
    EXPECT_DOUBLE_EQ(cog.phases(0).rules(0).reward_at_posture().posture().joints(0), 0.75);
    EXPECT_DOUBLE_EQ(cog.measurements(0).follows().posture().joints(1), -0.05);
    EXPECT_DOUBLE_EQ(kin.phases(0).rules(0).reward_at_posture().posture().joints(0), 0.25);
    EXPECT_DOUBLE_EQ(kin.measurements(0).follows().posture().joints(1), -0.25);
  }
  // cog_params are <module>.<param> too, and reach only the cog body: the stand-in never
  // sees body.table_x (it would refuse it); on Cog a table 9 m off is refused.
  EXPECT_THROW(parse_scenario("name: \"x\" cog_params { key: \"table_x\" value: \"1\" } phases { name: \"p\" duration_s: 1 }"),
               InputError);
  {
    const auto s = parse_scenario(
        "name: \"x\" cog_params { key: \"body.table_x\" value: \"9\" } phases { name: \"p\" duration_s: 1 }");
    ScenarioOptions o;
    o.body = "kinematic";
    EXPECT_NO_THROW(run_scenario(s, o));
    o.body = "cog";
    EXPECT_THROW(run_scenario(s, o), InputError);
  }
  // Every shipped scenario parses (and every life: *.life.textproto).
  for (const auto& e : std::filesystem::directory_iterator(scenarios_dir())) {
    const auto name = e.path().filename().string();
    const bool life = name.size() > 15 && name.substr(name.size() - 15) == ".life.textproto";
    if (life) EXPECT_NO_THROW(load_life(e.path().string())) << e.path();
    else if (e.path().extension() == ".textproto") EXPECT_NO_THROW(load_scenario(e.path().string())) << e.path();
  }
}

TEST(Experiments, MoversFast) {
  const auto j = run_fast("movers");
  SCOPED_TRACE(j.dump(2));
  EXPECT_EQ(j["body"], "kinematic");
  EXPECT_GE(j["precision"].get<double>(), 0.9);
  EXPECT_GE(j["recall"].get<double>(), 0.9);
  EXPECT_GE(j["elbow_r2"].get<double>(), 0.8);
  EXPECT_LE(j["thumb_r2"].get<double>(), 0.1);
  EXPECT_FALSE(j.contains("spawn_errors"));
}

// The same on the simulated Cog: movers → motor/msprings → MuJoCo → potentiometers → the
// mover modellers (about 1,100 robot-s, ~70 s wall). Precision and recall are 15/15; the
// elbow's R² is 0.97 (0.74 before the modeller left out samples on an axis' stop, which
// the elbow's stop at 0 clipped in a sixth of the samples), the thumb's 0.02.
TEST(Experiments, MoversFastOnTheSimulatedCog) {
  const auto j = run_fast("movers", "cog");
  SCOPED_TRACE(j.dump(2));
  EXPECT_EQ(j["body"], "cog");
  EXPECT_GE(j["precision"].get<double>(), 0.9);
  EXPECT_GE(j["recall"].get<double>(), 0.9);
  EXPECT_GE(j["elbow_r2"].get<double>(), 0.8);
  EXPECT_LE(j["thumb_r2"].get<double>(), 0.1);
  EXPECT_FALSE(j.contains("spawn_errors"));
  ASSERT_TRUE(j.contains("sim_status"));
  EXPECT_EQ(j["sim_status"].get<std::string>().find("UNSTABLE"), std::string::npos);
}

}  // namespace
}  // namespace cog::pamet

namespace cog::pamet {
namespace {
// §7.2 as the thesis ran it: the hand's pointing from squeezes, a tap on the outer finger
// as its cue. The trigger claims the outer-finger sensor (channel 3) and not the inner
// pads the squeezes press (Fig. 7-10).
void expect_pointing(const nlohmann::json& j, const std::string& body) {
  EXPECT_EQ(j["body"], body);
  EXPECT_GE(j["hit_rate"].get<double>(), 0.95);
  EXPECT_GE(j["counts"]["hit_rate_n"].get<int>(), 15);
  EXPECT_LE(j["false_rate"].get<double>(), 0.05);
  EXPECT_GE(j["counts"]["false_rate_windows"].get<int>(), 20);
  EXPECT_GT(j["rewards"].get<double>(), 0);
  ASSERT_FALSE(j["triggers"].empty());
  for (const auto& t : j["triggers"]) {
    const auto axes = t["axes"].get<std::vector<int>>();
    EXPECT_NE(std::find(axes.begin(), axes.end(), 3), axes.end()) << t.dump();
    EXPECT_EQ(std::find(axes.begin(), axes.end(), 0), axes.end()) << t.dump();
    EXPECT_EQ(std::find(axes.begin(), axes.end(), 2), axes.end()) << t.dump();
  }
  EXPECT_FALSE(j.contains("spawn_errors"));
}

TEST(Experiments, PointingFast) {
  const auto j = run_fast("pointing");
  SCOPED_TRACE(j.dump(2));
  expect_pointing(j, "kinematic");
}

// The same on the simulated Cog (about 1,150 robot-s, ~50 s wall): the trainer's finger
// presses the FSR pads, the posture is the file's cog_joints, and the one pointing actor's
// goal lies near it.
TEST(Experiments, PointingFastOnTheSimulatedCog) {
  const auto j = run_fast("pointing", "cog");
  SCOPED_TRACE(j.dump(2));
  expect_pointing(j, "cog");
  int near = 0;
  for (const auto& a : j["actors"]) {
    const auto g = a["goal"].get<std::vector<double>>();
    near += g.size() == 2 && std::fabs(g[0] - 0.75) < 0.15 && std::fabs(g[1] + 0.05) < 0.15;
  }
  EXPECT_GE(near, 1) << "an actor's goal near the cog posture (0.75, -0.05)";
  ASSERT_TRUE(j.contains("sim_status"));
  EXPECT_EQ(j["sim_status"].get<std::string>().find("UNSTABLE"), std::string::npos);
}
}  // namespace
}  // namespace cog::pamet

namespace cog::pamet {
namespace {
TEST(Experiments, VisualTriggersFast) {
  const auto j = run_fast("visual-triggers");
  SCOPED_TRACE(j.dump(2));
  EXPECT_GE(j["correct_rate"].get<double>(), 0.9);
  EXPECT_LE(j["wrong_rate"].get<double>(), 0.05);
  EXPECT_GT(j["counts"]["correct_rate_n"].get<int>(), 5);
}
TEST(Experiments, ToysFast) {
  // Two postures, two triggers: the ball brings outward, the tube forward, and not the other.
  const auto j = run_fast("toys");
  SCOPED_TRACE(j.dump(2));
  EXPECT_GE(j["correct_rate"].get<double>(), 0.9);
  EXPECT_LE(j["wrong_rate"].get<double>(), 0.05);
  EXPECT_EQ(j["learned"]["triggers"].get<int>(), 2);
  const auto& c = j["counts"];
  EXPECT_GT(c["ball_outward_n"].get<int>(), 5);
  EXPECT_GT(c["tube_forward_n"].get<int>(), 5);
  EXPECT_EQ(c["correct_rate_n"].get<double>(), c["ball_outward_n"].get<double>() + c["tube_forward_n"].get<double>());
  EXPECT_DOUBLE_EQ(j["correct_rate"].get<double>(),
                   (c["ball_outward_hits"].get<double>() + c["tube_forward_hits"].get<double>()) /
                       c["correct_rate_n"].get<double>());
}
TEST(Experiments, PosturesFast) {
  const auto j = run_fast("postures");
  SCOPED_TRACE(j.dump(2));
  EXPECT_GE(j["actors_near_forward"].get<double>(), 1);
  EXPECT_GE(j["actors_near_up"].get<double>(), 1);
}
// The same on the simulated Cog (about 770 robot-s, 1-3 min wall): the trainer's hand
// and forearm grips guide the arm, its two-finger squeezes are the only touches (the
// table stands out of the leaning arm's reach), and both postures become actors.
TEST(Experiments, PosturesFastOnTheSimulatedCog) {
  const auto j = run_fast("postures", "cog");
  SCOPED_TRACE(j.dump(2));
  EXPECT_EQ(j["body"].get<std::string>(), "cog");
  EXPECT_GE(j["actors_near_forward"].get<double>(), 1);
  EXPECT_GE(j["actors_near_up"].get<double>(), 1);
  ASSERT_TRUE(j.contains("sim_status"));
  EXPECT_EQ(j["sim_status"].get<std::string>().find("UNSTABLE"), std::string::npos);
}
// Fig. 7-20: the forward posture ends higher (the one model refined, not replaced), and
// the green tube still brings the arm to it; without the tube the arm rarely goes there.
TEST(Experiments, ShapingFast) {
  const auto j = run_fast("shaping");
  SCOPED_TRACE(j.dump(2));
  EXPECT_GT(j["raise_rad"].get<double>(), 0.1);
  EXPECT_GE(j["triggered"].get<double>(), 0.8);
  EXPECT_GE(j["counts"]["triggered_n"].get<int>(), 10);
  EXPECT_LE(j["triggered_baseline"].get<double>(), 0.2);
  EXPECT_GE(j["counts"]["triggered_baseline_windows"].get<int>(), 10);
  int merged = 0;
  for (const auto& a : j["actors"]) merged += a["merges"].get<int>();
  EXPECT_GE(merged, 2) << "the forward model was not refined";
  EXPECT_FALSE(j.contains("spawn_errors"));
}
}  // namespace
}  // namespace cog::pamet

#include "persistence/checkpoint_store.hpp"

namespace cog::pamet {
namespace {
// A short hand-only run: the report and a --db checkpoint are written, the run is
// deterministic per seed.
TEST(Scenario, ReportAndCheckpointAndDeterminism) {
  const auto s = parse_scenario(R"(
    name: "tiny" groups: "hand"
    params { key: "movers.base_rate" value: "0.5" }
    params { key: "proto-mover-modeller.child.batch_s" value: "15" }
    phases { name: "explore" duration_s: 80 until: "mover_models>=2" }
    phases { name: "touch" duration_s: 10 rules { periodic_touch { touch { kind: "tap" channel: 3 } period_s: 2 } } }
    measurements { name: "models" count { what: "mover_models" } }
    measurements { name: "taps" phase: "touch" count { what: "rewards" } }
  )");
  const auto dir = std::filesystem::temp_directory_path() / ("cog-scenario-test-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  ScenarioOptions o;
  o.seed = 3;
  o.report_html = (dir / "tiny.html").string();
  o.db = (dir / "db").string();
  std::filesystem::create_directories(dir);
  const auto r = run_scenario(s, o);
  EXPECT_EQ(r["measurements"]["models"].get<double>(), 2.0) << r.dump(1);
  EXPECT_EQ(r["measurements"]["taps"].get<double>(), 0.0);  // taps are not rewards
  EXPECT_TRUE(std::filesystem::exists(dir / "tiny.html"));
  EXPECT_TRUE(std::filesystem::exists(dir / "tiny_figures" / "joints.svg"));
  ASSERT_TRUE(r.contains("db")) << r.dump(1);
  EXPECT_FALSE(persistence::CheckpointStore::open(o.db).list().empty()) << r["db"].dump();
  ScenarioOptions o2;
  o2.seed = 3;
  const auto r2 = run_scenario(s, o2);
  EXPECT_EQ(r2["trainer_events"], r["trainer_events"]);
  EXPECT_EQ(r2["robot_time_s"], r["robot_time_s"]);
  std::filesystem::remove_all(dir);
}
}  // namespace
}  // namespace cog::pamet
