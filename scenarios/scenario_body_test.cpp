// The scenario's bodies: the simulated Cog booted for a scenario, the trainer's hands in
// the room (SimEffector: touch through the FSR pads and perception's touch module, guiding
// by a grab of the arm, toys carried into view), and refusals.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "devices/trainer.hpp"

#include "common/check.hpp"
#include "meso/modules/testing_kinds.hpp"
#include "messages/payloads.pb.h"
#include "scenarios/runner.hpp"
#include "scenarios/robot_plan.hpp"
#include "pamet/reward.hpp"

namespace cog::pamet {
namespace {

const actors::KindRegistry& kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r = scenario_kinds();
    meso::testing::register_testing_kinds(r);
    return r;
  }();
  return reg;
}

actors::RuntimeOptions det() {
  actors::RuntimeOptions o;
  o.deterministic = true;
  o.seed = 3;
  return o;
}

void ok(const msg::ControlReply& r) { ASSERT_TRUE(r.ok()) << r.error(); }

std::vector<double> values(const actors::Payload* p) {
  const auto* v = p ? p->as<msg::Vector>() : nullptr;
  return v ? std::vector<double>(v->v().begin(), v->v().end()) : std::vector<double>{};
}

// A cog body with sinks on its tactile and arm outports.
struct Rig {
  actors::Runtime rt{det(), kinds()};
  std::shared_ptr<meso::testing::Sink> tactile = std::make_shared<meso::testing::Sink>();
  std::shared_ptr<meso::testing::Sink> arm = std::make_shared<meso::testing::Sink>();
  BootedBody body;
  Rig() {
    body = boot_scenario_body(rt, kCogBody, false, {});
    rt.services().put("tactile", tactile);
    rt.services().put("arm", arm);
    ok(rt.spawn("test/sink", "tactile", {{"channel", "tactile"}, {"dim", "6"}}));
    ok(rt.spawn("test/sink", "arm", {{"channel", "arm"}, {"dim", "6"}}));
    ok(rt.connect(body.ports.tactile, "tactile:IN"));
    ok(rt.connect(body.ports.arm, "arm:IN"));
    rt.advance(1.0);
  }
  // Largest value of tactile channel c since robot time t0.
  double peak(std::size_t c, double t0) const {
    double m = 0;
    for (const auto& [t, p] : tactile->got)
      if (t >= t0) {
        const auto v = values(&p);
        if (c < v.size()) m = std::max(m, v[c]);
      }
    return m;
  }
};

TEST(CogBody, BootsTheSimulatedRobotWithTouchAndTheTrainersHands) {
  Rig r;
  EXPECT_EQ(r.body.ports.name, kCogBody);
  EXPECT_EQ(r.body.ports.arm, "motor/msprings:STATE.arm");
  EXPECT_EQ(r.body.ports.visual, "");  // no cameras unless asked
  ASSERT_NE(r.body.effector, nullptr);
  ASSERT_NE(r.body.world, nullptr);
  EXPECT_EQ(r.body.ports.mover_params.at("velocity_scale"), "0.15");
}

TEST(CogBody, ATapOnTheOuterFingerIsFeltOnThatChannelOnly) {
  Rig r;
  r.rt.advance(2.0);  // the normaliser settles on the untouched pads
  const double t0 = r.rt.now();
  ASSERT_TRUE(r.body.effector->touch({3}, 0.8, 0.5, t0));
  EXPECT_FALSE(r.body.effector->touch({2}, 0.8, 0.5, t0 + 0.05)) << "one finger: overlapping touches are refused (a tap lasts tap_s 0.1 s)";
  r.rt.advance(1.5);
  EXPECT_GT(r.peak(3, t0), 0.5) << "finger_outer";
  for (std::size_t c : {0u, 1u, 2u, 4u, 5u}) EXPECT_LT(r.peak(c, t0), 0.3) << "channel " << c;
  EXPECT_EQ(r.body.effector->refused(), 1u);
}

// The trainer's squeeze through the pads, touch and emo/happy is a reward event to pamet's
// modellers (reward_events with their default conditioning), a cue tap is not.
TEST(CogBody, ASqueezeIsARewardEventAndATapIsNot) {
  Rig r;
  auto reward = std::make_shared<meso::testing::Sink>();
  r.rt.services().put("reward", reward);
  ok(r.rt.spawn("emo/happy", "emo/happy"));
  ok(r.rt.spawn("test/sink", "reward", {{"channel", "reward"}, {"dim", "1"}}));
  ok(r.rt.connect(r.body.ports.tactile, "emo/happy:STATE.tactile"));
  ok(r.rt.connect("emo/happy:STATE.reward", "reward:IN"));
  r.rt.advance(2.0);
  const double t_squeeze = r.rt.now() + 1.0, t_tap = t_squeeze + 4.0;
  ASSERT_TRUE(r.body.effector->touch({0, 2}, 1.0, 0.5, t_squeeze));
  ASSERT_TRUE(r.body.effector->touch({3}, 0.6, 0.3, t_tap));
  r.rt.advance(8.0);
  EXPECT_TRUE(r.body.ports.reward_params.empty()) << "pamet's own conditioning on Cog (rise 0.5/s)";
  RewardParams rp;  // the modellers' conditioning; R sampled at their rate
  std::vector<double> R;
  std::vector<double> ts;
  std::size_t k = 0;
  double last = 0;
  for (double t = reward->got.front().first; t < r.rt.now(); t += rp.dt) {
    while (k < reward->got.size() && reward->got[k].first <= t) last = values(&reward->got[k++].second).at(0);
    R.push_back(last);
    ts.push_back(t);
  }
  std::vector<double> at;
  for (auto e : reward_events(rp, R)) at.push_back(ts[e]);
  EXPECT_GT(r.peak(0, t_squeeze - 0.5), 0.5) << "the squeeze presses thumb_inner";
  EXPECT_GT(r.peak(2, t_squeeze - 0.5), 0.5) << "and finger_inner";
  ASSERT_EQ(at.size(), 1u) << "squeeze peaks on thumb_inner " << r.peak(0, t_squeeze - 0.5) << ", finger_inner "
                           << r.peak(2, t_squeeze - 0.5);
  EXPECT_NEAR(at[0], t_squeeze, 0.5);
}

TEST(CogBody, GuidingTakesTheArmToThePosture) {
  Rig r;
  std::vector<double> target = {0.6, 0.3, 0.0, 1.0, 0.0, 0.0};
  ASSERT_TRUE(r.body.effector->guide(target, 2.0, 1.5, r.rt.now()));
  r.rt.advance(3.0);
  const auto q = values(r.arm->last());
  ASSERT_EQ(q.size(), 6u);
  EXPECT_NEAR(q[0], 0.6, 0.15);
  EXPECT_NEAR(q[3], 1.0, 0.15);
  EXPECT_FALSE(r.body.effector->guide({5, 0, 0, 0, 0, 0}, 1, 1, r.rt.now())) << "outside the joint's range";
}

TEST(CogBody, PresentationsAreInViewAfterTheCarryAndDoNotOverlap) {
  Rig r;
  const double now = r.rt.now();
  const double seen = r.body.effector->present("red_ball", now + 1.0, 2.0, now);
  ASSERT_TRUE(std::isfinite(seen));
  EXPECT_GE(seen, now + 1.0);
  EXPECT_LE(seen, now + 1.6);
  EXPECT_TRUE(std::isnan(r.body.effector->present("green_tube", now + 1.5, 2.0, now)));
}

// Issue 14's trainer: every toy of the room can be shown on Cog; held at a random place
// in reach the toy is within the arm's reach of the right shoulder, ahead of the shoulders, at a
// new place each time, and the hand's distance to it is the simulation's; a fixed place
// out of reach is refused and nothing is shown.
TEST(CogBody, ToysAreHeldAtNewPlacesInReach) {
  Rig r;
  scenario::Place in_reach;
  in_reach.set_in_reach(true);
  std::vector<std::array<double, 3>> places;
  for (const char* toy : {"red_ball", "green_tube", "yellow_block", "purple_cube"}) {
    const double now = r.rt.now();
    const double seen = r.body.effector->present_at(toy, in_reach, now + 0.2, 1.0, now);
    ASSERT_TRUE(std::isfinite(seen)) << toy;
    r.rt.advance(seen - now + 0.5);  // held
    std::array<double, 3> at{}, shoulder{};
    double hand = 0;
    {
      auto lock = r.body.world->lock();
      const auto& sim = r.body.world->sim();
      const double* p = sim.data->xpos + 3 * devices::require_id(sim, mjOBJ_BODY, toy);
      at = {p[0], p[1], p[2]};
      shoulder = devices::right_shoulder(sim);
      hand = devices::palm_distance(sim, toy);
    }
    const double from_shoulder = std::hypot(at[0] - shoulder[0], at[1] - shoulder[1], at[2] - shoulder[2]);
    EXPECT_LE(from_shoulder, devices::kArmReachM + 0.02) << toy;  // the carry's weld lags a little
    EXPECT_NEAR(r.body.effector->hand_distance(toy), hand, 0.01) << toy;
    for (const auto& q : places) EXPECT_GT(std::hypot(at[0] - q[0], at[1] - q[1], at[2] - q[2]), 0.01) << "a new place";
    places.push_back(at);
    r.rt.advance(1.5);  // taken back
  }
  scenario::Place far;
  far.set_distance_m(1.5);
  const double now = r.rt.now();
  EXPECT_TRUE(std::isnan(r.body.effector->present_at("red_ball", far, now + 0.2, 1.0, now)));
  EXPECT_TRUE(std::isnan(r.body.effector->present("cat", now + 0.2, 1.0, now)));
  EXPECT_THROW(r.body.effector->hand_distance("cat"), InputError);
}

TEST(CogBody, BadRequestsAreRefused) {
  actors::Runtime rt(det(), kinds());
  EXPECT_THROW(boot_scenario_body(rt, "wooden", false, {}), InputError);
  EXPECT_THROW(boot_scenario_body(rt, kCogBody, false, {{"wings", "2"}}), InputError);
  EXPECT_THROW(boot_scenario_body(rt, kCogBody, false, {{"p_avail", "lots"}}), InputError);
  boot_scenario_body(rt, kCogBody, false, {});
  EXPECT_THROW(boot_scenario_body(rt, kCogBody, false, {}), InputError) << "one body per node";
}

}  // namespace
}  // namespace cog::pamet

namespace cog::pamet {
namespace {

// The trainer module: a lesson that does not parse, or a Cog trainer away from the
// simulated body, is refused at spawn in one line and nothing is spawned.
TEST(TrainerModule, BadLessonsAndPlacementsAreRefused) {
  actors::Runtime rt(det(), kinds());
  const std::map<std::string, std::string> ok_ports{{"arm", "body:STATE.arm"}, {"hand", "body:STATE.hand"},
                                                    {"body", "kinematic"}};
  auto p = ok_ports;
  p["lesson"] = "name: \"x\" phases { name: \"p\" duration_s: 1 } bogus: 3";
  const auto bad = rt.spawn("trainer", "trainer", p);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("trainer's lesson"), std::string::npos) << bad.error();
  p["lesson"] = "name: \"x\" phases { name: \"p\" duration_s: 1 }";
  p["arm"] = "no-port-here";
  EXPECT_NE(rt.spawn("trainer", "trainer", p).error().find("expected MODULE:PORT"), std::string::npos);
  p = ok_ports;
  p["lesson"] = "name: \"x\" phases { name: \"p\" duration_s: 1 }";
  p["body"] = "cog";
  const auto away = rt.spawn("trainer", "trainer", p);
  ASSERT_FALSE(away.ok());
  EXPECT_NE(away.error().find("must run on the node of sim/world"), std::string::npos) << away.error();
  EXPECT_EQ(rt.ls().modules_size(), 0);
  p["body"] = "kinematic";
  EXPECT_TRUE(rt.spawn("trainer", "trainer", p).ok());  // the stand-in's trainer needs no sim
}

}  // namespace
}  // namespace cog::pamet
