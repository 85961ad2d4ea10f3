#include "persistence/checkpoint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/check.hpp"

namespace cog::persistence {
namespace {

msg::ModuleRecord record(const std::string& name, const std::string& kind = "meso.muscle") {
  msg::ModuleRecord r;
  r.mutable_spec()->set_name(name);
  r.mutable_spec()->set_kind(kind);
  r.set_param_memory("pm-" + name);
  return r;
}

void connect(msg::ModuleRecord& r, const std::string& dst) {
  auto* c = r.add_connections();
  c->set_src_module(r.spec().name());
  c->set_src_port("out");
  c->set_dst_module(dst);
  c->set_dst_port("in");
}

TEST(Builder, StagesRecordsAndReportsMeta) {
  CheckpointBuilder b(120.5, 1700000000123, 3.25, "nightly");
  b.add_module(record("b"));
  b.add_module(record("a"));
  b.add_model("mover", "weights");
  b.set_age_state("age");
  EXPECT_EQ(b.module_count(), 2u);
  const auto meta = b.meta();
  EXPECT_EQ(meta.id(), 0u);
  EXPECT_EQ(meta.module_count(), 2u);
  EXPECT_DOUBLE_EQ(meta.robot_time_s(), 120.5);
  EXPECT_EQ(meta.wall_time_unix_ms(), 1700000000123);
  EXPECT_DOUBLE_EQ(meta.age_days(), 3.25);
  EXPECT_EQ(meta.note(), "nightly");
  // Sorted by name, serialized at once.
  ASSERT_EQ(b.module_bytes().size(), 2u);
  EXPECT_EQ(b.module_bytes().begin()->first, "a");
  msg::ModuleRecord back;
  ASSERT_TRUE(back.ParseFromString(b.module_bytes().begin()->second));
  EXPECT_EQ(back.param_memory(), "pm-a");
  const std::size_t expected_bytes =
      record("a").ByteSizeLong() + record("b").ByteSizeLong() + std::string("weights").size() + 3;
  EXPECT_EQ(b.staged_bytes(), expected_bytes);
}

TEST(Builder, RefusesBadMetaValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(CheckpointBuilder(-1.0, 0, 0.0), InputError);
  EXPECT_THROW(CheckpointBuilder(nan, 0, 0.0), InputError);
  EXPECT_THROW(CheckpointBuilder(0.0, -5, 0.0), InputError);
  EXPECT_THROW(CheckpointBuilder(0.0, 0, -0.1), InputError);
  EXPECT_THROW(CheckpointBuilder(0.0, 0, std::numeric_limits<double>::infinity()), InputError);
}

TEST(Builder, RefusesBadRecordsAndChangesNothing) {
  CheckpointBuilder b(1.0, 0, 0.0);
  b.add_module(record("a"));
  const std::size_t bytes = b.staged_bytes();

  EXPECT_THROW(b.add_module(record("")), InputError);
  EXPECT_THROW(b.add_module(record("x", "")), InputError);
  EXPECT_THROW(b.add_module(record("a")), InputError);  // twice
  auto bad_time = record("t");
  bad_time.mutable_spec()->set_start_time(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(b.add_module(bad_time), InputError);
  auto foreign_conn = record("f");
  connect(foreign_conn, "a");
  foreign_conn.mutable_connections(0)->set_src_module("someone-else");
  EXPECT_THROW(b.add_module(foreign_conn), InputError);
  auto empty_port = record("e");
  connect(empty_port, "a");
  empty_port.mutable_connections(0)->set_dst_port("");
  EXPECT_THROW(b.add_module(empty_port), InputError);
  auto huge = record("h");
  huge.set_param_memory(std::string(kMaxRecordBytes + 1, 'x'));
  EXPECT_THROW(b.add_module(huge), InputError);
  EXPECT_THROW(b.add_model("", "x"), InputError);
  b.add_model("m", "x");
  EXPECT_THROW(b.add_model("m", "y"), InputError);

  EXPECT_EQ(b.module_count(), 1u);
  EXPECT_EQ(b.staged_bytes(), bytes + 1);
  EXPECT_EQ(b.models().at("m"), "x");
}

TEST(Builder, RefusalMessagesNameTheModule) {
  CheckpointBuilder b(1.0, 0, 0.0);
  try {
    b.add_module(record("arm", ""));
    FAIL() << "accepted a record without a kind";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'arm' has no kind"), std::string::npos) << e.what();
  }
}

TEST(Builder, ExpectedModulesTrackWhatIsMissing) {
  CheckpointBuilder b(1.0, 0, 0.0);
  b.add_module(record("b"));
  b.expect({"a", "b", "c"});
  EXPECT_FALSE(b.complete());
  EXPECT_EQ(b.missing(), (std::vector<std::string>{"a", "c"}));
  EXPECT_THROW(b.add_module(record("z")), InputError);  // not expected
  b.add_module(record("c"));
  EXPECT_EQ(b.missing(), (std::vector<std::string>{"a"}));
  b.add_module(record("a"));
  EXPECT_TRUE(b.complete());
  EXPECT_TRUE(b.missing().empty());
}

TEST(Builder, ExpectRefusesSetsExcludingStagedModulesAndChangesNothing) {
  CheckpointBuilder b(1.0, 0, 0.0);
  b.add_module(record("a"));
  EXPECT_THROW(b.expect({"b"}), InputError);
  EXPECT_THROW(b.expect({""}), InputError);
  EXPECT_TRUE(b.complete());
  b.add_module(record("q"));  // no expected set was installed
  EXPECT_EQ(b.module_count(), 2u);
}

TEST(Builder, FromCheckpointCopiesEverything) {
  Checkpoint cp;
  cp.meta.set_robot_time_s(5);
  cp.meta.set_age_days(1.5);
  cp.meta.set_id(99);  // ignored
  cp.modules.push_back(record("x"));
  cp.models["r"] = "bytes";
  cp.age_state = "state";
  auto b = CheckpointBuilder::from(cp);
  EXPECT_EQ(b.meta().id(), 0u);
  EXPECT_EQ(b.meta().module_count(), 1u);
  EXPECT_DOUBLE_EQ(b.meta().age_days(), 1.5);
  EXPECT_EQ(b.models().at("r"), "bytes");
  EXPECT_EQ(b.age_state(), "state");
  cp.modules.push_back(record("x"));
  EXPECT_THROW(CheckpointBuilder::from(cp), InputError);
}

TEST(Restore, UnknownKindsAreSortedAndUnique) {
  Checkpoint cp;
  cp.modules = {record("a", "zeta"), record("b", "meso.muscle"), record("c", "alpha"), record("d", "zeta")};
  auto known = [](const std::string& k) { return k == "meso.muscle"; };
  EXPECT_EQ(unknown_kinds(cp, known), (std::vector<std::string>{"alpha", "zeta"}));
  EXPECT_TRUE(unknown_kinds(cp, [](const std::string&) { return true; }).empty());
}

TEST(Restore, DanglingConnectionsAndRefusal) {
  Checkpoint cp;
  cp.meta.set_id(4);
  auto a = record("a");
  connect(a, "b");
  connect(a, "ghost");
  cp.modules = {a, record("b", "odd")};
  auto d = dangling_connections(cp);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].dst_module(), "ghost");

  auto all_known = [](const std::string&) { return true; };
  try {
    require_restorable(cp, [](const std::string& k) { return k != "odd"; });
    FAIL() << "restore with an unknown kind accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("checkpoint 4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown module kind 'odd'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("a.out -> ghost.in"), std::string::npos) << msg;
  }
  // A partial checkpoint may connect to a module that runs already.
  auto ghost_runs = [](const std::string& n) { return n == "ghost"; };
  EXPECT_TRUE(dangling_connections(cp, ghost_runs).empty());
  EXPECT_NO_THROW(require_restorable(cp, all_known, ghost_runs));
  EXPECT_THROW(require_restorable(cp, all_known), InputError);
  cp.modules[0].mutable_connections()->RemoveLast();
  EXPECT_NO_THROW(require_restorable(cp, all_known));
  EXPECT_THROW(require_restorable(cp, [](const std::string& k) { return k != "odd"; }), InputError);
}

}  // namespace
}  // namespace cog::persistence
