// motor/msprings and motor/jlimits as modules in a deterministic Runtime, fed through
// real ports by test sources (the simulated body is tested in devices/modules).
#include <gtest/gtest.h>

#include <cmath>

#include "actors/runtime.hpp"
#include "meso/cog_body.hpp"
#include "meso/modules/meso_kinds.hpp"
#include "meso/modules/testing_kinds.hpp"
#include "messages/payloads.pb.h"

namespace cog::meso {
namespace {
using actors::Payload;
using testing::Sink;
using testing::Source;

const actors::KindRegistry& kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    register_meso_kinds(r);
    testing::register_testing_kinds(r);
    return r;
  }();
  return reg;
}

actors::RuntimeOptions det() {
  actors::RuntimeOptions o;
  o.deterministic = true;
  o.node_name = "meso";
  return o;
}

Payload vec(double t, std::vector<double> v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return actors::make_payload(std::move(m));
}

Payload masked(double t, std::uint64_t mask, double v, double k) {
  msg::MaskedCommand m;
  m.set_t(t);
  m.set_mask(mask);
  for (int i = 0; i < kCogMuscles; ++i) {
    m.add_velocity(v);
    m.add_stiffness(k);
  }
  return actors::make_payload(std::move(m));
}

// A test body: pots and torso sources (500 Hz), a command source (50 Hz), sinks.
struct Rig {
  actors::Runtime rt{det(), kinds()};
  std::shared_ptr<Source> pots = std::make_shared<Source>(), torso = std::make_shared<Source>(),
                          cmd = std::make_shared<Source>();
  std::vector<double> theta = std::vector<double>(kCogJoints, 0.0);  // the posture the sources report

  explicit Rig(std::map<std::string, std::string> msprings_params = {}, bool jlimits = false) {
    rt.services().put("pots", pots);
    rt.services().put("torso", torso);
    rt.services().put("cmd", cmd);
    pots->make = [this](double t) { return vec(t, {theta.begin(), theta.begin() + 14}); };
    torso->make = [this](double t) { return vec(t, {theta.begin() + 14, theta.end()}); };
    ok(rt.spawn("test/source", "pots", {{"channel", "pots"}, {"dim", "14"}, {"rate", "500"}}));
    ok(rt.spawn("test/source", "torso", {{"channel", "torso"}, {"dim", "3"}, {"rate", "500"}}));
    ok(rt.spawn("test/source", "cmd", {{"channel", "cmd"}, {"type", "cog.msg.MaskedCommand"}, {"rate", "50"}}));
    const std::string m = jlimits ? "motor/jlimits" : "motor/msprings";
    ok(rt.spawn(m, m, msprings_params));
    ok(rt.connect("pots:OUT", m + ":STATE.theta"));
    ok(rt.connect("torso:OUT", m + ":STATE.torso"));
    if (!jlimits) ok(rt.connect("cmd:OUT", m + ":VEL.muscles"));
  }
  std::shared_ptr<Sink> sink(const std::string& ref, int dim) {
    auto s = std::make_shared<Sink>();
    const std::string name = "sink" + std::to_string(n_sinks_++);
    rt.services().put(name, s);
    ok(rt.spawn("test/sink", name, {{"channel", name}, {"dim", std::to_string(dim)}}));
    ok(rt.connect(ref, name + ":IN"));
    return s;
  }
  msg::ModuleInfo info(const std::string& name) {
    const auto ls = rt.ls();
    for (const auto& m : ls.modules())
      if (m.spec().name() == name) return m;
    ADD_FAILURE() << "no module " << name;
    return {};
  }
  static void ok(const msg::ControlReply& r) { ASSERT_TRUE(r.ok()) << r.error(); }
  int n_sinks_ = 0;
};

double last(const Sink& s, int i) {
  const auto* v = s.last() ? s.last()->as<msg::Vector>() : nullptr;
  return v && v->v_size() > i ? v->v(i) : NAN;
}

const int kEl = 3, kElbow = 3;

TEST(MspringsModule, ElbowCommandGivesSpringTorqueThenGoesLimpOnSilence) {
  Rig rig(std::map<std::string, std::string>{{"torso_k", "0"}});
  rig.theta[kElbow] = 0.3;
  rig.theta[12] = 0.2;  // r_thumb
  auto tau = rig.sink("motor/msprings:STATE.torque", 17);
  auto arm = rig.sink("motor/msprings:STATE.arm", 6);
  auto hand = rig.sink("motor/msprings:STATE.hand", 2);
  rig.rt.advance(0.1);
  EXPECT_EQ(last(*tau, kElbow), 0.0);  // limp before any command
  EXPECT_NEAR(arm->got.size(), 5, 1);  // 50 Hz
  EXPECT_EQ(last(*arm, kElbow), 0.3);
  EXPECT_EQ(last(*hand, 0), 0.0);  // r_paddle
  EXPECT_EQ(last(*hand, 1), 0.2);  // r_thumb
  rig.cmd->make = [](double t) { return masked(t, 1u << kEl, -0.5, 10.0); };  // shorten El: flex less
  rig.rt.advance(1.0);
  // l0 fell about 0.5 units below l = 0.3: the spring pulls the elbow toward straight.
  const double commanded = last(*tau, kElbow);
  EXPECT_LT(commanded, -3.0);
  EXPECT_GT(commanded, -10.0);
  EXPECT_EQ(last(*tau, 0), 0.0);
  rig.cmd->make = nullptr;  // silence: below 5 Hz, the muscle ramps limp (τ 0.5 s)
  rig.rt.advance(2.5);
  EXPECT_LT(std::abs(last(*tau, kElbow)), 0.02 * std::abs(commanded));
  EXPECT_NE(rig.info("motor/msprings").status().find("accepted=50"), std::string::npos)
      << rig.info("motor/msprings").status();
}

TEST(MspringsModule, SkeletalModelSwitchesAtRunTimeWithoutATorqueJump) {
  Rig rig({{"torso_k", "0"}, {"hold", "1"}});
  rig.theta[kElbow] = 0.6;
  auto coup = std::make_shared<Source>();
  rig.rt.services().put("coup", coup);
  Rig::ok(rig.rt.spawn("test/source", "coup", {{"channel", "coup"}, {"dim", "1"}, {"rate", "10"}}));
  Rig::ok(rig.rt.connect("coup:OUT", "motor/msprings:CTL.coupling"));
  auto tau = rig.sink("motor/msprings:STATE.torque", 17);
  rig.cmd->make = [](double t) { return masked(t, 1u << kEl, t < 0.5 ? -0.5 : 0.0, 10.0); };
  rig.rt.advance(1.0);
  const double before = last(*tau, kElbow);
  ASSERT_LT(before, -1.0);
  EXPECT_NE(rig.info("motor/msprings").status().find("coupling=simple"), std::string::npos);
  coup->make = [](double t) { return vec(t, {1.0}); };
  rig.rt.advance(0.2);
  EXPECT_NE(rig.info("motor/msprings").status().find("coupling=complex"), std::string::npos)
      << rig.info("motor/msprings").status();
  // The deflection is kept: the elbow torque changes only by the models' moment arms.
  EXPECT_LT(std::abs(last(*tau, kElbow) - before), 0.5 * std::abs(before));
  EXPECT_LT(last(*tau, kElbow), 0.0);
  coup->make = [](double t) { return vec(t, {0.5}); };  // neither model: refused, counted
  rig.rt.advance(0.2);
  EXPECT_NE(rig.info("motor/msprings").status().find("CTL.coupling takes 0"), std::string::npos);
  EXPECT_NE(rig.info("motor/msprings").status().find("coupling=complex"), std::string::npos);
}

TEST(MspringsModule, HoldKeepsTheElbowSpringWhenTheStreamStops) {
  Rig rig({{"torso_k", "0"}, {"hold", "1"}});
  rig.theta[kElbow] = 0.3;
  auto tau = rig.sink("motor/msprings:STATE.torque", 17);
  rig.cmd->make = [](double t) { return masked(t, 1u << kEl, -0.5, 10.0); };
  rig.rt.advance(1.0);
  rig.cmd->make = nullptr;
  rig.rt.advance(0.3);
  const double held = last(*tau, kElbow);
  rig.rt.advance(2.0);
  EXPECT_LT(held, -3.0);
  EXPECT_NEAR(last(*tau, kElbow), held, 0.01 * std::abs(held));
}

TEST(MspringsModule, BadCommandsAreRefusedCountedAndChangeNothing) {
  Rig rig(std::map<std::string, std::string>{{"torso_k", "0"}});
  rig.theta[kElbow] = 0.3;
  auto tau = rig.sink("motor/msprings:STATE.torque", 17);
  int n = 0;
  rig.cmd->make = [&n](double t) -> std::optional<Payload> {
    switch (n++ % 4) {
      case 0: return masked(t, 1u << kEl, NAN, 10.0);
      case 1: return masked(t, 1u << kEl, -0.5, INFINITY);
      case 2: return masked(t, 1u << kEl, -0.5, 1e4);  // K out of range
      default: {
        msg::MaskedCommand m;  // wrong sizes
        m.set_t(t);
        m.set_mask(1u << kEl);
        m.add_velocity(-0.5);
        m.add_stiffness(10);
        return actors::make_payload(std::move(m));
      }
    }
  };
  rig.rt.advance(1.0);
  EXPECT_EQ(last(*tau, kElbow), 0.0);  // El never woke
  const auto st = rig.info("motor/msprings").status();
  EXPECT_NE(st.find("accepted=0 rejected="), std::string::npos) << st;
  EXPECT_GE(std::stoi(st.substr(st.find("rejected=") + 9)), 48) << st;  // 50 sent; status at 50 Hz
  EXPECT_NE(st.find("masked command"), std::string::npos) << st;
}

TEST(MspringsModule, TonicTorsoPushesALeanBackAndBadParamsAreRefused) {
  Rig rig;
  rig.theta[14] = 0.1;  // hip_a leaning forward
  auto tau = rig.sink("motor/msprings:STATE.torque", 17);
  rig.rt.advance(2.0);
  EXPECT_LT(last(*tau, 14), -8.0);  // ≈ −K·0.1 with K → 100
  for (auto bad : std::vector<std::map<std::string, std::string>>{
           {{"torso_k", "1000"}}, {{"hold", "2"}}, {{"rate", "NaN"}}, {{"complex", "yes"}}, {{"torso_p_avail", "-1"}}}) {
    auto r = rig.rt.spawn("motor/msprings", "bad", bad);
    EXPECT_FALSE(r.ok()) << bad.begin()->first;
  }
}

TEST(JlimitsModule, LearnedLimitsSurviveAKill) {
  Rig rig({}, true);
  auto limits = rig.sink("motor/jlimits:STATE.limits", 34);
  auto pain = rig.sink("motor/jlimits:STATE.pain", 17);
  rig.pots->make = [&rig](double t) {
    std::vector<double> v(rig.theta.begin(), rig.theta.begin() + 14);
    v[kElbow] = 0.75 + 0.75 * std::sin(2 * M_PI * t);  // sweeps 0 .. 1.5 rad each second
    return vec(t, v);
  };
  rig.rt.advance(1.5);
  ASSERT_NEAR(last(*limits, kElbow), 0.0, 0.01);
  ASSERT_NEAR(last(*limits, 17 + kElbow), 1.5, 0.01);
  // Near the high limit the elbow hurts; at mid range it does not.
  rig.pots->make = [&rig](double t) {
    std::vector<double> v(rig.theta.begin(), rig.theta.begin() + 14);
    v[kElbow] = 0.75;
    return vec(t, v);
  };
  auto k = msg::ControlRequest{};
  k.set_op(msg::ControlRequest::KILL);
  k.set_module("motor/jlimits");
  ASSERT_TRUE(rig.rt.control(k).ok());
  rig.rt.advance(1.2);
  const auto info = rig.info("motor/jlimits");
  EXPECT_EQ(info.restarts(), 1u);
  EXPECT_NE(info.status().find("limits from parameter memory"), std::string::npos) << info.status();
  // After the restart it reports the range learned before the kill (not a fresh 0.75..0.75).
  EXPECT_NEAR(last(*limits, kElbow), 0.0, 0.01);
  EXPECT_NEAR(last(*limits, 17 + kElbow), 1.5, 0.01);
  EXPECT_EQ(last(*pain, kElbow), 0.0);
}

}  // namespace
}  // namespace cog::meso
