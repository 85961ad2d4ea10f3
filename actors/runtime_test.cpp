// Actor tests of the module runtime, in virtual time on CAF's test_coordinator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "actors/atoms.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/node_context.hpp"
#include "actors/payload_inspect.hpp"
#include "actors/runtime.hpp"
#include "messages/payloads.pb.h"

namespace cog::actors {
namespace {

// A body that throws when it receives a negative value (a "crash").
class FragileBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    payload_values(ctx.take(port), t, v);
    if (!v.empty() && v[0] < 0) throw std::runtime_error("fragile: negative input");
    ++count_;
    ctx.set_status("count=" + std::to_string(count_));
  }
  int count_ = 0;
};

// A body that records every inport delivery as status "n=<count> last=<value>".
class ProbeBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    const Payload& p = ctx.take(port);
    if (auto m = p.as<msg::MaskedCommand>()) {
      v.assign(m->velocity().begin(), m->velocity().end());
      v.push_back(static_cast<double>(m->mask()));
    } else {
      payload_values(p, t, v);
    }
    ++n_;
    std::string s = "n=" + std::to_string(n_) + " last=";
    for (double x : v) s += std::to_string(x) + ";";
    ctx.set_status(s);
  }
  int n_ = 0;
};

// A body that emits three copies of every input in one callback (a batch).
class TripleBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override {
    for (int i = 0; i < 3; ++i) ctx.emit(ctx.port("STATE.out"), ctx.take(port));
  }
};

// Asks for one timer at start (after 0.5 s) and counts the timers it hears in its status.
class TimerBody : public Body {
 public:
  void start(BodyContext& ctx) override { ctx.after(0.5, 7); }
  void on_timer(BodyContext& ctx, int tag) override {
    ++heard_;
    ctx.set_status("timers=" + std::to_string(heard_) + " tag=" + std::to_string(tag));
  }
  int heard_ = 0;
};

// Throws in start(): a body that can never come up.
class BrokenStartBody : public Body {
 public:
  void start(BodyContext&) override { throw std::runtime_error("broken at start"); }
};

// Spawns a signal generator and connects it to an accumulator through the node's control
// plane, as pamet's modellers do; its status counts the replies ("ok=2" when both worked).
class SpawnerBody : public Body {
 public:
  void start(BodyContext& ctx) override {
    msg::ControlRequest spawn;
    spawn.set_op(msg::ControlRequest::SPAWN);
    spawn.mutable_spec()->set_kind("signal");
    spawn.mutable_spec()->set_name("made/src");
    (*spawn.mutable_spec()->mutable_params())["shape"] = "constant";
    (*spawn.mutable_spec()->mutable_params())["rate"] = "10";
    ctx.control(spawn, 1);
    msg::ControlRequest conn;
    conn.set_op(msg::ControlRequest::CONNECT);
    auto* c = conn.mutable_connection();
    c->set_src_module("made/src");
    c->set_src_port("STATE.out");
    c->set_dst_module("acc");
    c->set_dst_port("STATE.in");
    ctx.control(conn, 2);
    msg::ControlRequest bad = conn;
    bad.mutable_connection()->set_dst_port("STATE.nope");
    ctx.control(bad, 3);
  }
  void on_reply(BodyContext& ctx, int tag, const msg::ControlReply& r) override {
    ok_ += r.ok();
    if (!r.ok()) last_error_ = std::to_string(tag) + ": " + r.error();
    ctx.set_status("ok=" + std::to_string(ok_) + " error=" + last_error_);
  }
  int ok_ = 0;
  std::string last_error_;
};

// Uses the node service "test.device"; "test/provider" makes it.
class ProviderBody : public Body {
 public:
  void start(BodyContext& ctx) override {
    if (!ctx.services().has("test.device")) ctx.services().put("test.device", std::make_shared<int>(42));
  }
};

KindRegistry& kinds() {
  static KindRegistry reg = [] {
    KindRegistry r;
    register_generic_kinds(r);
    r.add(ModuleKind{"test/spawner", "spawns and connects through the control plane",
                     [](const msg::ModuleSpec&) { return ModuleDecl{}; },
                     [](const msg::ModuleSpec&) { return std::make_unique<SpawnerBody>(); }});
    {
      ModuleKind user{"test/user", "needs test.device", [](const msg::ModuleSpec&) { return ModuleDecl{}; },
                      [](const msg::ModuleSpec&) { return std::make_unique<Body>(); }};
      user.needs = [](const msg::ModuleSpec&) { return std::string("test.device"); };
      r.add(user);
      ModuleKind provider{"test/provider", "makes test.device", [](const msg::ModuleSpec&) { return ModuleDecl{}; },
                          [](const msg::ModuleSpec&) { return std::make_unique<ProviderBody>(); }};
      provider.provides = "test.device";
      r.add(provider);
    }
    r.add(ModuleKind{"test/timer", "one after() timer per start",
                     [](const msg::ModuleSpec&) { return ModuleDecl{}; },
                     [](const msg::ModuleSpec&) { return std::make_unique<TimerBody>(); }});
    r.add(ModuleKind{"test/broken", "throws in start()",
                     [](const msg::ModuleSpec&) { return ModuleDecl{}; },
                     [](const msg::ModuleSpec&) { return std::make_unique<BrokenStartBody>(); }});
    r.add(ModuleKind{"test/fragile", "throws on negative input",
                     [](const msg::ModuleSpec&) {
                       ModuleDecl d;
                       d.ports.push_back(inport("STATE.in", vector_type(0)));
                       return d;
                     },
                     [](const msg::ModuleSpec&) { return std::make_unique<FragileBody>(); }});
    r.add(ModuleKind{"test/triple", "emits three copies of each input in one callback",
                     [](const msg::ModuleSpec&) {
                       ModuleDecl d;
                       d.ports.push_back(inport("STATE.in", vector_type(0)));
                       d.ports.push_back(outport("STATE.out", vector_type(0)));
                       return d;
                     },
                     [](const msg::ModuleSpec&) { return std::make_unique<TripleBody>(); }});
    r.add(ModuleKind{"test/probe", "reports what arrives",
                     [](const msg::ModuleSpec& s) {
                       ModuleDecl d;
                       const auto arb = param_string(s, "arb", "");
                       const auto type = param_string(s, "type", "cog.msg.Vector");
                       std::vector<std::pair<std::string, std::string>> ap;
                       for (auto& [k, v] : s.params())
                         if (k.rfind("arb.", 0) == 0) ap.emplace_back(k.substr(4), v);
                       d.ports.push_back(inport("STATE.in", type_of(type, 0), arb, ap));
                       return d;
                     },
                     [](const msg::ModuleSpec&) { return std::make_unique<ProbeBody>(); }});
    return r;
  }();
  return reg;
}

RuntimeOptions det(std::uint64_t seed = 1, bool digest = false) {
  RuntimeOptions o;
  o.node_name = "test";
  o.seed = seed;
  o.deterministic = true;
  o.digest = digest;
  return o;
}

const msg::ModuleInfo* find(const msg::ControlReply& ls, const std::string& name) {
  for (const auto& m : ls.modules())
    if (m.spec().name() == name) return &m;
  return nullptr;
}

// A copy of one module's record from `cog sok ls` (empty record if absent).
msg::ModuleInfo info(Runtime& rt, const std::string& name) {
  auto ls = rt.ls();
  auto m = find(ls, name);
  EXPECT_NE(m, nullptr) << name;
  return m ? *m : msg::ModuleInfo{};
}

double sum_of(const msg::ControlReply& ls, const std::string& name) {
  auto m = find(ls, name);
  EXPECT_NE(m, nullptr);
  if (!m) return NAN;
  return std::stod(m->status().substr(m->status().find('=') + 1));
}

msg::ControlRequest op(msg::ControlRequest::Op o, const std::string& module) {
  msg::ControlRequest r;
  r.set_op(o);
  r.set_module(module);
  return r;
}

TEST(Runtime, DataFlowsThroughAConnection) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"amp", "2"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  auto c = rt.connect("src:STATE.out", "acc:STATE.in");
  ASSERT_TRUE(c.ok()) << c.error();
  rt.advance(1.0);
  // 10 Hz for 1 s: ten ticks of 2.0 each.
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), 20.0);
}

TEST(Runtime, MismatchedTypesAreRefusedNamingBoth) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"dim", "3"}}).ok());
  ASSERT_TRUE(rt.spawn("age", "age").ok());
  auto r = rt.connect("src:STATE.out", "age:CTL.adjust");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().find("cog.msg.Vector[3]"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("cog.msg.Vector[1]"), std::string::npos) << r.error();
  ASSERT_TRUE(rt.spawn("test/probe", "mc", {{"type", "cog.msg.MaskedCommand"}}).ok());
  r = rt.connect("src:STATE.out", "mc:STATE.in");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().find("cog.msg.MaskedCommand"), std::string::npos) << r.error();
  // Nothing was connected.
  auto all = rt.ls();
  for (const auto& m : all.modules()) EXPECT_EQ(m.connections_size(), 0) << m.spec().name();
  // Unknown ports, modules and kinds are refused with their names.
  EXPECT_NE(rt.connect("src:STATE.nope", "age:CTL.adjust").error().find("no outport 'STATE.nope'"),
            std::string::npos);
  EXPECT_NE(rt.connect("ghost:STATE.out", "age:CTL.adjust").error().find("unknown module 'ghost'"),
            std::string::npos);
  auto k = rt.spawn("no-such-kind", "x");
  EXPECT_FALSE(k.ok());
  EXPECT_NE(k.error().find("unknown module kind 'no-such-kind'"), std::string::npos);
  EXPECT_FALSE(rt.spawn("signal", "src").ok());  // duplicate name
  EXPECT_FALSE(rt.spawn("signal", "bad", {{"rate", "NaN"}}).ok());
  EXPECT_THROW(rt.connect("nocolon", "age:CTL.adjust"), InputError);
  EXPECT_EQ(rt.ls().modules_size(), 3);
}

TEST(Runtime, ABatchOfEmissionsArrivesWhole) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("test/triple", "x3").ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc2").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "x3:STATE.in").ok());
  ASSERT_TRUE(rt.connect("x3:STATE.out", "acc:STATE.in").ok());
  ASSERT_TRUE(rt.connect("x3:STATE.out", "acc2:STATE.in").ok());
  rt.advance(1.0);
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), 30.0);  // 10 inputs × 3 copies each
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc2"), 30.0);
}

TEST(Runtime, OutportFansOutToEveryConnection) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "20"}}).ok());
  for (auto n : {"a", "b", "c"}) {
    ASSERT_TRUE(rt.spawn("accumulator", n).ok());
    ASSERT_TRUE(rt.connect("src:STATE.out", std::string(n) + ":STATE.in").ok());
  }
  rt.advance(0.5);
  auto ls = rt.ls();
  for (auto n : {"a", "b", "c"}) EXPECT_DOUBLE_EQ(sum_of(ls, n), 10.0) << n;
}

TEST(Runtime, BodyKillKeepsConnectionsAndParameterMemory) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.spawn("accumulator", "down").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  ASSERT_TRUE(rt.connect("acc:STATE.sum", "down:STATE.in").ok());
  rt.advance(1.0);
  auto before = rt.ls();
  const auto* acc0 = find(before, "acc");
  ASSERT_EQ(acc0->restarts(), 0u);
  EXPECT_DOUBLE_EQ(sum_of(before, "acc"), 10.0);
  auto k = rt.control(op(msg::ControlRequest::KILL, "acc"));
  ASSERT_TRUE(k.ok()) << k.error();
  rt.run();
  auto after = rt.ls();
  const auto* acc1 = find(after, "acc");
  EXPECT_EQ(acc1->restarts(), 1u);
  EXPECT_EQ(acc1->state(), "running");
  ASSERT_EQ(acc1->connections_size(), acc0->connections_size());
  for (int i = 0; i < acc0->connections_size(); ++i)
    EXPECT_EQ(acc1->connections(i).SerializeAsString(), acc0->connections(i).SerializeAsString());
  rt.advance(1.0);
  // The sum carried on from parameter memory: 10 + 10, and the downstream still hears it.
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), 20.0);
  EXPECT_GT(sum_of(rt.ls(), "down"), sum_of(before, "down"));
}

TEST(Runtime, CrashingBodyIsRespawnedAndIntensityLimitsRestarts) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "square"}, {"freq", "1"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("test/fragile", "frag").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "frag:STATE.in").ok());
  rt.advance(0.45);  // square is +1 for the first half second: no crash
  EXPECT_EQ(info(rt, "frag").restarts(), 0u);
  rt.advance(0.5);  // negative half: a crash on every message, each respawned
  auto m = info(rt, "frag");
  EXPECT_GE(m.restarts(), 4u);
  EXPECT_NE(m.last_exit().find("body crashed: fragile: negative input"), std::string::npos) << m.last_exit();
  rt.advance(5.0);  // at most restart_max (20) restarts in 10 s, then "failed"
  m = info(rt, "frag");
  EXPECT_EQ(m.state(), "failed");
  EXPECT_EQ(m.restarts(), 20u);
}

// Bodies run inside their shells: a killed body's loop and timers must not reach the
// body that replaces it (ticks carry a generation, timers the body's incarnation).
TEST(Runtime, ARespawnedBodyHearsNoneOfTheKilledBodysTicksOrTimers) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  ASSERT_TRUE(rt.spawn("test/timer", "tim").ok());
  rt.advance(0.25);
  ASSERT_TRUE(rt.control(op(msg::ControlRequest::KILL, "src")).ok());
  ASSERT_TRUE(rt.control(op(msg::ControlRequest::KILL, "tim")).ok());  // its timer was due at 0.5 s
  rt.run();
  EXPECT_EQ(info(rt, "src").restarts(), 1u);
  const double at_kill = sum_of(rt.ls(), "acc");
  rt.advance(1.0);
  // One loop at 10 Hz, not two.
  EXPECT_NEAR(sum_of(rt.ls(), "acc") - at_kill, 10.0, 1.0);
  // At 1.25 s only the new body's timer (due 0.75 s) has fired.
  EXPECT_EQ(info(rt, "tim").status(), "timers=1 tag=7");
}

// A body that throws in start() is respawned until the restart intensity gives up; the
// shell stays up and answers.
TEST(Runtime, ABodyThatCannotStartEndsFailed) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("test/broken", "b").ok());
  rt.run();
  auto m = info(rt, "b");
  EXPECT_EQ(m.state(), "failed");
  EXPECT_EQ(m.restarts(), 20u);
  EXPECT_NE(m.last_exit().find("body crashed: broken at start"), std::string::npos) << m.last_exit();
  // The reason is its status too (sok ls, sok tree), not only a field few tools print.
  EXPECT_EQ(m.status(), "failed after 20 restarts in 10 s: body crashed: broken at start");
  EXPECT_FALSE(rt.control(op(msg::ControlRequest::KILL, "b")).ok());  // nothing to kill
}

// A body spawns and connects modules through the node's control plane: what it makes is a
// module like any other (listed, fed by its connection), and a refused request comes back
// to it as an error reply.
TEST(Runtime, ABodySpawnsAndConnectsThroughTheControlPlane) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.spawn("test/spawner", "sp").ok());
  rt.advance(1.0, 0.01);
  EXPECT_EQ(info(rt, "sp").status(), "ok=2 error=3: acc has no inport 'STATE.nope' (inports: STATE.in)");
  EXPECT_EQ(info(rt, "made/src").spec().kind(), "signal");
  EXPECT_GT(sum_of(rt.ls(), "acc"), 5.0);  // ~10 samples of 1.0 arrived through the new connection
}

// FIND lists modules under a name prefix from the node's table, with their parameter
// memory when asked.
TEST(Runtime, FindListsModulesByPrefixWithParameterMemory) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "a/src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "a/acc").ok());
  ASSERT_TRUE(rt.spawn("accumulator", "b/acc").ok());
  ASSERT_TRUE(rt.connect("a/src:STATE.out", "a/acc:STATE.in").ok());
  rt.advance(1.0, 0.01);
  auto find_req = op(msg::ControlRequest::FIND, "a/");
  auto r = rt.control(find_req);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.modules_size(), 2);
  EXPECT_EQ(r.modules(0).spec().name(), "a/acc");
  EXPECT_EQ(r.modules(1).spec().name(), "a/src");
  EXPECT_TRUE(r.modules(0).param_memory().empty());  // not asked for
  EXPECT_GT(r.modules(0).param_bytes(), 0u);
  find_req.set_with_params(true);
  r = rt.control(find_req);
  double sum = 0;
  ASSERT_EQ(r.modules(0).param_memory().size(), sizeof sum);  // the accumulator keeps its sum there
  std::memcpy(&sum, r.modules(0).param_memory().data(), sizeof sum);
  EXPECT_GT(sum, 5.0);
  EXPECT_EQ(rt.control(op(msg::ControlRequest::FIND, "")).modules_size(), 3);
  EXPECT_EQ(rt.control(op(msg::ControlRequest::FIND, "zz")).modules_size(), 0);
}

// FIND's known_params: memory the asker already holds (by version) is left out until the
// module writes it again; a version it does not hold is sent whole.
TEST(Runtime, FindLeavesOutParameterMemoryTheAskerHolds) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  rt.advance(1.0, 0.01);
  auto req = op(msg::ControlRequest::FIND, "acc");
  req.set_with_params(true);
  const auto first = rt.control(req);
  ASSERT_EQ(first.modules_size(), 1);
  const auto v1 = first.modules(0).param_version();
  EXPECT_NE(v1, 0u);
  EXPECT_FALSE(first.modules(0).param_memory().empty());
  (*req.mutable_known_params())["acc"] = v1;
  const auto same = rt.control(req);  // no time passed: nothing written since
  EXPECT_TRUE(same.modules(0).param_memory_unchanged());
  EXPECT_TRUE(same.modules(0).param_memory().empty());
  EXPECT_EQ(same.modules(0).param_version(), v1);
  EXPECT_EQ(same.modules(0).param_bytes(), first.modules(0).param_bytes());
  rt.advance(1.0, 0.01);  // the accumulator saved a new sum
  const auto later = rt.control(req);
  EXPECT_NE(later.modules(0).param_version(), v1);
  EXPECT_FALSE(later.modules(0).param_memory_unchanged());
  EXPECT_NE(later.modules(0).param_memory(), first.modules(0).param_memory());
  (*req.mutable_known_params())["acc"] = v1 + 12345;  // a version it never had
  EXPECT_FALSE(rt.control(req).modules(0).param_memory().empty());
}

// The placement rule of a node-local device: a kind that needs a node service spawns only
// where the service is or a module that provides it runs; the refusal says so and changes
// nothing.
TEST(Runtime, AKindThatNeedsANodeServiceSpawnsOnlyBesideItsProvider) {
  Runtime rt(det(), kinds());
  const auto refused = rt.spawn("test/user", "u");
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("u (test/user) must run on the node of test/provider"), std::string::npos)
      << refused.error();
  EXPECT_EQ(rt.ls().modules_size(), 0);
  ASSERT_TRUE(rt.spawn("test/provider", "p").ok());
  EXPECT_TRUE(rt.spawn("test/user", "u").ok());
  rt.run();
  EXPECT_TRUE(rt.services().has("test.device"));
}

TEST(Runtime, SuspendStopsTheLoopAndResumeRestartsIt) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  rt.advance(1.0);
  ASSERT_TRUE(rt.control(op(msg::ControlRequest::SUSPEND, "src")).ok());
  EXPECT_EQ(info(rt, "src").state(), "suspended");
  rt.advance(1.0);
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), 10.0);
  ASSERT_TRUE(rt.control(op(msg::ControlRequest::RESUME, "src")).ok());
  rt.advance(1.0);
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), 20.0);
  EXPECT_EQ(info(rt, "src").state(), "running");
}

TEST(Runtime, HeldBodyStaysDownUntilResumedOrTimeRunsOut) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  auto kill = op(msg::ControlRequest::KILL, "src");
  kill.set_hold(true);
  kill.set_hold_for_s(2.0);
  ASSERT_TRUE(rt.control(kill).ok());
  rt.advance(1.0);
  EXPECT_EQ(info(rt, "src").state(), "held");
  EXPECT_EQ(info(rt, "acc").status(), "sum=");  // outport silent
  rt.advance(2.0);                                    // hold ran out at 2 s
  EXPECT_EQ(info(rt, "src").state(), "running");
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), 10.0);
  EXPECT_EQ(info(rt, "src").connections_size(), 1);
}

// control_fuzz found these: a hold or a period beyond the actor clock's range overflowed
// its conversion to clock ticks (undefined; a message due in the past).
TEST(Runtime, HoldBeyondTheClockIsRefusedAndChangesNothing) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  for (double s : {2.5e189, -1.0, std::nan("")}) {
    auto kill = op(msg::ControlRequest::KILL, "src");
    kill.set_hold(true);
    kill.set_hold_for_s(s);
    const auto r = rt.control(kill);
    EXPECT_FALSE(r.ok()) << s;
    EXPECT_NE(r.error().find("hold"), std::string::npos) << r.error();
  }
  rt.advance(1.0);
  EXPECT_EQ(info(rt, "src").state(), "running");
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), 10.0);
}

TEST(NodeContext, ClockDurationStaysWithinTheClock) {
  NodeContext ctx;
  using D = caf::actor_clock::duration_type;
  EXPECT_EQ(ctx.clock_duration(1.5), std::chrono::duration_cast<D>(std::chrono::milliseconds(1500)));
  const auto most = std::chrono::duration_cast<D>(std::chrono::duration<double>(kMaxDelayS));
  EXPECT_EQ(ctx.clock_duration(1e300), most);
  EXPECT_EQ(ctx.clock_duration(HUGE_VAL), most);
  EXPECT_EQ(ctx.clock_duration(-1.0), D{0});
  EXPECT_EQ(ctx.clock_duration(std::nan("")), D{0});
  ctx.clock.set_scale(1e-12, 0.0);  // a robot far slower than the clock
  EXPECT_EQ(ctx.clock_duration(1.0), most);
}

msg::ControlRequest clock_req(double scale, msg::ControlRequest::ClockRun run) {
  msg::ControlRequest r;
  r.set_op(msg::ControlRequest::CLOCK);
  r.set_time_scale(scale);
  r.set_clock_run(run);
  return r;
}

// `cog sok clock`: paused, robot time stands still and no module's loop steps; run again,
// it goes on from there; a new scale runs it that much faster than the clock.
TEST(Runtime, TheClockPausesRunsAndChangesScale) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  rt.advance(1.0);
  const double t1 = rt.now(), s1 = sum_of(rt.ls(), "acc");
  EXPECT_GT(s1, 0);
  auto r = rt.control(clock_req(0, msg::ControlRequest::CLOCK_PAUSE));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r.paused());
  EXPECT_NE(r.text().find("paused"), std::string::npos) << r.text();
  rt.advance(2.0);  // clock seconds
  EXPECT_DOUBLE_EQ(rt.now(), t1);
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), s1);
  r = rt.control(clock_req(0, msg::ControlRequest::CLOCK_RUN));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_FALSE(r.paused());
  rt.advance(1.0);
  EXPECT_NEAR(rt.now(), t1 + 1.0, 1e-9);
  const double s2 = sum_of(rt.ls(), "acc");
  EXPECT_GT(s2, s1);
  r = rt.control(clock_req(4.0, msg::ControlRequest::CLOCK_KEEP));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_DOUBLE_EQ(r.time_scale(), 4.0);
  rt.advance(1.0);
  EXPECT_NEAR(rt.now(), t1 + 5.0, 1e-6);
  EXPECT_NEAR(sum_of(rt.ls(), "acc") - s2, 4 * (s2 - s1), 2 * (s2 - s1) / 10 + 1e-9);  // 40 ticks against 10
}

TEST(Runtime, ABadTimeScaleIsRefusedAndChangesNothing) {
  Runtime rt(det(), kinds());
  rt.advance(1.0);
  for (double k : {-1.0, 1000.0, std::nan("")}) {
    const auto r = rt.control(clock_req(k, msg::ControlRequest::CLOCK_PAUSE));
    EXPECT_FALSE(r.ok()) << k;
    EXPECT_NE(r.error().find("the time scale must be in (0, 100]"), std::string::npos) << r.error();
  }
  const auto r = rt.control(clock_req(0, msg::ControlRequest::CLOCK_KEEP));
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r.time_scale(), 1.0);
  EXPECT_FALSE(r.paused());
  EXPECT_NEAR(r.robot_time_s(), 1.0, 1e-9);
}

TEST(Runtime, PeriodBeyondTheClockSaturates) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "1e-300"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  rt.advance(1.0);
  EXPECT_EQ(info(rt, "acc").status(), "sum=");  // its next tick is ~31 years away
}

TEST(Runtime, ExitRemovesTheModuleAndItsRoutes) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  ASSERT_TRUE(rt.control(op(msg::ControlRequest::EXIT, "acc")).ok());
  rt.advance(0.5);
  EXPECT_EQ(rt.ls().modules_size(), 1);
  msg::ControlRequest d;
  d.set_op(msg::ControlRequest::DISCONNECT);
  d.mutable_connection()->set_src_module("src");
  d.mutable_connection()->set_src_port("STATE.out");
  d.mutable_connection()->set_dst_module("acc");
  d.mutable_connection()->set_dst_port("STATE.in");
  EXPECT_FALSE(rt.control(d).ok());
}

TEST(Runtime, DisconnectStopsTheStream) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  EXPECT_FALSE(rt.connect("src:STATE.out", "acc:STATE.in").ok());  // already connected
  rt.advance(1.0);
  msg::ControlRequest d;
  d.set_op(msg::ControlRequest::DISCONNECT);
  *d.mutable_connection() = info(rt, "src").connections(0);
  ASSERT_TRUE(rt.control(d).ok());
  rt.advance(1.0);
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), 10.0);
  EXPECT_EQ(info(rt, "acc").connections_size(), 0);
}

TEST(Runtime, ArbitratorRunsInTheShellOnTheRealPath) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "a", {{"shape", "constant"}, {"amp", "1"}, {"rate", "50"}}).ok());
  ASSERT_TRUE(rt.spawn("signal", "b", {{"shape", "constant"}, {"amp", "5"}, {"rate", "50"}}).ok());
  ASSERT_TRUE(rt.spawn("test/probe", "p", {{"arb", "grab"}}).ok());
  ASSERT_TRUE(rt.connect("a:STATE.out", "p:STATE.in").ok());
  ASSERT_TRUE(rt.connect("b:STATE.out", "p:STATE.in").ok());
  rt.advance(1.0);
  // One source grabbed the port and held it: every delivery carries the same value.
  const auto st = info(rt, "p").status();
  EXPECT_TRUE(st.find("last=1.000000;") != std::string::npos || st.find("last=5.000000;") != std::string::npos)
      << st;
  const int n = std::stoi(st.substr(2));
  EXPECT_EQ(n, 50);  // only the holder's 50 messages got through
  // Lesion the holder: after 60 ms of silence the other grabs the port.
  ASSERT_TRUE(rt.control(op(msg::ControlRequest::SUSPEND, st.find("last=1.0") != std::string::npos ? "a" : "b")).ok());
  rt.advance(0.5);
  const auto st2 = info(rt, "p").status();
  EXPECT_NE(st2.substr(st2.find("last=")), st.substr(st.find("last="))) << st2;
}

TEST(Runtime, LocatorDownModulesRunOnAndRegisterAgain) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  rt.run();
  auto query_locator = [&]() {
    auto out = std::make_shared<caf::actor>();
    auto n = rt.node();
    rt.system().spawn([=](caf::event_based_actor* self) {
      self->request(n, caf::infinite, locator_atom::value, query_atom::value).then([=](caf::actor a) { *out = a; });
    });
    rt.run();
    return *out;
  };
  auto list = [&](caf::actor loc) {
    auto out = std::make_shared<std::vector<std::string>>();
    rt.system().spawn([=](caf::event_based_actor* self) {
      self->request(loc, caf::infinite, list_atom::value).then([=](std::vector<std::string> v) { *out = v; });
    });
    rt.run();
    return *out;
  };
  auto loc = query_locator();
  ASSERT_TRUE(loc);
  EXPECT_EQ(list(loc).size(), 2u);
  caf::anon_send_exit(loc, caf::exit_reason::kill);
  rt.run();
  EXPECT_FALSE(query_locator());  // down
  rt.advance(0.5);                // modules run on without it
  EXPECT_DOUBLE_EQ(sum_of(rt.ls(), "acc"), 5.0);
  rt.advance(1.0);  // the node restarts its locator after 1 s; modules register again
  auto loc2 = query_locator();
  ASSERT_TRUE(loc2);
  EXPECT_NE(loc2, loc);
  auto records = list(loc2);
  ASSERT_EQ(records.size(), 2u);
  msg::ModuleInfo info;
  ASSERT_TRUE(info.ParseFromString(records[0]));
  EXPECT_EQ(info.spec().name(), "acc");
  EXPECT_EQ(info.connections_size(), 1);
}

TEST(Runtime, LocatorFindsCompatiblePorts) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src3", {{"dim", "3"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.spawn("age", "age").ok());
  rt.run();
  auto out = std::make_shared<std::vector<std::string>>();
  auto n = rt.node();
  const auto type = vector_type(3).SerializeAsString();
  rt.system().spawn([=](caf::event_based_actor* self) {
    self->request(n, caf::infinite, locator_atom::value, query_atom::value).then([=](caf::actor loc) {
      self->request(loc, caf::infinite, compat_atom::value, type, true).then([=](std::vector<std::string> v) {
        *out = v;
      });
    });
  });
  rt.run();
  // Vector[3] can feed accumulator (any dim) but not age's CTL.adjust (Vector[1]).
  EXPECT_EQ(*out, std::vector<std::string>{"acc:STATE.in"});
  // Hierarchical names: list what is under a prefix.
  ASSERT_TRUE(rt.spawn("signal", "motor/a").ok());
  ASSERT_TRUE(rt.spawn("signal", "motor/b").ok());
  ASSERT_TRUE(rt.spawn("signal", "motorway").ok());
  rt.run();
  auto names = std::make_shared<std::vector<std::string>>();
  rt.system().spawn([=](caf::event_based_actor* self) {
    self->request(n, caf::infinite, locator_atom::value, query_atom::value).then([=](caf::actor loc) {
      self->request(loc, caf::infinite, list_atom::value, std::string("motor/"))
          .then([=](std::vector<std::string> v) {
            for (auto& b : v) {
              msg::ModuleInfo i;
              i.ParseFromString(b);
              names->push_back(i.spec().name());
            }
          });
    });
  });
  rt.run();
  EXPECT_EQ(*names, (std::vector<std::string>{"motor/a", "motor/b"}));
}

TEST(Runtime, AgeAdvancesWithRateAndAdjustments) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("age", "age", {{"rate", "86400"}}).ok());  // a day of age per robot-second
  ASSERT_TRUE(rt.spawn("signal", "adj", {{"shape", "constant"}, {"amp", "-0.5"}, {"rate", "1"}}).ok());
  rt.advance(3.0);
  auto st = info(rt, "age").status();
  EXPECT_NEAR(std::stod(st.substr(4)), 3.0, 1e-9) << st;
  ASSERT_TRUE(rt.connect("adj:STATE.out", "age:CTL.adjust").ok());
  rt.advance(2.0);  // +2 days, two adjustments of -0.5 day
  st = info(rt, "age").status();
  EXPECT_NEAR(std::stod(st.substr(4)), 4.0, 1e-9) << st;
  // Age survives a body kill (parameter memory).
  ASSERT_TRUE(rt.control(op(msg::ControlRequest::KILL, "age")).ok());
  rt.run();
  st = info(rt, "age").status();
  EXPECT_NEAR(std::stod(st.substr(4)), 4.0, 1e-9) << st;
}

TEST(Runtime, RecorderWritesTheStreamsItHears) {
  const std::string path = ::testing::TempDir() + "/cog_recorder_test.csv";
  std::remove(path.c_str());
  {
    Runtime rt(det(), kinds());
    ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "ramp"}, {"freq", "1"}, {"dim", "2"}, {"rate", "4"}}).ok());
    EXPECT_FALSE(rt.spawn("recorder", "bad").ok());  // needs file=PATH
    ASSERT_TRUE(rt.spawn("recorder", "rec", {{"file", path}}).ok());
    ASSERT_TRUE(rt.connect("src:STATE.out", "rec:STATE.in").ok());
    rt.advance(1.0);
  }
  std::ifstream f(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(f, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 4u);  // ticks at 0.25, 0.5, 0.75, 1.0
  // t = 0.25: ramp 2(ft - floor(ft)) - 1 = -0.5 on both elements.
  EXPECT_EQ(lines[0], "0.25,-0.5,-0.5");
  EXPECT_EQ(lines[1], "0.5,0,0");
}

std::uint64_t sim_digest(std::uint64_t seed) {
  Runtime rt(det(seed, true), kinds());
  for (const auto& s : example_network_modules()) {
    msg::ControlRequest r;
    r.set_op(msg::ControlRequest::SPAWN);
    *r.mutable_spec() = s;
    EXPECT_TRUE(rt.control(r).ok());
  }
  for (const auto& c : example_network_connections()) {
    msg::ControlRequest r;
    r.set_op(msg::ControlRequest::CONNECT);
    *r.mutable_connection() = c;
    EXPECT_TRUE(rt.control(r).ok());
  }
  rt.advance(3.0);
  EXPECT_GT(rt.digest().count(), 200u);
  return rt.digest().value();
}

TEST(Runtime, DigestIsDeterministicPerSeed) {
  const auto a = sim_digest(7);
  EXPECT_EQ(a, sim_digest(7));
  EXPECT_NE(a, sim_digest(8));
}

TEST(Runtime, PayloadSurvivesCafSerialization) {
  caf::actor_system_config cfg;
  add_cog_types(cfg);
  caf::actor_system sys{cfg};
  msg::Vector v;
  v.set_t(1);
  v.add_v(42);
  Payload p = make_payload(v);
  std::vector<char> buf;
  caf::binary_serializer sink{sys, buf};
  ASSERT_FALSE(sink(p));
  Payload q;
  caf::binary_deserializer source{sys, buf};
  ASSERT_FALSE(source(q));
  EXPECT_EQ(p, q);
  // A foreign type name gives an error, not a crash.
  std::vector<char> bad;
  caf::binary_serializer sink2{sys, bad};
  std::string name = "cog.msg.Unknown", bytes = "x";
  ASSERT_FALSE(sink2(name, bytes));
  caf::binary_deserializer source2{sys, bad};
  Payload r;
  EXPECT_TRUE(static_cast<bool>(source2(r)));
}

}  // namespace
}  // namespace cog::actors

namespace cog::actors {
namespace {

// The generic tools for a live robot: an activator drives an inport at 50 Hz while on, a
// relay passes a stream on, a lag module reports a stream's rate and the age of its messages.
TEST(GenericKinds, ActivatorRelayAndLag) {
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("activator", "act", {{"from", "1"}, {"for_s", "2"}}).ok());
  ASSERT_TRUE(rt.spawn("relay", "hop", {{"type", "cog.msg.Activation"}}).ok());
  ASSERT_TRUE(rt.spawn("lag", "lag", {{"type", "cog.msg.Activation"}}).ok());
  ASSERT_TRUE(rt.connect("act:AOUT.out", "hop:STATE.in").ok());
  ASSERT_TRUE(rt.connect("hop:STATE.out", "lag:STATE.in").ok());
  rt.advance(5.0, 0.01);
  // 2 s at 50 Hz, no time lost on the way (one process, virtual time); silent since t=3.
  EXPECT_EQ(info(rt, "lag").status().rfind("n=100 rate=", 0), 0u) << info(rt, "lag").status();
  EXPECT_NE(info(rt, "lag").status().find("lag p50=0.000ms"), std::string::npos) << info(rt, "lag").status();
  const auto bad = rt.spawn("relay", "bad", {{"type", "cog.msg.Nonesuch"}});
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("unknown message type 'cog.msg.Nonesuch'"), std::string::npos) << bad.error();
  EXPECT_FALSE(rt.spawn("activator", "bad2", {{"for_s", "-1"}}).ok());
  // A relay of Vectors does not fit an Activation: refused naming both types.
  ASSERT_TRUE(rt.spawn("relay", "vec").ok());
  EXPECT_NE(rt.connect("act:AOUT.out", "vec:STATE.in").error().find("type mismatch"), std::string::npos);
}

}  // namespace
}  // namespace cog::actors
