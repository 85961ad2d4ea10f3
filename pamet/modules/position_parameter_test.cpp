// Position-parameter action models through the modules (thesis §5.3.3, §6.2: "drive the
// controllable parameter to match another state value"). A goal stream s_g moves; the
// trainer squeezes when the hand's paddle sits at s_g + 0.3. From the movers' babbling
// the proto-modules learn the hand's movers and a controller; the proto-action-modeller
// then runs a _PCMod/ on the hand and a _PPMod/ on (hand, goal). The _PPMod/ finds the
// offset on the paddle axis and spawns a _PPA/ actor that tracks the moving goal; the
// _PCMod/ claims no fixed paddle posture from the same data. The learned modeller state
// and the actor come back from a sok-space checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unistd.h>

#include "common/hash.hpp"
#include "pamet/modules/test_support.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"
#include "persistence/checkpoint_store.hpp"

namespace cog::pamet {
namespace {

using actors::Body;
using actors::BodyContext;
using testing::vec;

constexpr double kOffset = 0.3;  // paddle − goal[0] the trainer rewards (rad)
constexpr double kTwoPi = 6.283185307179586;
constexpr double kSweep = 1.0;   // amplitude of the rewarded paddle angle's sweep (rad)

// A triangle wave of period T between −1 and 1.
double triangle(double t, double period) {
  const double f = t / period - std::floor(t / period);
  return f < 0.5 ? 4 * f - 1 : 3 - 4 * f;
}
// The goal s_g (rad): (−0.3 + A·tri(t/60 s), 0.3 sin(2πt/23 + 1)): the rewarded paddle
// angle s_g[0] + 0.3 sweeps the babbling's range uniformly (no posture is favoured).
std::vector<double> goal_at(double t) {
  return {-kOffset + kSweep * triangle(t, 60.0), 0.3 * std::sin(kTwoPi * t / 23.0 + 1.0)};
}
class GoalBody : public Body {
 public:
  void on_tick(BodyContext& ctx) override { ctx.emit("OUT", vec(ctx.now(), goal_at(ctx.now()))); }
};

// What the tracking trainer saw at 50 Hz.
struct TrackLog {
  struct Row { double t, paddle, thumb; std::vector<double> goal; };
  std::vector<Row> rows;
  int rewards = 0;
};

// Squeezes (channels 0 and 2 at 1.0 for 0.5 s) when |paddle − (goal[0] + 0.3)| < 0.05,
// at most every 2 s, until reward_until; logs the hand and the goal.
class TrackingTrainerBody : public Body {
 public:
  explicit TrackingTrainerBody(const msg::ModuleSpec& s) : until_(actors::param_double(s, "reward_until", 1e9)) {}
  void on_tick(BodyContext& ctx) override {
    double t;
    std::vector<double> q, g;
    const double now = ctx.now();
    std::vector<double> touch(6, 0.0);
    if (actors::payload_values(ctx.latest(ctx.port("HAND")), t, q) && actors::payload_values(ctx.latest(ctx.port("GOAL")), t, g) &&
        q.size() == 2 && g.size() == 2) {
      auto& log = *ctx.services().get<TrackLog>("track");
      log.rows.push_back({now, q[0], q[1], g});
      if (now < until_ && now >= next_ && std::fabs(q[0] - (g[0] + kOffset)) < 0.05) {
        squeeze_until_ = now + 0.5;
        next_ = now + 2.0;
        ++log.rewards;
      }
    }
    if (now < squeeze_until_) touch[0] = touch[2] = 1.0;
    ctx.emit("TACTILE", vec(now, touch));
  }

 private:
  double until_, next_ = 0, squeeze_until_ = -1;
};

const actors::KindRegistry& kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    actors::register_generic_kinds(r);
    register_pamet_kinds(r);
    testing::add_source_kind(r);
    r.add({"test/goal", "moving goal",
           [](const msg::ModuleSpec&) {
             actors::ModuleDecl d;
             d.ports.push_back(actors::outport("OUT", actors::vector_type(2)));
             d.rate_hz = 50;
             return d;
           },
           [](const msg::ModuleSpec&) { return std::make_unique<GoalBody>(); }});
    r.add({"test/tracking-trainer", "rewards the paddle at goal + offset",
           [](const msg::ModuleSpec&) {
             actors::ModuleDecl d;
             d.ports.push_back(actors::inport("HAND", actors::vector_type(2)));
             d.ports.push_back(actors::inport("GOAL", actors::vector_type(2)));
             d.ports.push_back(actors::outport("TACTILE", actors::vector_type(6)));
             d.rate_hz = 50;
             return d;
           },
           [](const msg::ModuleSpec& s) { return std::make_unique<TrackingTrainerBody>(s); }});
    return r;
  }();
  return reg;
}

constexpr double kLearnS = 2000;  // robot time with rewards (s)

// Boots the network and runs the learning phase.
struct Network : testing::Fixture {
  std::shared_ptr<TrackLog> log = std::make_shared<TrackLog>();
  explicit Network(std::uint64_t seed) : testing::Fixture(seed, kinds()) {
    rt.services().put("track", log);
    ok(rt.spawn("age", "age", {{"rate", "1"}}));
    ok(rt.spawn("pamet/kinematic-body", "body", {{"gain", "0.3"}}));
    ok(rt.spawn("pamet/movers", "movers/hand", {{"group", "hand"}, {"base_rate", "0.5"}}));
    ok(rt.spawn("test/goal", "goal"));
    ok(rt.spawn("test/tracking-trainer", "trainer", {{"reward_until", std::to_string(kLearnS)}}));
    ok(rt.spawn("emo/happy", "emo/happy"));
    ok(rt.spawn("pamet/proto-mover-modeller", "proto-mover-modeller",
                {{"movers", "movers/hand:hand"}, {"states", "body:STATE.hand"}, {"child.batch_s", "15"}}));
    ok(rt.spawn("pamet/proto-controller", "proto-controller", {{"wake_days", "0"}}));
    ok(rt.spawn("pamet/proto-action-modeller", "proto-action-modeller",
                {{"wake_days", "0"},
                 {"goals", "goal:OUT"},
                 {"child.var_floor", "0.01"},
                 {"child.batch_s", "240"},
                 {"child.child.initial_rate", "0"}}));
    for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
             {"movers/hand:CMD.muscles", "body:CMD.muscles"},
             {"body:STATE.hand", "trainer:HAND"},
             {"goal:OUT", "trainer:GOAL"},
             {"trainer:TACTILE", "emo/happy:STATE.tactile"},
             {"age:STATE.age", "proto-mover-modeller:STATE.age"},
             {"age:STATE.age", "proto-controller:STATE.age"},
             {"age:STATE.age", "proto-action-modeller:STATE.age"}})
      ok(rt.connect(a, b));
    advance(kLearnS);
  }
  // RMS of paddle − (goal[0] + offset) over rows with from <= t < to.
  double rms(double from, double to, double offset) const {
    double s = 0;
    int n = 0;
    for (const auto& r : log->rows)
      if (r.t >= from && r.t < to) {
        const double e = r.paddle - (r.goal[0] + offset);
        s += e * e;
        ++n;
      }
    return n ? std::sqrt(s / n) : NAN;
  }
};

const std::string kHand = "body:STATE.hand";

TEST(PositionParameter, ModelOfTheOffsetAndAnActorThatTracksTheMovingGoal) {
  Network n(5);
  for (const auto& e : n.refusals()) ADD_FAILURE() << e;
  ASSERT_FALSE(n.reg.controllers.empty()) << "no controller for the hand";
  EXPECT_GT(n.log->rewards, 50);
  const auto pp_modeller =
      hashed_name(prefix::kPositionParameterModeller, action_description("position-parameter-modeller", kHand, "goal:OUT", 0));
  EXPECT_EQ(pp_modeller.substr(0, 9), "_PPMod/0x");
  EXPECT_TRUE(n.reg.action_modelled_pairs.count(kHand + "|goal:OUT"));
  // Every position-parameter actor: on the hand, towards goal:OUT, the offset on the
  // paddle; at least one claims the paddle alone (the thumb is not rewarded).
  std::string pp;
  for (const auto& [name, a] : n.reg.actors) {
    if (a.model.kind != ActionKind::kPositionParameter) continue;
    EXPECT_EQ(name.substr(0, 7), "_PPA/0x");
    EXPECT_EQ(a.goal_ref, "goal:OUT");
    EXPECT_EQ(a.model.goal_state, "goal:OUT");
    EXPECT_EQ(a.state_ref, kHand);
    ASSERT_TRUE(a.model.axes[0]) << name << " does not claim the paddle";
    EXPECT_NEAR(goal_offset(a.model)[0], kOffset, 0.05) << name;
    if (pp.empty() && a.model.axes == std::vector<bool>{true, false}) pp = name;
  }
  ASSERT_FALSE(pp.empty()) << "no position-parameter actor on the paddle alone";
  const auto& m = n.reg.actors[pp].model;
  // The position-constant modeller on the same data finds no fixed paddle posture: it
  // claims none, or a weaker (smaller CDF area) and at least 1.5x broader one.
  for (const auto& [name, a] : n.reg.actors)
    if (a.model.kind == ActionKind::kPositionConstant && a.model.axes[0]) {
      EXPECT_LT(a.model.area[0], m.area[0]) << name;
      EXPECT_GT(std::sqrt(a.model.rewarded.var[0]), 1.5 * std::sqrt(m.rewarded.var[0])) << name;
    }

  // Tracking: 60 s without the actor, then 60 s with it held active (as a trigger would).
  const double t0 = n.rt.now();
  n.ok(n.rt.spawn("test/source", "activate", {{"from", std::to_string(t0 + 60)}}));
  n.ok(n.rt.connect("activate:OUT", pp + ":ACT.in"));
  n.advance(120);
  const double off = goal_offset(m)[0];
  const double before = n.rms(t0 + 10, t0 + 60, off), during = n.rms(t0 + 70, t0 + 120, off);
  std::cout << "[ measure  ] rewards " << n.log->rewards << ", offset " << off << " (area " << m.area[0]
            << "), tracking rms without the actor " << before << " rad, with it " << during << " rad\n";
  EXPECT_LT(during, 0.1);
  EXPECT_LT(during, 0.2 * before);

  // A sok-space checkpoint holds the modeller's position-parameter models; restored into
  // a fresh node the registry read from sok space holds the actor, and it tracks again.
  const auto db = ::testing::TempDir() + "cog_pp_" + std::to_string(::getpid());
  std::filesystem::remove_all(db);
  msg::ControlRequest dump;
  dump.set_op(msg::ControlRequest::DUMP);
  dump.set_db(db);
  n.ok(n.rt.control(dump));
  {
    const auto cp = persistence::CheckpointStore::open(db).load_latest();
    bool found = false;
    for (const auto& r : cp.modules)
      if (r.spec().name() == pp_modeller) {
        const auto st = action_modeller_state_from_bytes(r.param_memory());
        ASSERT_FALSE(st.models.empty());
        EXPECT_EQ(st.models[0].kind, ActionKind::kPositionParameter);
        EXPECT_EQ(st.models[0].goal_state, "goal:OUT");
        found = true;
      }
    EXPECT_TRUE(found) << "no " << pp_modeller << " in the checkpoint";
  }
  testing::Fixture back(6, kinds());
  auto log2 = std::make_shared<TrackLog>();
  back.rt.services().put("track", log2);
  msg::ControlRequest restore;
  restore.set_op(msg::ControlRequest::RESTORE);
  restore.set_db(db);
  back.ok(back.rt.control(restore));
  const auto restored = read_registry(back.rt);  // the registry is what sok space holds
  ASSERT_TRUE(restored.actors.count(pp));
  EXPECT_EQ(restored.actors.at(pp).model.kind, ActionKind::kPositionParameter);
  EXPECT_EQ(restored.actors.at(pp).goal_ref, "goal:OUT");
  back.advance(60);
  double s2 = 0;
  int k = 0;
  for (const auto& r : log2->rows)
    if (r.t > back.rt.now() - 50) {
      s2 += std::pow(r.paddle - (r.goal[0] + off), 2);
      ++k;
    }
  ASSERT_GT(k, 0);
  std::cout << "[ measure  ] after restore: tracking rms " << std::sqrt(s2 / k) << " rad\n";
  EXPECT_LT(std::sqrt(s2 / k), 0.1);
  std::filesystem::remove_all(db);
}

// Regression: an expired actor exits; its sources must forget the connection, else the
// next checkpoint lists a connection to a module that is gone and RESTORE refuses it.
TEST(PositionParameter, AnExitedModuleLeavesNoConnectionInTheCheckpoint) {
  const auto db = ::testing::TempDir() + "cog_exit_" + std::to_string(::getpid());
  std::filesystem::remove_all(db);
  {
    testing::Fixture f(1, kinds());
    f.rt.services().put("track", std::make_shared<TrackLog>());
    f.ok(f.rt.spawn("test/goal", "goal"));
    f.ok(f.rt.spawn("test/tracking-trainer", "trainer"));
    f.ok(f.rt.connect("goal:OUT", "trainer:GOAL"));
    f.rt.advance(0.5, 0.005);
    f.ok(f.rt.control(actors::module_request(msg::ControlRequest::EXIT, "trainer")));
    f.rt.advance(0.5, 0.005);
    msg::ControlRequest dump;
    dump.set_op(msg::ControlRequest::DUMP);
    dump.set_db(db);
    f.ok(f.rt.control(dump));
  }
  testing::Fixture back(1, kinds());
  msg::ControlRequest restore;
  restore.set_op(msg::ControlRequest::RESTORE);
  restore.set_db(db);
  back.ok(back.rt.control(restore));
  const auto listing = back.rt.ls();
  ASSERT_EQ(listing.modules_size(), 1);
  EXPECT_EQ(listing.modules(0).connections_size(), 0);
  std::filesystem::remove_all(db);
}

TEST(PositionParameter, BadParametersAreRefused) {
  testing::Fixture f(1, kinds());
  const auto r = f.rt.spawn("pamet/proto-action-modeller", "p", {{"goals", "nocolon"}});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().find("goals entries are MODULE:PORT"), std::string::npos) << r.error();
  EXPECT_FALSE(f.rt.spawn("pamet/proto-action-modeller", "p", {{"position_constant", "2"}}).ok());
  EXPECT_EQ(f.rt.ls().modules_size(), 0);
  // A goal whose dimension differs from the state's is not modelled (and says so).
  f.ok(f.rt.spawn("pamet/kinematic-body", "body"));
  f.ok(f.rt.spawn("test/goal", "goal"));
  f.ok(f.rt.spawn("pamet/action-modeller", "m", {{"state", "body:STATE.arm"}, {"controller", "c"}, {"goal", "goal:OUT"}}));
  f.ok(f.rt.connect("body:STATE.arm", "m:STATE.in"));
  f.ok(f.rt.connect("goal:OUT", "m:STATE.goal"));
  f.rt.advance(1.0, 0.005);
  std::string status;
  const auto listing = f.rt.ls();
  for (const auto& mi : listing.modules())
    if (mi.spec().name() == "m") status = mi.status();
  EXPECT_EQ(status, "goal has 2 axes, state 6: not modelled");
  // A position-parameter actor's STATE.goal takes only its model's dimension.
  ActionModel pm;
  pm.kind = ActionKind::kPositionParameter;
  pm.state = kHand;
  pm.goal_state = "goal:OUT";
  pm.axes = {true, false};
  pm.area = {0.2, 0.0};
  pm.rewarded = {{0.3}, {0.01}};
  pm.unrewarded = {{0.0}, {0.2}};
  f.ok(f.rt.spawn("pamet/actor", "a", {{"model", to_hex(to_bytes(pm))}}));
  EXPECT_TRUE(f.rt.connect("goal:OUT", "a:STATE.goal").ok());
  EXPECT_FALSE(f.rt.connect("body:STATE.arm", "a:STATE.goal").ok()) << "Vector[6] into Vector[2]";
}

}  // namespace
}  // namespace cog::pamet
