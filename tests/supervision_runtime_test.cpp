// The node's supervision tree in virtual time: node → subsystem supervisors → module
// shells. A killed shell is restarted by its supervisor with its connections and the
// parameter memory it last reported; `sok tree` shows restart counts.
#include <gtest/gtest.h>

#include "actors/atoms.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "actors/shell.hpp"
#include "actors/sup_tree.hpp"
#include "actors/test_runtime.hpp"

namespace cog::actors {
namespace {

using test::op;
const KindRegistry& kinds() { return test::generic_kinds(); }
RuntimeOptions det() { return test::deterministic(); }

const msg::ModuleInfo* find(const msg::ControlReply& ls, const std::string& name) {
  for (const auto& m : ls.modules())
    if (m.spec().name() == name) return &m;
  return nullptr;
}

double sum_of(Runtime& rt, const std::string& name) {
  auto ls = rt.ls();
  auto m = find(ls, name);
  EXPECT_NE(m, nullptr) << name;
  return m ? std::stod(m->status().substr(m->status().find('=') + 1)) : NAN;
}

std::multiset<std::string> conns_of(Runtime& rt, const std::string& name) {
  auto ls = rt.ls();
  std::multiset<std::string> out;
  if (auto m = find(ls, name))
    for (const auto& c : m->connections()) out.insert(describe(c));
  return out;
}

// The line of `sok tree` that names `id`.
std::string tree_line(Runtime& rt, const std::string& id) {
  auto t = op(rt, msg::ControlRequest::TREE);
  EXPECT_TRUE(t.ok()) << t.error();
  std::istringstream in(t.text());
  for (std::string line; std::getline(in, line);)
    if (line.find(" " + id + " ") != std::string::npos || line.rfind(id + " ", 0) == 0) return line;
  return {};
}

void build(Runtime& rt) {
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"amp", "2"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.spawn("accumulator", "down").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  ASSERT_TRUE(rt.connect("acc:STATE.sum", "down:STATE.in").ok());
}

TEST(SupervisionRuntime, SubsystemIsChosenByKindPrefix) {
  EXPECT_EQ(subsystem_of("pamet/actor"), "pamet");
  EXPECT_EQ(subsystem_of("emo/happy"), "pamet");
  EXPECT_EQ(subsystem_of("motor/msprings"), "meso");
  EXPECT_EQ(subsystem_of("eye/vision"), "perception");
  EXPECT_EQ(subsystem_of("head/control"), "perception");
  EXPECT_EQ(subsystem_of("touch"), "perception");
  EXPECT_EQ(subsystem_of("devices/arm"), "devices");
  EXPECT_EQ(subsystem_of("glue/mei"), "devices");
  EXPECT_EQ(subsystem_of("sim/world"), "devices");
  EXPECT_EQ(subsystem_of("accumulator"), "generic");
}

TEST(SupervisionRuntime, TreeShowsNodeSubsystemsAndShells) {
  Runtime rt(det(), kinds());
  build(rt);
  auto t = op(rt, msg::ControlRequest::TREE);
  ASSERT_TRUE(t.ok()) << t.error();
  EXPECT_EQ(t.text().rfind("node test [one_for_one]", 0), 0u) << t.text();
  for (auto sub : {"devices", "meso", "perception", "pamet", "generic"})
    EXPECT_NE(tree_line(rt, sub).find("[one_for_one]"), std::string::npos) << sub << "\n" << t.text();
  EXPECT_NE(tree_line(rt, "acc").find("restarts=0"), std::string::npos) << t.text();
  EXPECT_NE(tree_line(rt, "acc").find("transient"), std::string::npos) << t.text();
}

TEST(SupervisionRuntime, KilledShellComesBackWithConnectionsAndParameterMemory) {
  Runtime rt(det(), kinds());
  build(rt);
  rt.advance(1.0);
  EXPECT_DOUBLE_EQ(sum_of(rt, "acc"), 20.0);
  const auto acc_conns = conns_of(rt, "acc");
  const double down_before = sum_of(rt, "down");
  auto k = op(rt, msg::ControlRequest::KILL, "acc", true);
  ASSERT_TRUE(k.ok()) << k.error();
  EXPECT_EQ(k.text(), "killed acc's shell; its supervisor restarted it with 2 connections");
  rt.run();
  EXPECT_EQ(conns_of(rt, "acc"), acc_conns);
  EXPECT_DOUBLE_EQ(sum_of(rt, "acc"), 20.0);  // the parameter memory it last reported
  EXPECT_NE(tree_line(rt, "acc").find("restarts=1"), std::string::npos);
  EXPECT_NE(tree_line(rt, "src").find("restarts=0"), std::string::npos);
  rt.advance(1.0);
  EXPECT_DOUBLE_EQ(sum_of(rt, "acc"), 40.0);  // both connections carry on: src in, down out
  EXPECT_GT(sum_of(rt, "down"), down_before);
  // The other ends hold exactly one half each (no stale route left behind).
  EXPECT_EQ(conns_of(rt, "src").size(), 1u);
  EXPECT_EQ(conns_of(rt, "down").size(), 1u);
}

TEST(SupervisionRuntime, KillingEveryShellInTurnKeepsTheNetwork) {
  Runtime rt(det(), kinds());
  build(rt);
  rt.advance(1.0);
  for (auto m : {"src", "down", "acc"}) ASSERT_TRUE(op(rt, msg::ControlRequest::KILL, m, true).ok()) << m;
  rt.advance(1.0);
  EXPECT_DOUBLE_EQ(sum_of(rt, "acc"), 40.0);
  // down summed acc's sums: 2+4+...+20 before, 22+...+40 after.
  EXPECT_DOUBLE_EQ(sum_of(rt, "down"), 420.0);
}

TEST(SupervisionRuntime, ExitedModuleLeavesTheTreeAndBadKillsAreRefused) {
  Runtime rt(det(), kinds());
  build(rt);
  ASSERT_TRUE(op(rt, msg::ControlRequest::EXIT, "down").ok());
  rt.run();
  EXPECT_EQ(tree_line(rt, "down"), "");
  EXPECT_EQ(find(rt.ls(), "down"), nullptr);
  auto bad = op(rt, msg::ControlRequest::KILL, "ghost", true);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "unknown module 'ghost'");
  // A module of the same name can come again, and is supervised again.
  ASSERT_TRUE(rt.spawn("accumulator", "down").ok());
  rt.run();
  EXPECT_NE(tree_line(rt, "down").find("restarts=0"), std::string::npos);
}

// A module spawned while the node's subsystem supervisors are still starting (a real
// node serves requests at once) is adopted by its supervisor: one shell, one body.
// Before, the supervisor spawned a second shell from the shared table and the node's
// own shell lived on unsupervised; the locator could name either (the cause of
// actors_bench BM_PortThroughput hanging: it poked the shell without the connection).
TEST(SupervisionRuntime, ModuleSpawnedBeforeTheTreeStartedHasOneShell) {
  static int starts = 0;
  struct Counted : Body {
    void start(BodyContext&) override { ++starts; }
  };
  KindRegistry reg;
  register_generic_kinds(reg);
  reg.add({"counted", "", [](const msg::ModuleSpec&) { return ModuleDecl{}; },
           [](const msg::ModuleSpec&) { return std::make_unique<Counted>(); }});
  caf::actor_system_config cfg;
  add_cog_types(cfg);
  cfg.set("scheduler.policy", caf::atom("testing"));
  cfg.set("logger.verbosity", caf::atom("quiet"));
  caf::actor_system sys{cfg};
  auto& sched = dynamic_cast<caf::scheduler::test_coordinator&>(sys.scheduler());
  auto ctx = std::make_shared<NodeContext>();
  ctx->node_name = "test";
  ctx->kinds = &reg;
  ctx->deterministic = true;
  ctx->epoch = sys.clock().now();
  auto node = spawn_node(sys, ctx);
  // The spawn is queued before anything ran: the node serves it right after its own
  // start, before its tree's supervisors have started.
  auto ask = [&](msg::ControlRequest::Op o, const std::string& kind = {}, const std::string& name = {}) {
    msg::ControlRequest r;
    r.set_op(o);
    r.mutable_spec()->set_kind(kind);
    r.mutable_spec()->set_name(name);
    auto out = std::make_shared<msg::ControlReply>();
    sys.spawn([=](caf::event_based_actor* self) {
      self->request(node, caf::infinite, control_atom::value, r.SerializeAsString())
          .then([=](const std::string& b) { out->ParseFromString(b); });
    });
    return out;
  };
  msg::ControlRequest sp;
  sp.set_op(msg::ControlRequest::SPAWN);
  sp.mutable_spec()->set_kind("counted");
  sp.mutable_spec()->set_name("early");
  caf::anon_send(node, control_atom::value, sp.SerializeAsString());
  sched.run();
  ASSERT_EQ(starts, 1);
  auto ls = ask(msg::ControlRequest::LS);
  sched.run();
  ASSERT_TRUE(ls->ok()) << ls->error();
  ASSERT_EQ(ls->modules_size(), 1);
  EXPECT_EQ(ls->modules(0).spec().name(), "early");
  auto tree = ask(msg::ControlRequest::TREE);
  sched.run();
  ASSERT_TRUE(tree->ok()) << tree->error();
  EXPECT_NE(tree->text().find("early"), std::string::npos) << tree->text();
  // The supervisor holds the node's shell: killing it restarts it once, from the tree.
  msg::ControlRequest k;
  k.set_op(msg::ControlRequest::KILL);
  k.set_module("early");
  k.set_shell(true);
  auto killed = std::make_shared<msg::ControlReply>();
  sys.spawn([=](caf::event_based_actor* self) {
    self->request(node, caf::infinite, control_atom::value, k.SerializeAsString())
        .then([=](const std::string& b) { killed->ParseFromString(b); });
  });
  sched.run();
  ASSERT_TRUE(killed->ok()) << killed->error();
  EXPECT_EQ(starts, 2);
  caf::anon_send_exit(node, caf::exit_reason::user_shutdown);
  sched.run();
}

}  // namespace
}  // namespace cog::actors
