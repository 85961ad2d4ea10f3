// pamet's modules in a deterministic Runtime (virtual time): movers, mutual inhibition,
// the proto-mover-modeller's spawned modellers finding models, controller arbitration.
#include <gtest/gtest.h>

#include <tuple>

#include <cmath>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "common/hash.hpp"
#include "messages/payloads.pb.h"
#include "pamet/modules/kinds.hpp"
#include "pamet/modules/registry.hpp"
#include "pamet/modules/test_support.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

using actors::Body;
using actors::BodyContext;

// Records what arrives: shared log in a service so the test can read it.
struct ProbeLog {
  struct Entry { double t; std::string port; std::uint64_t mask; std::vector<double> v; };
  std::vector<Entry> entries;
};
class ProbeBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override {
    const auto& p = ctx.take(port);
    ProbeLog::Entry e{ctx.now(), ctx.spec().name() + ":" + std::to_string(port), 0, {}};
    if (const auto* m = p.as<msg::MaskedCommand>()) {
      e.mask = m->mask();
      e.v.assign(m->velocity().begin(), m->velocity().end());
    } else if (const auto* a = p.as<msg::Activation>()) {
      e.v = {a->a()};
    }
    ctx.services().get<ProbeLog>("probe")->entries.push_back(e);
  }
};

const actors::KindRegistry& kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    actors::register_generic_kinds(r);
    register_pamet_kinds(r);
    testing::add_source_kind(r);
    r.add({"test/probe", "records deliveries",
           [](const msg::ModuleSpec& s) {
             actors::ModuleDecl d;
             for (int i = 0; i < actors::param_int(s, "n", 1); ++i)
               d.ports.push_back(actors::inport("IN" + std::to_string(i),
                                                actors::type_of(actors::param_string(s, "type", "cog.msg.Activation"))));
             return d;
           },
           [](const msg::ModuleSpec&) { return std::make_unique<ProbeBody>(); }});
    return r;
  }();
  return reg;
}

struct Fixture : testing::Fixture {
  std::shared_ptr<ProbeLog> probe = std::make_shared<ProbeLog>();
  explicit Fixture(std::uint64_t seed = 7) : testing::Fixture(seed, kinds()) { rt.services().put("probe", probe); }
};

TEST(PametModules, MoversEmitMaskedCommandsAt50HzOnlyWhileActive) {
  Fixture f;
  f.ok(f.rt.spawn("pamet/movers", "movers/arm", {{"group", "right_arm"}, {"base_rate", "1e-9"}}));
  f.ok(f.rt.spawn("test/source", "src", {{"a", "0.5"}, {"from", "1"}, {"until", "2"}}));
  f.ok(f.rt.spawn("test/probe", "probe", {{"type", "cog.msg.MaskedCommand"}}));
  f.ok(f.rt.connect("src:OUT", "movers/arm:ACT.E+"));
  f.ok(f.rt.connect("movers/arm:CMD.muscles", "probe:IN0"));
  f.rt.advance(3.0, 0.005);
  const auto& e = f.probe->entries;
  ASSERT_GE(e.size(), 48u);
  ASSERT_LE(e.size(), 52u);  // 1 s at 50 Hz (±1 for phase)
  for (const auto& x : e) {
    EXPECT_GE(x.t, 1.0 - 1e-9);
    EXPECT_LE(x.t, 2.05);
    EXPECT_EQ(x.mask, 1u << 3) << "E+ drives the El muscle only";
    ASSERT_EQ(x.v.size(), 18u);
    EXPECT_DOUBLE_EQ(x.v[3], 1.5);  // 3 × 0.5
  }
}

TEST(PametModules, MutualInhibitionKeepsOneMoverPerGroup) {
  Fixture f;
  f.ok(f.rt.spawn("pamet/movers", "movers/arm", {{"group", "right_arm"}, {"base_rate", "1e-9"}}));
  f.ok(f.rt.spawn("test/source", "e", {{"a", "1"}, {"from", "1"}, {"until", "3"}}));
  f.ok(f.rt.spawn("test/source", "s", {{"a", "1"}, {"from", "2"}, {"until", "4"}}));
  f.ok(f.rt.spawn("test/probe", "probe", {{"type", "cog.msg.MaskedCommand"}}));
  f.ok(f.rt.connect("e:OUT", "movers/arm:ACT.E+"));
  f.ok(f.rt.connect("s:OUT", "movers/arm:ACT.Sa+"));
  f.ok(f.rt.connect("movers/arm:CMD.muscles", "probe:IN0"));
  f.rt.advance(5.0, 0.005);
  int el = 0, sa = 0;
  for (const auto& x : f.probe->entries) {
    if (x.t < 3.0 - 1e-9) EXPECT_EQ(x.mask, 1u << 3) << "E+ holds the group at t=" << x.t;
    if (x.t > 3.05) EXPECT_EQ(x.mask, 1u << 0) << "Sa+ (ShA) after E+ released, t=" << x.t;
    (x.mask == (1u << 3) ? el : sa)++;
  }
  EXPECT_NEAR(el, 100, 3);
  EXPECT_NEAR(sa, 50, 3);
}

TEST(PametModules, ProtoMoverModellerSpawnsModellersThatFindTheHandModels) {
  Fixture f(11);
  f.ok(f.rt.spawn("age", "age", {{"rate", "1"}}));
  f.ok(f.rt.spawn("pamet/kinematic-body", "body"));
  f.ok(f.rt.spawn("pamet/movers", "movers/hand", {{"group", "hand"}, {"base_rate", "0.5"}}));
  f.ok(f.rt.spawn("pamet/proto-mover-modeller", "proto-mover-modeller",
                  {{"movers", "movers/hand:hand"}, {"states", "body:STATE.hand"}, {"child.batch_s", "15"}}));
  f.ok(f.rt.connect("movers/hand:CMD.muscles", "body:CMD.muscles"));
  f.ok(f.rt.connect("age:STATE.age", "proto-mover-modeller:STATE.age"));
  f.advance(120.0);
  for (const auto& e : f.refusals()) ADD_FAILURE() << e;
  const auto pinch = hashed_name(prefix::kMoverModeller, mover_modeller_description("pinch", "body:STATE.hand"));
  const auto point = hashed_name(prefix::kMoverModeller, mover_modeller_description("point", "body:STATE.hand"));
  EXPECT_EQ(pinch.substr(0, 9), "_MvMOD/0x");
  ASSERT_TRUE(f.reg.movers.count(pinch)) << "no pinch model";
  ASSERT_TRUE(f.reg.movers.count(point)) << "no point model";
  const auto& m = f.reg.movers[pinch].model;
  EXPECT_EQ(m.axes, (std::vector<bool>{true, true}));
  EXPECT_LT(m.m[0], 0);  // pinch: paddle −, thumb +
  EXPECT_GT(m.m[1], 0);
  EXPECT_EQ(f.reg.movers[point].mover_module, "movers/hand");
  // The model is in the modeller's parameter memory (ls shows it running).
  bool listed = false;
  const auto ls = f.rt.ls();
  for (const auto& mi : ls.modules()) listed = listed || mi.spec().name() == pinch;
  EXPECT_TRUE(listed);
}

MoverModel hand_model(const std::string& mover, double mp, double mt) {
  MoverModel m;
  m.mover = mover;
  m.state = "body:STATE.hand";
  m.m = {mp, mt};
  m.r2 = {0.9, 0.9};
  m.axes = {true, true};
  return m;
}

TEST(PametModules, ControllerGrabsTheFirstActiveVelocitySource) {
  Fixture f;
  const auto models = to_hex(to_bytes(hand_model("pinch", -0.1, 0.1))) + "," +
                      to_hex(to_bytes(hand_model("point", -0.1, -0.1)));
  f.ok(f.rt.spawn("pamet/controller", "ctrl", {{"models", models}}));
  f.ok(f.rt.spawn("test/source", "a", {{"a", "-0.1"}, {"dim", "2"}, {"from", "1"}, {"until", "3"}}));  // (−.1, +.1) = pinch
  f.ok(f.rt.spawn("test/source", "b", {{"a", "0.1"}, {"dim", "2"}, {"from", "2"}, {"until", "4"}}));   // (+.1, −.1) = −pinch
  f.ok(f.rt.spawn("test/probe", "probe", {{"n", "2"}}));
  f.ok(f.rt.connect("a:OUT", "ctrl:VEL.in"));
  f.ok(f.rt.connect("b:OUT", "ctrl:VEL.in"));
  f.ok(f.rt.connect("ctrl:ACT.0", "probe:IN0"));
  f.ok(f.rt.connect("ctrl:ACT.1", "probe:IN1"));
  f.rt.advance(5.0, 0.005);
  int pos = 0, neg = 0, zeros = 0;
  double last_t = 0;
  for (const auto& x : f.probe->entries) {
    ASSERT_EQ(x.port, "probe:0") << "only pinch is ever chosen";
    if (x.t < 3.0 - 1e-9) EXPECT_GT(x.v[0], 0) << "a holds the port until it is silent, t=" << x.t;
    if (x.v[0] > 0) ++pos;
    else if (x.v[0] < 0) ++neg;
    else ++zeros;
    last_t = x.t;
    if (x.v[0] != 0) EXPECT_NEAR(std::fabs(x.v[0]), 1.0, 1e-9);  // V·Vm/|Vm|² = 0.02/0.02
  }
  EXPECT_NEAR(pos, 100, 3);
  EXPECT_NEAR(neg, 47, 4);  // b grabs the port after a's 60 ms of silence
  // A 0.0 each time the outport goes silent: in the grab gap after a stops, and after b.
  EXPECT_EQ(zeros, 2);
  EXPECT_GT(last_t, 4.0);
}

// emo/happy at 40 Hz: a steady touch x on one channel settles at R ≈ x (τ = 2 s).
class VectorSourceBody : public Body {
 public:
  void on_tick(BodyContext& ctx) override {
    msg::Vector v;
    v.set_t(ctx.now());
    for (int i = 0; i < 6; ++i) v.add_v(i == 3 ? 0.6 : 0.0);
    ctx.emit("OUT", actors::make_payload(std::move(v)));
  }
};
class RewardProbeBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    actors::payload_values(ctx.take(port), t, v);
    auto& log = ctx.services().get<ProbeLog>("probe")->entries;
    log.push_back({t, "reward", 0, v});
  }
};

TEST(PametModules, HappySettlesAtTheSteadyTouchWithATwoSecondTimeConstant) {
  actors::KindRegistry r;
  register_pamet_kinds(r);
  r.add({"test/touch", "", [](const msg::ModuleSpec&) {
           actors::ModuleDecl d;
           d.ports.push_back(actors::outport("OUT", actors::vector_type(6)));
           d.rate_hz = 50;
           return d;
         },
         [](const msg::ModuleSpec&) { return std::make_unique<VectorSourceBody>(); }});
  r.add({"test/reward", "", [](const msg::ModuleSpec&) {
           actors::ModuleDecl d;
           d.ports.push_back(actors::inport("IN", actors::vector_type(1)));
           return d;
         },
         [](const msg::ModuleSpec&) { return std::make_unique<RewardProbeBody>(); }});
  actors::Runtime rt(Fixture::opts(1), r);
  auto probe = std::make_shared<ProbeLog>();
  rt.services().put("probe", probe);
  ASSERT_TRUE(rt.spawn("test/touch", "touch").ok());
  ASSERT_TRUE(rt.spawn("emo/happy", "emo/happy").ok());
  ASSERT_TRUE(rt.spawn("test/reward", "rew").ok());
  ASSERT_TRUE(rt.connect("touch:OUT", "emo/happy:STATE.tactile").ok());
  ASSERT_TRUE(rt.connect("emo/happy:STATE.reward", "rew:IN").ok());
  rt.advance(20.0, 0.005);
  const auto& e = probe->entries;
  ASSERT_NEAR(static_cast<double>(e.size()), 800.0, 2.0);  // 40 Hz for 20 s
  // After one τ (2 s = 80 steps) R ≈ 0.6·(1 − e^−1) = 0.379; after 20 s ≈ 0.6.
  EXPECT_NEAR(e[80].v[0], 0.6 * (1 - std::exp(-1.0)), 0.02);
  EXPECT_NEAR(e.back().v[0], 0.6, 0.01);
}

TEST(PametModules, BadParametersAreRefusedAndChangeNothing) {
  Fixture f;
  EXPECT_FALSE(f.rt.spawn("pamet/movers", "m", {{"group", "left_leg"}}).ok());
  EXPECT_NE(f.rt.spawn("pamet/movers", "m", {{"group", "left_leg"}}).error().find("unknown mover group 'left_leg'"),
            std::string::npos);
  EXPECT_FALSE(f.rt.spawn("pamet/controller", "c", {{"models", "zz"}}).ok());
  EXPECT_FALSE(f.rt.spawn("pamet/proto-mover-modeller", "p", {{"movers", "nogroup"}, {"states", "a:B"}}).ok());
  EXPECT_FALSE(f.rt.spawn("pamet/trigger-modeller", "t", {{"stimulus", "a:B"}, {"actor", "x"}, {"basis", "sideways"}}).ok());
  const auto floor = f.rt.spawn("pamet/trigger-modeller", "t", {{"stimulus", "a:B"}, {"actor", "x"}, {"var_floor", "0"}});
  EXPECT_FALSE(floor.ok());
  EXPECT_NE(floor.error().find("var_floor"), std::string::npos) << floor.error();
  for (const auto& [kind, key, value] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"pamet/trigger", "var_floor", "-1"}, {"pamet/trigger", "bounded", "2"},
           {"pamet/mover-modeller", "saturation_margin", "0.7"}}) {
    const auto r = f.rt.spawn(kind, "x", {{key, value}});
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error().find(key), std::string::npos) << kind << ": " << r.error();
  }
  EXPECT_EQ(f.rt.ls().modules_size(), 0);
  EXPECT_THROW(from_hex("abc"), InputError);
  EXPECT_THROW(from_hex("zz"), InputError);
  EXPECT_EQ(from_hex(to_hex(std::string("\x00\xff\x10", 3))), std::string("\x00\xff\x10", 3));
}

}  // namespace
}  // namespace cog::pamet
