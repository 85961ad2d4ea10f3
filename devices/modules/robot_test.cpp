// The simulated body through its modules: real MuJoCo physics, deterministic Runtime.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "actors/runtime.hpp"
#include "devices/modules/devices_kinds.hpp"
#include "devices/modules/robot.hpp"
#include "meso/cog_body.hpp"
#include "meso/modules/meso_kinds.hpp"
#include "meso/modules/testing_kinds.hpp"
#include "messages/payloads.pb.h"

namespace cog::devices {
namespace {
using actors::Payload;
using meso::testing::Sink;
using meso::testing::Source;

const actors::KindRegistry& kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    register_devices_kinds(r);
    meso::register_meso_kinds(r);
    meso::testing::register_testing_kinds(r);
    return r;
  }();
  return reg;
}

actors::RuntimeOptions det(std::uint64_t seed = 7) {
  actors::RuntimeOptions o;
  o.deterministic = true;
  o.seed = seed;
  o.node_name = "body";
  return o;
}

void ok(const msg::ControlReply& r) { ASSERT_TRUE(r.ok()) << r.error(); }

Payload masked(double t, std::uint64_t mask, double v, double k) {
  msg::MaskedCommand m;
  m.set_t(t);
  m.set_mask(mask);
  for (int i = 0; i < meso::kCogMuscles; ++i) {
    m.add_velocity(v);
    m.add_stiffness(k);
  }
  return actors::make_payload(std::move(m));
}

Payload vec(double t, std::vector<double> v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return actors::make_payload(std::move(m));
}

// A booted body plus a 50 Hz command source wired to motor/msprings:VEL.muscles.
struct Robot {
  actors::Runtime rt;
  std::shared_ptr<SimWorld> world;
  std::shared_ptr<Source> cmd = std::make_shared<Source>();
  explicit Robot(RobotOptions o = {}, std::uint64_t seed = 7) : rt(det(seed), kinds()) {
    world = boot_body(rt, o);
    rt.services().put("cmd", cmd);
    ok(rt.spawn("test/source", "cmd", {{"channel", "cmd"}, {"type", "cog.msg.MaskedCommand"}, {"rate", "50"}}));
    ok(rt.connect("cmd:OUT", "motor/msprings:VEL.muscles"));
  }
  double angle(const char* j) {
    auto lk = world->lock();
    return joint_angle(world->sim(), j);
  }
  std::array<double, 17> commanded() {
    auto lk = world->lock();
    return world->sim().commanded_nm;
  }
  msg::ModuleInfo info(const std::string& name) {
    const auto ls = rt.ls();
    for (const auto& m : ls.modules())
      if (m.spec().name() == name) return m;
    ADD_FAILURE() << "no module " << name;
    return {};
  }
  std::shared_ptr<Sink> sink(const std::string& ref, const std::string& type = "cog.msg.Vector") {
    auto s = std::make_shared<Sink>();
    const std::string name = "sink" + std::to_string(n_++);
    rt.services().put(name, s);
    ok(rt.spawn("test/sink", name, {{"channel", name}, {"type", type}}));
    ok(rt.connect(ref, name + ":IN"));
    return s;
  }
  msg::ControlReply lifecycle(msg::ControlRequest::Op op, const std::string& m, bool hold = false) {
    msg::ControlRequest r;
    r.set_op(op);
    r.set_module(m);
    r.set_hold(hold);
    return rt.control(r);
  }
  int n_ = 0;
};

const int kEl = 3;

TEST(Robot, ElbowMuscleCommandMovesTheElbowTheRightWay) {
  Robot r;
  r.rt.advance(0.3);
  const double e0 = r.angle("r_elbow"), s0 = r.angle("r_sh_b");
  r.cmd->make = [](double t) { return masked(t, 1u << kEl, 0.6, 10.0); };  // lengthen El: flex
  r.rt.advance(1.0);
  const double e1 = r.angle("r_elbow");
  EXPECT_GT(e1 - e0, 0.3) << e0 << " -> " << e1;
  EXPECT_NEAR(r.angle("r_sh_b"), s0, 0.05);  // other joints stay
  r.cmd->make = [](double t) { return masked(t, 1u << kEl, -0.6, 10.0); };  // shorten: extend
  r.rt.advance(0.6);
  EXPECT_LT(r.angle("r_elbow"), e1 - 0.2);
}

// The hand's muscles (Paddle 7, Thumb 8) at the stiffness pamet's hand movers use: each
// joint follows its set point both ways and stays off its stops.
TEST(Robot, HandMusclesMoveThePaddleAndThumbBothWays) {
  for (const auto& [muscle, joint] : {std::pair<int, const char*>{7, "r_paddle"}, {8, "r_thumb"}}) {
    Robot r;
    r.rt.advance(0.3);
    const double q0 = r.angle(joint);
    r.cmd->make = [m = muscle](double t) { return masked(t, 1u << m, 0.3, 2.0); };
    r.rt.advance(0.8);
    const double q1 = r.angle(joint);
    r.cmd->make = [m = muscle](double t) { return masked(t, 1u << m, -0.3, 2.0); };
    r.rt.advance(0.8);
    const double q2 = r.angle(joint);

    EXPECT_GT(q1 - q0, 0.1) << joint << ": " << q0 << " -> " << q1 << " -> " << q2;
    EXPECT_LT(q2 - q1, -0.1) << joint << ": " << q0 << " -> " << q1 << " -> " << q2;
  }
}

TEST(Robot, ComplexCouplingDrivesTheSameBody) {
  RobotOptions o;
  o.complex_coupling = true;
  Robot r(o);
  r.rt.advance(0.3);
  const double e0 = r.angle("r_elbow");
  r.cmd->make = [](double t) { return masked(t, 1u << kEl, 0.6, 10.0); };
  r.rt.advance(1.0);
  EXPECT_GT(r.angle("r_elbow") - e0, 0.3);
  EXPECT_LT(std::abs(r.angle("hip_a")), 0.05);
  EXPECT_LT(std::abs(r.angle("hip_b")), 0.05);
}

TEST(Robot, SilentMuscleGoesLimpAndTheForearmFalls) {
  RobotOptions o;
  o.hold = false;
  Robot r(o);
  r.cmd->make = [](double t) { return masked(t, 1u << kEl, 0.8, 12.0); };
  r.rt.advance(1.0);
  const double raised = r.angle("r_elbow");
  ASSERT_GT(raised, 0.4);
  r.cmd->make = nullptr;
  r.rt.advance(2.5);
  EXPECT_LT(r.angle("r_elbow"), std::min(0.25, raised - 0.35)) << "raised " << raised;
  // With hold the forearm stays up.
  Robot h;
  h.cmd->make = [](double t) { return masked(t, 1u << kEl, 0.8, 12.0); };
  h.rt.advance(1.0);
  h.cmd->make = nullptr;
  h.rt.advance(0.4);  // the last velocity runs until hold takes over (0.15 s)
  const double up = h.angle("r_elbow");
  h.rt.advance(2.0);
  EXPECT_GT(up, 0.5);
  EXPECT_NEAR(h.angle("r_elbow"), up, 0.05);
}

TEST(Robot, TorsoStaysUpAndFallsWithoutTonus) {
  Robot r;
  r.rt.advance(3.0);
  EXPECT_LT(std::abs(r.angle("hip_a")), 0.05);
  EXPECT_LT(std::abs(r.angle("hip_b")), 0.05);
  RobotOptions limp;
  limp.torso_k = 0;
  Robot f(limp);
  f.rt.advance(3.0);
  EXPECT_GT(std::max(std::abs(f.angle("hip_a")) / 0.35, std::abs(f.angle("hip_b")) / 0.25), 0.9);
}

TEST(Robot, MeiDrivesZeroTorqueWithin20msWhenMspringsStops) {
  Robot r;
  r.rt.advance(1.0);
  auto nonzero = [&] {
    int n = 0;
    for (double x : r.commanded()) n += x != 0.0;
    return n;
  };
  ASSERT_GT(nonzero(), 0);  // the torso muscles are working
  // Kill the body and keep it down.
  ok(r.lifecycle(msg::ControlRequest::KILL, "motor/msprings", true));
  r.rt.advance(0.005);
  EXPECT_GT(nonzero(), 0);  // within the 15 ms timeout the last command stands
  r.rt.advance(0.015);
  EXPECT_EQ(nonzero(), 0);
  EXPECT_NE(r.info("glue/mei").status().find("zero torque"), std::string::npos) << r.info("glue/mei").status();
  ok(r.lifecycle(msg::ControlRequest::RESUME, "motor/msprings"));
  r.rt.advance(0.5);
  ASSERT_GT(nonzero(), 0);
  EXPECT_NE(r.info("glue/mei").status().find("driving"), std::string::npos) << r.info("glue/mei").status();
  ok(r.lifecycle(msg::ControlRequest::SUSPEND, "motor/msprings"));
  r.rt.advance(0.01);
  EXPECT_GT(nonzero(), 0);
  r.rt.advance(0.01);
  EXPECT_EQ(nonzero(), 0);
  // Torque reaching the joints decays through the series-elastic lag (τ ≈ 5.8 ms).
  r.rt.advance(0.04);
  {
    auto lk = r.world->lock();
    EXPECT_LT(std::abs(delivered_torque(r.world->sim(), "hip_a")), 0.5);
  }
  ok(r.lifecycle(msg::ControlRequest::RESUME, "motor/msprings"));
  r.rt.advance(0.5);
  EXPECT_GT(nonzero(), 0);
  EXPECT_LT(std::abs(r.angle("hip_a")), 0.1);
}

TEST(Robot, BadTorqueCommandsAreRefusedAndCounted) {
  Robot r;
  auto bad = std::make_shared<Source>();
  r.rt.services().put("bad", bad);
  int n = 0;
  bad->make = [&n](double t) {
    std::vector<double> v(17, 1.0);
    if (n++ % 2) v[3] = NAN;
    else v.resize(5);
    return vec(t, v);
  };
  ok(r.rt.spawn("test/source", "bad", {{"channel", "bad"}, {"rate", "100"}}));  // dim 0: any size connects
  ok(r.rt.connect("bad:OUT", "glue/mei:CTL.torque"));
  r.rt.advance(0.5);
  const auto st = r.info("glue/mei").status();
  EXPECT_NE(st.find("refused=50"), std::string::npos) << st;
  for (double x : r.commanded()) EXPECT_TRUE(std::isfinite(x));
}

std::vector<double> run_for_digest(std::uint64_t seed) {
  Robot r({}, seed);
  r.cmd->make = [](double t) { return masked(t, (1u << kEl) | 1u, 0.4 * std::sin(3 * t), 8.0); };
  r.rt.advance(1.0);
  auto lk = r.world->lock();
  const auto* d = r.world->sim().data.get();
  return std::vector<double>(d->qpos, d->qpos + r.world->sim().model->nq);
}

TEST(Robot, OneSeedGivesBitIdenticalJointAngles) {
  const auto a = run_for_digest(3), b = run_for_digest(3), c = run_for_digest(4);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);  // the sensor noise differs
}

TEST(Robot, SensorsHeadAndJlimitsAreWired) {
  Robot r;
  auto tactile = r.sink("glue/uei:STATE.tactile");
  auto head = r.sink("glue/head:STATE.head");
  auto gyro = r.sink("glue/gyro:STATE.gyro");
  auto pos = std::make_shared<Source>();
  r.rt.services().put("pos", pos);
  pos->make = [](double t) { return vec(t, {0.4, 0, 0, 0, 0, 0, 0}); };  // neck_pan
  ok(r.rt.spawn("test/source", "pos", {{"channel", "pos"}, {"dim", "7"}, {"rate", "10"}}));
  ok(r.rt.connect("pos:OUT", "glue/head:CTL.position"));
  {
    auto lk = r.world->lock();
    squeeze(r.world->trainer(), r.world->sim(), "thumb_inner", 0.2, 8.0, 0.6);
  }
  r.rt.advance(1.0);
  EXPECT_NEAR(tactile->got.size(), 50, 1);
  double peak = 0;
  for (auto& [t, p] : tactile->got) peak = std::max(peak, p.as<msg::Vector>()->v(0));
  EXPECT_GT(peak, 1.0);  // volts on thumb_inner during the squeeze
  EXPECT_NEAR(head->last()->as<msg::Vector>()->v(0), 0.4, 0.05);
  EXPECT_NEAR(gyro->got.size(), 100, 1);
  EXPECT_NE(r.info("motor/jlimits").status().find("known=17/17"), std::string::npos);
}

// Options that render the given cameras (all four by default).
RobotOptions rendering(std::vector<std::string> cameras = RobotOptions{}.cameras) {
  RobotOptions o;
  o.render = true;
  o.cameras = std::move(cameras);
  return o;
}

TEST(Robot, FramegrabbersPublishRenderedFrames) {
  Robot r(rendering());
  auto img = r.sink("glue/framegrabber/left_wide:STATE.image", "cog.msg.Image");
  r.rt.advance(0.2);
  ASSERT_GE(img->got.size(), 5u);
  const auto* m = img->last()->as<msg::Image>();
  EXPECT_EQ(m->camera(), "left_wide");
  EXPECT_EQ(m->width(), 128u);
  EXPECT_EQ(m->data().size(), 128u * 128u * 3u);
}

// A frame is drawn on the world's render thread and delivered frame_latency after the
// moment it shows; its t is that moment. A latency of a frame period or more is refused.
TEST(Robot, FramesComeFrameLatencyAfterTheirMoment) {
  for (double latency : {0.0, 0.02}) {
    RobotOptions o = rendering({"right_wide"});
    o.frame_latency_s = latency;
    Robot r(o);
    auto img = r.sink("glue/framegrabber/right_wide:STATE.image", "cog.msg.Image");
    r.rt.advance(0.3);
    ASSERT_GE(img->got.size(), 7u) << latency;
    for (const auto& [received, p] : img->got) EXPECT_NEAR(received - p.as<msg::Image>()->t(), latency, 1e-6);
    // The last frame delivered by 0.3 s: frame 9 (t = 0.3 s) at once, frame 8 20 ms late.
    EXPECT_NEAR(img->got.back().second.as<msg::Image>()->t(), (latency > 0 ? 8 : 9) / 30.0, 1.5e-3) << latency;
  }
  RobotOptions bad = rendering({"right_wide"});
  bad.frame_latency_s = 1.0 / 30.0;
  actors::Runtime rt(det(), kinds());
  try {
    boot_body(rt, bad);
    FAIL() << "accepted a latency of a whole frame";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame_latency"), std::string::npos) << e.what();
  }
}

TEST(Robot, RendersOnlyTheCamerasAsked) {
  Robot r(rendering({"right_wide"}));
  auto img = r.sink("glue/framegrabber/right_wide:STATE.image", "cog.msg.Image");
  r.rt.advance(0.2);
  EXPECT_GE(img->got.size(), 5u);
  EXPECT_NE(r.info("sim/world").status().find("rendering 1 cameras"), std::string::npos) << r.info("sim/world").status();
  {
    auto lk = r.world->lock();
    EXPECT_LT(r.world->frame_number(camera_index("left_wide")), 0);  // never rendered
    EXPECT_GE(r.world->frame_number(camera_index("right_wide")), 5);
  }
  const auto ls = r.rt.ls();
  for (const auto& m : ls.modules()) EXPECT_NE(m.spec().name(), "glue/framegrabber/left_wide");
}

TEST(Robot, ClosedEyesRenderNothingUntilOpened) {
  Robot r(rendering({"left_wide"}));
  auto img = r.sink("glue/framegrabber/left_wide:STATE.image", "cog.msg.Image");
  {
    auto lk = r.world->lock();
    r.world->set_cameras_on(false);
  }
  r.rt.advance(0.2);
  EXPECT_EQ(img->got.size(), 0u);
  {
    auto lk = r.world->lock();
    EXPECT_LT(r.world->frame_number(camera_index("left_wide")), 0);
    r.world->set_cameras_on(true);
  }
  r.rt.advance(0.2);
  EXPECT_GE(img->got.size(), 5u);
}

// CTL.cameras, the port a lesson closes the eyes with: 0 renders nothing, 1 again.
TEST(Robot, TheCamerasPortClosesAndOpensTheEyes) {
  Robot r(rendering({"left_wide"}));
  auto img = r.sink("glue/framegrabber/left_wide:STATE.image", "cog.msg.Image");
  auto eyes = std::make_shared<Source>();
  double open = 0;
  eyes->make = [&](double t) -> std::optional<Payload> { return vec(t, {open}); };
  r.rt.services().put("eyes", eyes);
  ok(r.rt.spawn("test/source", "eyes", {{"channel", "eyes"}, {"rate", "10"}}));
  ok(r.rt.connect("eyes:OUT", "sim/world:CTL.cameras"));
  r.rt.advance(0.3);
  const auto closed = img->got.size();
  r.rt.advance(0.3);
  EXPECT_EQ(img->got.size(), closed) << "frames while the eyes are closed";
  open = 1;
  r.rt.advance(0.3);
  EXPECT_GE(img->got.size(), closed + 5);
}

// The placement rule of the MuJoCo instance: glue spawns only where sim/world runs (or
// its SimWorld is); elsewhere it is refused naming sim/world, and nothing changes.
TEST(Robot, GlueIsRefusedOnANodeWithoutTheSimulatedBody) {
  actors::Runtime rt(det(), kinds());
  const auto r = rt.spawn("glue/mei", "glue/mei");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("glue/mei (glue/mei) must run on the node of sim/world"), std::string::npos) << r.error();
  EXPECT_EQ(rt.ls().modules_size(), 0);
  ok(rt.spawn("sim/world", "sim/world"));
  ok(rt.spawn("glue/mei", "glue/mei"));
  rt.advance(0.05);
  EXPECT_NE(sim_world(rt), nullptr);  // sim/world made it
}

TEST(Robot, ASimResetByMuJoCoShowsInTheWorldsStatus) {
  Robot r;
  r.rt.advance(0.05);
  EXPECT_EQ(r.info("sim/world").status().find("UNSTABLE"), std::string::npos);
  {
    auto lk = r.world->lock();
    r.world->sim().data->qvel[0] = 1e12;  // beyond mjMAXVAL: MuJoCo resets the sim
  }
  r.rt.advance(0.05);
  EXPECT_NE(r.info("sim/world").status().find("UNSTABLE: MuJoCo reset the sim 1 times"), std::string::npos)
      << r.info("sim/world").status();
}

TEST(Robot, UnknownOrNoCamerasAreRefusedAndNothingIsLeft) {
  for (const std::vector<std::string>& cams : {std::vector<std::string>{"right_wide", "third_eye"}, std::vector<std::string>{}}) {
    actors::Runtime rt(det(), kinds());
    try {
      boot_body(rt, rendering(cams));
      FAIL() << "accepted cameras " << cams.size();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(cams.empty() ? "camera" : "third_eye"), std::string::npos) << e.what();
    }
    EXPECT_EQ(rt.ls().modules_size(), 0);
    EXPECT_THROW(sim_world(rt), InputError);
  }
}

TEST(Robot, SimTimeFollowsRobotTimeAtCoarseTicks) {
  Robot r;
  r.rt.advance(0.5, 0.1);  // 100 ms ticks: the world catches up 100 steps at a time
  auto lk = r.world->lock();
  EXPECT_NEAR(sim_time(r.world->sim()), r.rt.now(), 1e-9);
}

TEST(Robot, BootTwiceOrWithoutKindsIsRefused) {
  Robot r;
  EXPECT_THROW(boot_body(r.rt, {}), InputError);
  actors::KindRegistry empty;
  actors::Runtime bare(det(), empty);
  EXPECT_THROW(sim_world(bare), InputError);
  try {
    boot_body(bare, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sim/world"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sim_world(bare), InputError);  // nothing left behind
  EXPECT_EQ(bare.ls().modules_size(), 0);
}

}  // namespace
}  // namespace cog::devices
