// Checkpoints through the runtime, in virtual time: DUMP gathers every shell's record into
// one checkpoint, RESTORE validates first and then rebuilds the same network; parameter
// memory continues bit for bit; bad stores and unknown kinds are refused, nothing changed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "actors/atoms.hpp"
#include "actors/shell.hpp"
#include "persistence/checkpoint_store.hpp"

namespace cog::actors {
namespace {

namespace fs = std::filesystem;

const KindRegistry& kinds() {
  static KindRegistry reg = [] {
    KindRegistry r;
    register_generic_kinds(r);
    return r;
  }();
  return reg;
}

RuntimeOptions det(const std::string& db = {}, double every_min = 0) {
  RuntimeOptions o;
  o.node_name = "test";
  o.deterministic = true;
  if (!db.empty()) o.node.db_dir = db;
  o.node.checkpoint_every_min = every_min;
  return o;
}

// A fresh scratch directory for one test.
std::string scratch(const std::string& name) {
  const char* b = std::getenv("COG_BINARY_DIR");
  fs::path p = fs::path(b ? b : fs::temp_directory_path().string()) / "scratch" / ("ckpt_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

msg::ControlReply dump(Runtime& rt, const std::string& db) {
  msg::ControlRequest r;
  r.set_op(msg::ControlRequest::DUMP);
  r.set_db(db);
  return rt.control(r);
}

msg::ControlReply restore(Runtime& rt, const std::string& db, std::uint64_t id = 0) {
  msg::ControlRequest r;
  r.set_op(msg::ControlRequest::RESTORE);
  r.set_db(db);
  r.set_checkpoint_id(id);
  return rt.control(r);
}

// The network: src (constant 0.1 at 100 Hz) -> acc -> down.
void build(Runtime& rt) {
  ASSERT_TRUE(rt.spawn("signal", "src", {{"shape", "constant"}, {"amp", "0.1"}, {"dim", "2"}, {"rate", "100"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.spawn("accumulator", "down").ok());
  ASSERT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  ASSERT_TRUE(rt.connect("acc:STATE.sum", "down:STATE.in").ok());
}

// Modules and connections as `sok ls` shows them (names, kinds, params, connections).
std::string topology(const msg::ControlReply& ls) {
  std::string s;
  for (const auto& m : ls.modules()) {
    s += m.spec().kind() + " " + m.spec().name() + " @" + m.spec().node() + " {";
    for (const auto& [k, v] : std::map<std::string, std::string>(m.spec().params().begin(), m.spec().params().end()))
      s += k + "=" + v + ";";
    s += "}";
    for (const auto& c : m.connections()) s += " " + describe(c);
    s += "\n";
  }
  return s;
}

const msg::ModuleRecord* record(const persistence::Checkpoint& cp, const std::string& name) {
  for (const auto& r : cp.modules)
    if (r.spec().name() == name) return &r;
  return nullptr;
}

// How many connections `sok ls` lists for `name`.
int find_connections(const msg::ControlReply& ls, const std::string& name) {
  for (const auto& m : ls.modules())
    if (m.spec().name() == name) return m.connections_size();
  return -1;
}

persistence::Checkpoint load(const std::string& db, std::uint64_t id) {
  persistence::OpenOptions oo;
  oo.read_only = true;
  return persistence::CheckpointStore::open(db, oo).load(id);
}

TEST(CheckpointRuntime, RestoreContinuesParameterMemoryBitForBit) {
  const auto db = scratch("roundtrip");
  const auto db2 = scratch("roundtrip2");
  std::string topo_a;
  std::uint64_t first = 0, second = 0;
  {
    Runtime a(det(), kinds());
    build(a);
    a.advance(1.0);
    auto d1 = dump(a, db);
    ASSERT_TRUE(d1.ok()) << d1.error();
    first = d1.checkpoint_id();
    EXPECT_EQ(first, 1u);
    topo_a = topology(a.ls());
    a.advance(1.0);
    auto d2 = dump(a, db);
    ASSERT_TRUE(d2.ok()) << d2.error();
    second = d2.checkpoint_id();
  }
  const auto cp1 = load(db, first);
  ASSERT_EQ(cp1.modules.size(), 3u);
  ASSERT_NE(record(cp1, "acc"), nullptr);
  EXPECT_FALSE(record(cp1, "acc")->param_memory().empty());
  ASSERT_EQ(record(cp1, "src")->connections_size(), 1);
  EXPECT_EQ(record(cp1, "down")->connections_size(), 0);  // records hold outgoing connections only

  Runtime b(det(), kinds());
  auto r = restore(b, db, first);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.text(), "restored checkpoint 1: 3 modules, 2 connections");
  EXPECT_EQ(topology(b.ls()), topo_a);
  b.advance(1.0);
  auto d3 = dump(b, db2);
  ASSERT_TRUE(d3.ok()) << d3.error();
  const auto cp_a = load(db, second);
  const auto cp_b = load(db2, d3.checkpoint_id());
  for (auto name : {"acc", "down"}) {
    ASSERT_NE(record(cp_b, name), nullptr);
    // The same bytes: the sums carried on from parameter memory exactly as they would have.
    EXPECT_EQ(record(cp_b, name)->param_memory(), record(cp_a, name)->param_memory()) << name;
    EXPECT_NE(record(cp_b, name)->param_memory(), record(cp1, name)->param_memory()) << name;
  }
}

msg::ControlReply lifecycle(Runtime& rt, msg::ControlRequest::Op op, const std::string& module) {
  msg::ControlRequest r;
  r.set_op(op);
  r.set_module(module);
  return rt.control(r);
}

std::string state_of(const msg::ControlReply& ls, const std::string& name) {
  for (const auto& m : ls.modules())
    if (m.spec().name() == name) return m.state();
  return "absent";
}

TEST(CheckpointRuntime, RestoreKeepsSuspensionRobotTimeAndTheRobotsAge) {
  const auto db = scratch("suspended");
  {
    Runtime a(det(), kinds());
    build(a);
    ASSERT_TRUE(a.spawn("age", "age", {{"start_days", "12.5"}, {"rate", "1"}}).ok());
    a.advance(2.0);
    ASSERT_TRUE(lifecycle(a, msg::ControlRequest::SUSPEND, "acc").ok());
    a.advance(0.5);
    ASSERT_EQ(state_of(a.ls(), "acc"), "suspended");
    ASSERT_TRUE(dump(a, db).ok());
  }
  const auto cp = load(db, 1);
  EXPECT_TRUE(record(cp, "acc")->suspended());
  EXPECT_FALSE(record(cp, "src")->suspended());
  // The age module's memory: 12.5 days and the 2.5 robot-seconds since.
  EXPECT_GT(cp.meta.age_days(), 12.5);
  EXPECT_LT(cp.meta.age_days(), 12.5 + 3.0 / 86400);
  EXPECT_NEAR(cp.meta.robot_time_s(), 2.5, 0.01);

  Runtime b(det(), kinds());
  ASSERT_LT(b.now(), 0.1);
  ASSERT_TRUE(restore(b, db).ok());
  EXPECT_GE(b.now(), cp.meta.robot_time_s());  // robot time goes on from the checkpoint's
  b.advance(0.5);
  EXPECT_EQ(state_of(b.ls(), "acc"), "suspended");
  EXPECT_EQ(state_of(b.ls(), "src"), "running");
  ASSERT_TRUE(lifecycle(b, msg::ControlRequest::RESUME, "acc").ok());
  b.advance(0.1);
  EXPECT_EQ(state_of(b.ls(), "acc"), "running");
}

TEST(CheckpointRuntime, RestoreOfTheLatestByDefault) {
  const auto db = scratch("latest");
  Runtime a(det(), kinds());
  ASSERT_TRUE(a.spawn("accumulator", "one").ok());
  ASSERT_TRUE(dump(a, db).ok());
  ASSERT_TRUE(a.spawn("accumulator", "two").ok());
  ASSERT_TRUE(dump(a, db).ok());
  Runtime b(det(), kinds());
  ASSERT_TRUE(restore(b, db).ok());
  EXPECT_EQ(b.ls().modules_size(), 2);
  Runtime c(det(), kinds());
  ASSERT_TRUE(restore(c, db, 1).ok());
  EXPECT_EQ(c.ls().modules_size(), 1);
}

TEST(CheckpointRuntime, UnknownKindsAreNamedInOneErrorAndNothingIsSpawned) {
  const auto db = scratch("unknown");
  {
    persistence::Checkpoint cp;
    for (auto [kind, name] : {std::pair{"accumulator", "fine"}, {"nonesuch", "x"}, {"bogus", "y"}}) {
      msg::ModuleRecord rec;
      rec.mutable_spec()->set_kind(kind);
      rec.mutable_spec()->set_name(name);
      cp.modules.push_back(rec);
    }
    persistence::CheckpointStore::open(db).write(cp);
  }
  Runtime rt(det(), kinds());
  auto r = restore(rt, db);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("bogus"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("nonesuch"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("nothing spawned"), std::string::npos) << r.error();
  EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
  EXPECT_EQ(rt.ls().modules_size(), 0);
}

TEST(CheckpointRuntime, NamesAlreadyRunningAreRefused) {
  const auto db = scratch("clash");
  Runtime a(det(), kinds());
  build(a);
  ASSERT_TRUE(dump(a, db).ok());
  Runtime b(det(), kinds());
  ASSERT_TRUE(b.spawn("accumulator", "acc").ok());
  auto r = restore(b, db);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("already running here: acc"), std::string::npos) << r.error();
  EXPECT_EQ(b.ls().modules_size(), 1);
}

TEST(CheckpointRuntime, CorruptForeignOrMissingStoresAreRefusedAndLeftAlone) {
  const auto garbage = scratch("garbage");
  { std::ofstream(garbage + "/CURRENT") << "not a rocksdb\n"; }
  const auto missing = scratch("missing") + "/nothing-here";
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  for (const auto& db : {garbage, missing}) {
    auto r = restore(rt, db);
    ASSERT_FALSE(r.ok()) << db;
    EXPECT_NE(r.error().find("cannot restore from " + db), std::string::npos) << r.error();
    EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
  }
  EXPECT_FALSE(fs::exists(missing));
  auto d = dump(rt, garbage);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().find("cannot take a checkpoint"), std::string::npos) << d.error();
  std::ifstream in(garbage + "/CURRENT");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "not a rocksdb");  // untouched
  EXPECT_EQ(rt.ls().modules_size(), 1);
}

TEST(CheckpointRuntime, PeriodicCheckpointsEveryNRobotMinutes) {
  const auto db = scratch("periodic");
  {
    Runtime rt(det(db, 0.05), kinds());  // every 3 robot-seconds
    ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
    rt.advance(7.0, 0.01);
  }
  persistence::OpenOptions oo;
  oo.read_only = true;
  auto metas = persistence::CheckpointStore::open(db, oo).list();
  ASSERT_EQ(metas.size(), 2u);
  EXPECT_NEAR(metas[0].robot_time_s(), 3.0, 1e-6);
  EXPECT_NEAR(metas[1].robot_time_s(), 6.0, 1e-6);
  EXPECT_EQ(metas[0].note(), "periodic");
}

TEST(CheckpointRuntime, ADumpIntoTheNodesDbRestartsThePeriod) {
  const auto db = scratch("periodic_after_dump");
  {
    Runtime rt(det(db, 0.05), kinds());  // every 3 robot-seconds from the last checkpoint
    ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
    rt.advance(2.0, 0.01);
    msg::ControlRequest dump;
    dump.set_op(msg::ControlRequest::DUMP);
    dump.set_db(db);
    ASSERT_TRUE(rt.control(dump).ok());
    rt.advance(6.5, 0.01);  // to 8.5 robot-s
  }
  persistence::OpenOptions oo;
  oo.read_only = true;
  auto metas = persistence::CheckpointStore::open(db, oo).list();
  ASSERT_EQ(metas.size(), 3u);
  EXPECT_NEAR(metas[0].robot_time_s(), 2.0, 0.011);  // the dump
  EXPECT_NE(metas[0].note(), "periodic");
  EXPECT_NEAR(metas[1].robot_time_s(), 5.0, 0.011);  // a period after it, not at 3
  EXPECT_NEAR(metas[2].robot_time_s(), 8.0, 0.011);
  EXPECT_EQ(metas[2].note(), "periodic");
}


// A module that exits while a connection to it is being made (pamet's modellers connect
// and may give up at once) leaves no half behind: the source does not keep the route, so
// a checkpoint holds no connection to a module that is gone and restores.
TEST(CheckpointRuntime, AConnectionRacingItsDestinationsExitLeavesNoHalf) {
  const auto db = scratch("connect_exit_race");
  Runtime rt(det(), kinds());
  ASSERT_TRUE(rt.spawn("signal", "src", {{"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  msg::ControlRequest connect;
  connect.set_op(msg::ControlRequest::CONNECT);
  connect.mutable_connection()->set_src_module("src");
  connect.mutable_connection()->set_src_port("STATE.out");
  connect.mutable_connection()->set_dst_module("acc");
  connect.mutable_connection()->set_dst_port("STATE.in");
  msg::ControlRequest exit;
  exit.set_op(msg::ControlRequest::EXIT);
  exit.set_module("acc");
  auto replies = std::make_shared<int>(0);
  auto n = rt.node();
  rt.system().spawn([=](caf::event_based_actor* self) {  // both at once, neither awaited
    for (const auto& r : {connect, exit})
      self->request(n, caf::infinite, control_atom::value, r.SerializeAsString())
          .then([=](const std::string&) { ++*replies; }, [=](const caf::error&) { ++*replies; });
  });
  rt.advance(0.5, 0.01);
  ASSERT_EQ(*replies, 2);
  ASSERT_EQ(rt.ls().modules_size(), 1);
  EXPECT_EQ(find_connections(rt.ls(), "src"), 0);
  auto d = dump(rt, db);
  ASSERT_TRUE(d.ok()) << d.error();
  const auto cp = load(db, d.checkpoint_id());
  ASSERT_NE(record(cp, "src"), nullptr);
  EXPECT_EQ(record(cp, "src")->connections_size(), 0);
  Runtime b(det(), kinds());
  auto r = restore(b, db, d.checkpoint_id());
  EXPECT_TRUE(r.ok()) << r.error();
}

}  // namespace
}  // namespace cog::actors
