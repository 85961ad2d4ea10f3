// The schema's reach (issue 14): toys held at places in reach (random or fixed, a place
// out of reach refused), every toy of the room showable, the Reach measurement scored
// from the distances the trainer logged, counts and untils of transformers, and the
// robot plan's proto-transform-modeller on a robot with eyes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "common/check.hpp"
#include "pamet/serialize.hpp"
#include "pamet/transform_fixtures.hpp"
#include "scenarios/lesson.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/measure.hpp"
#include "scenarios/report.hpp"
#include "scenarios/robot_plan.hpp"
#include "scenarios/scenario_file.hpp"
#include "scenarios/trainer.hpp"

namespace cog::pamet {
namespace {

std::string one_phase(const std::string& rule, const std::string& measurements = "") {
  return "name: \"x\" phases { name: \"p\" duration_s: 15 rules { " + rule + " } } " + measurements;
}

std::string refusal(const std::string& text) {
  try {
    parse_scenario(text, "f.textproto");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReachSchema, ToysAreHeldInReachAndAPlaceOutOfReachIsRefused) {
  EXPECT_NO_THROW(parse_scenario(one_phase("present { object: \"red_ball\" period_s: 5 place { in_reach: true } }")));
  // 0.4 m ahead, a little right and down: 0.49 m from the right shoulder.
  EXPECT_NO_THROW(parse_scenario(
      one_phase("present { object: \"red_ball\" period_s: 5 place { pan: -0.3 tilt: -0.3 distance_m: 0.4 } }")));
  const auto far = refusal(one_phase("present { object: \"red_ball\" period_s: 5 place { distance_m: 1.5 } }"));
  EXPECT_NE(far.find("f.textproto: phase 'p': place (pan 0, tilt 0, 1.5 m) is out of the right arm's reach"),
            std::string::npos)
      << far;
  EXPECT_EQ(std::count(far.begin(), far.end(), '\n'), 0) << "one line";
  // Up and to the left: 0.5 m from the head but 0.82 m from the right shoulder.
  EXPECT_NE(refusal(one_phase("present { object: \"red_ball\" period_s: 5 place { pan: 1.2 tilt: 0.6 distance_m: 0.5 } }"))
                .find("out of the right arm's reach"),
            std::string::npos);
  EXPECT_NE(refusal(one_phase("present { object: \"red_ball\" period_s: 5 place { distance_m: 0.01 } }")).find("distance_m"),
            std::string::npos);
  EXPECT_NE(refusal(one_phase("present { object: \"red_ball\" period_s: 5 place { pan: nan distance_m: 0.3 } }")).find("pan"),
            std::string::npos);
  const auto cat = refusal(one_phase("present { object: \"cat\" period_s: 5 place { in_reach: true } }"));
  EXPECT_NE(cat.find("unknown object 'cat' (red_ball, green_tube, yellow_block, purple_cube"), std::string::npos) << cat;
  EXPECT_NE(refusal(one_phase("present { object: \"tap:finger_outer\" period_s: 5 place { in_reach: true } }"))
                .find("a touch cue has no place"),
            std::string::npos);
}

TEST(ReachSchema, EveryToyOfTheRoomCanBeShown) {
  std::vector<std::vector<double>> seen;
  for (const char* toy : {"red_ball", "green_tube", "yellow_block", "purple_cube"}) {
    EXPECT_NO_THROW(parse_scenario(one_phase(std::string("present { object: \"") + toy + "\" period_s: 5 }"))) << toy;
    const auto f = object_features(toy);
    ASSERT_EQ(f.size(), 4u);
    EXPECT_TRUE(std::find(seen.begin(), seen.end(), f) == seen.end()) << toy << " looks like another toy";
    seen.push_back(f);
  }
  EXPECT_THROW(object_features("blue_whale"), InputError);
}

TEST(ReachSchema, ReachMeasurementsAndTransformerCounts) {
  const std::string show = "present { object: \"red_ball\" period_s: 5 place { in_reach: true } }";
  EXPECT_NO_THROW(parse_scenario(one_phase(show, "measurements { name: \"r\" phase: \"p\" reach { object: \"red_ball\" } } "
                                                 "measurements { name: \"t\" count { what: \"transformers\" } }")));
  EXPECT_NE(refusal(one_phase(show, "measurements { name: \"r\" reach { object: \"none\" } }")).find("reach needs a toy"),
            std::string::npos);
  EXPECT_NE(refusal(one_phase(show, "measurements { name: \"r\" reach { } }")).find("reach needs a toy"), std::string::npos);
  EXPECT_NE(refusal(one_phase(show, "measurements { name: \"r\" reach { object: \"cat\" } }")).find("unknown object"),
            std::string::npos);
  EXPECT_NE(refusal(one_phase(show, "measurements { name: \"r\" reach { object: \"red_ball\" within_m: -1 } }"))
                .find("within_m"),
            std::string::npos);
  ModelRegistry before, now;
  EXPECT_FALSE(until_met("transformers>=1", now, before));
  now.transformers["_XFM/0x1"] = {};
  EXPECT_TRUE(until_met("transformers>=1", now, before));
  EXPECT_FALSE(until_met("transformers>=1", now, now)) << "a restored robot's transformer does not count";
}

// Shows take a 0.4 s carry; the hand closes on showings 1 and 2 at 0.1 m/s from 0.3 m
// (within 5 cm after 2.5 s, ending at the 2 cm floor) and stays 0.2 m off on showing 3.
struct ReachingEffector : TrainerEffector {
  double now = 0, from = 0;
  int shows = 0;
  bool touch(const std::vector<std::size_t>&, double, double, double) override { return true; }
  double present(const std::string&, double f, double, double n) override { return from = std::max(f, n) + 0.4; }
  double present_at(const std::string& o, const scenario::Place&, double f, double d, double n) override {
    ++shows;
    return present(o, f, d, n);
  }
  bool guide(const std::vector<double>&, double, double, double) override { return true; }
  double hand_distance(const std::string&) override {
    return shows >= 3 ? 0.2 : std::max(0.02, 0.3 - 0.1 * (now - from));
  }
};

nlohmann::json play(const scenario::Scenario& s, std::shared_ptr<ReachingEffector> e, double& value) {
  auto reg = std::make_shared<ModelRegistry>();
  ScenarioTrainer tr(1, reg);
  if (e) tr.set_effector(e);
  tr.begin_phase(0, s.phases(0), 0.0, 15.0);
  for (double t = 0; t < 15.0; t += 0.02) {
    if (e) e->now = t;
    tr.step({t, std::vector<double>(6, 0.0), std::vector<double>(2, 0.0)});
  }
  LessonLog log{s, tr, *reg, {{0.0, 15.0}}, "body:STATE.arm", "body:STATE.hand"};
  nlohmann::json extra;
  value = measure(log, s.measurements(0), extra);
  return extra;
}

TEST(ReachSchema, ReachIsScoredFromTheHandsDistanceToTheToy) {
  const auto s = parse_scenario(one_phase(
      "present { object: \"red_ball\" period_s: 5 offset_s: 0.5 duration_s: 3 place { in_reach: true } }",
      "measurements { name: \"reach\" phase: \"p\" reach { object: \"red_ball\" within_m: 0.05 } }"));
  auto e = std::make_shared<ReachingEffector>();
  double v = 0;
  const auto extra = play(s, e, v);
  EXPECT_EQ(e->shows, 3);
  EXPECT_EQ(extra["reach_n"], 3);
  EXPECT_NEAR(v, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(extra["reach_time_s"].get<double>(), 2.5, 0.15);  // sampled at 10 Hz
  EXPECT_NEAR(extra["reach_median_miss_cm"].get<double>(), 2.0, 1e-9);
  ASSERT_EQ(extra["reach_miss_cm"].size(), 3u);
  EXPECT_NEAR(extra["reach_miss_cm"][2].get<double>(), 20.0, 1e-9);
  // The stand-in's senses have no place and no hand in the room: no value.
  EXPECT_TRUE(std::isnan((play(s, nullptr, v), v)));
  // Shown without a place, a toy is not a reach.
  const auto plain = parse_scenario(one_phase("present { object: \"red_ball\" period_s: 5 offset_s: 0.5 duration_s: 3 }",
                                              "measurements { name: \"reach\" reach { object: \"red_ball\" } }"));
  EXPECT_TRUE(std::isnan((play(plain, std::make_shared<ReachingEffector>(), v), v)));
}

// A lesson's result and its HTML report list the transformers: pair, fit, controller,
// and the modellers that have none.
TEST(ReachSchema, TransformersAreInTheLessonsResultAndReport) {
  auto em = std::make_shared<TransformEmState>();
  em->f = make_kinematic_approx([] {
    KinematicParams p;
    p.axes = {{0, 0, 1}};
    p.output = KinematicOutput::kGazeDistance;
    return p;
  }());
  em->share = 0.45;
  em->noise_var = {0.0004, 0.0009, 0.0016};
  em->gain = 0.9;
  ModelRegistry reg;
  reg.transformers["_XFM/0x1"] = {em, 2, "motor/msprings:STATE.arm", "eye/vision:STATE.tracker", "_CTRL/0x3", 300};
  reg.transform_diag["_XFMMod/0x2"] = {"motor/msprings:STATE.arm", "eye/vision:STATE.tracker", "_XFM/0x1", 4, true, false,
                                       0.7, 0.45};
  reg.transform_diag["_XFMMod/0x9"] = {"motor/msprings:STATE.hand", "eye/vision:STATE.tracker", "", 10, false, true, -0.1, 0.9};
  const auto j = transformers_json(reg);
  ASSERT_EQ(j.size(), 2u) << j.dump();
  EXPECT_EQ(j[0]["name"], "_XFM/0x1");
  EXPECT_EQ(j[0]["approximator"], "kinematic");
  EXPECT_NEAR(j[0]["noise_sd"][2].get<double>(), 0.04, 1e-12);
  EXPECT_DOUBLE_EQ(j[0]["held_out_gain_nats"].get<double>(), 0.7);
  EXPECT_EQ(j[0]["controller"], "_CTRL/0x3");
  EXPECT_EQ(j[1]["modeller"], "_XFMMod/0x9");
  EXPECT_TRUE(j[1]["gave_up"].get<bool>());
  nlohmann::json result{{"seed", 1}, {"fast", true}, {"body", "cog"}, {"robot_time_s", 10.0},
                        {"measurements", {{"reach_success", 0.95}}}, {"samples", nlohmann::json::array()},
                        {"phases", nlohmann::json::array()}, {"events", nlohmann::json::array()}, {"transformers", j}};
  const char* bin = std::getenv("COG_BINARY_DIR");
  const std::string path = std::string(bin ? bin : "/tmp") + "/reach_schema_report.html";
  write_report(parse_scenario(one_phase("present { object: \"red_ball\" period_s: 5 }")), reg, result, path);
  std::ifstream f(path);
  const std::string html((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<h2>transformers</h2>"), std::string::npos);
  EXPECT_NE(html.find("eye/vision:STATE.tracker from motor/msprings:STATE.arm"), std::string::npos);
  EXPECT_NE(html.find("_XFMMod/0x9 (gave up)"), std::string::npos);
}

// reach_where_looking: through the phase the trainer connects each transformer's y (what
// the eyes report) to its STATE.goal, and takes the connection away when the phase ends.
TEST(ReachSchema, TheTrainerWiresWhereTheEyesLookToEachTransformersGoal) {
  actors::RuntimeOptions o;
  o.deterministic = true;
  o.seed = 1;
  actors::Runtime rt(o, scenario_kinds());
  ASSERT_TRUE(rt.spawn("signal", "eyes", {{"dim", "2"}, {"shape", "constant"}}).ok());
  TransformEmState em;
  em.f = fixtures::cog_arm(KinematicOutput::kPixels);
  em.share = 0.5;
  em.noise_var = {1, 1};
  em.box_lo = {0, 0};
  em.box_hi = {128, 128};
  ASSERT_TRUE(rt.spawn("pamet/transformer", "_XFM/0xtest",
                       {{"model", to_hex(to_bytes(em))}, {"x", "arm:STATE.out"}, {"y", "eyes:STATE.out"}})
                  .ok());
  const std::string lesson =
      "name: \"look\" body: \"kinematic\" phases { name: \"reach\" duration_s: 3 reach_where_looking: true } "
      "phases { name: \"after\" duration_s: 3 }";
  ASSERT_TRUE(rt.spawn("trainer", "trainer", {{"lesson", lesson}, {"body", "kinematic"}, {"arm", "arm:STATE.out"},
                                              {"hand", "hand:STATE.out"}})
                  .ok());
  auto wired = [&] {
    const auto ls = rt.ls();
    for (const auto& m : ls.modules())
      if (m.spec().name() == "eyes")
        for (const auto& c : m.connections())
          if (c.dst_module() == "_XFM/0xtest" && c.dst_port() == "STATE.goal") return true;
    return false;
  };
  EXPECT_FALSE(wired());
  rt.advance(2.0, 0.02);
  EXPECT_TRUE(wired()) << "in the reach phase";
  rt.advance(2.5, 0.02);
  EXPECT_FALSE(wired()) << "after it";
}

TEST(ReachSchema, EveryRobotWithEyesHasTheProtoTransformModeller) {
  auto find = [](const RobotPlan& r) -> const msg::ModuleSpec* {
    for (const auto& m : r.plan.modules)
      if (m.kind() == "pamet/proto-transform-modeller") return &m;
    return nullptr;
  };
  RobotConfig c;
  c.vision = true;
  const auto with = plan_robot(c);
  const auto* m = find(with);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->params().at("xs"), with.ports.arm);
  EXPECT_EQ(m->params().at("ys"), "eye/vision:STATE.tracker");
  EXPECT_EQ(m->params().at("child.output"), "gaze_distance");
  bool aged = false;
  for (const auto& k : with.plan.connections)
    aged = aged || (k.src_module() == "age" && k.dst_module() == "proto-transform-modeller");
  EXPECT_TRUE(aged);
  // A lesson may weigh what the eyes attend to (body.w_vividness, body.w_motion); bad weights are refused.
  c.params["body.w_motion"] = "4";
  for (const auto& mod : plan_robot(c).plan.modules)
    if (mod.name() == "eye/vision") {
      EXPECT_EQ(std::stod(mod.params().at("w_motion")), 4.0);
      EXPECT_EQ(std::stod(mod.params().at("w_vividness")), 2.0);
    }
  c.params["body.w_motion"] = "-1";
  EXPECT_THROW(plan_robot(c), InputError);
  c.params.erase("body.w_motion");
  c.vision = false;
  EXPECT_EQ(find(plan_robot(c)), nullptr) << "no eyes, no y to relate the arm to";
  c.body = kKinematicBody;
  EXPECT_EQ(find(plan_robot(c)), nullptr);
}

}  // namespace
}  // namespace cog::pamet
