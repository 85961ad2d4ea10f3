#include "persistence/checkpoint_store.hpp"

#include <gtest/gtest.h>
#include <rocksdb/db.h>

#include <filesystem>
#include <fstream>

#include "common/check.hpp"
#include "persistence/store_keys.hpp"
#include "persistence/synthetic.hpp"
#include "persistence/test_util.hpp"

namespace cog::persistence {
namespace {

using testing::scratch_dir;
using testing::snapshot;

SyntheticShape small_shape() {
  SyntheticShape s;
  s.modules = 12;
  s.models = 2;
  s.model_bytes = 100;
  return s;
}

/// All keys of the database in dir (opened read-only after the store is closed).
std::vector<std::string> all_keys(const std::string& dir) {
  rocksdb::DB* raw = nullptr;
  rocksdb::Options o;
  auto s = rocksdb::DB::OpenForReadOnly(o, dir, &raw);
  EXPECT_TRUE(s.ok()) << s.ToString();
  std::unique_ptr<rocksdb::DB> db(raw);
  std::vector<std::string> out;
  std::unique_ptr<rocksdb::Iterator> it(db->NewIterator(rocksdb::ReadOptions()));
  for (it->SeekToFirst(); it->Valid(); it->Next()) out.push_back(it->key().ToString());
  return out;
}

std::string expect_refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(Store, CreatesWithAFormatMarker) {
  const auto dir = scratch_dir("creates");
  {
    auto store = CheckpointStore::open(dir);
    EXPECT_EQ(store.next_id(), 1u);
    EXPECT_FALSE(store.latest_id());
    EXPECT_TRUE(store.list().empty());
  }
  EXPECT_EQ(all_keys(dir), (std::vector<std::string>{"!format", "!next"}));
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / "CURRENT"));
}

TEST(Store, AdoptsAnEmptyRocksDbLeftByACrashBeforeTheMarker) {
  const auto dir = scratch_dir("adopt_empty");
  {
    rocksdb::Options o;
    o.create_if_missing = true;
    rocksdb::DB* raw = nullptr;
    ASSERT_TRUE(rocksdb::DB::Open(o, dir, &raw).ok());
    delete raw;
  }
  {
    auto store = CheckpointStore::open(dir);
    EXPECT_EQ(store.write(make_synthetic(1, small_shape())), 1u);
  }
  EXPECT_EQ(all_keys(dir).front(), "!format");
}

TEST(Store, WriteThenLoadRoundTripsEveryField) {
  const auto dir = scratch_dir("roundtrip");
  auto store = CheckpointStore::open(dir);
  const Checkpoint cp = make_synthetic(7, small_shape());
  const auto id = store.write(cp);
  EXPECT_EQ(id, 1u);
  const Checkpoint back = store.load(id);
  EXPECT_EQ(difference(cp, back), "");
  EXPECT_EQ(back.meta.id(), 1u);
  EXPECT_EQ(back.meta.module_count(), 12u);
  EXPECT_DOUBLE_EQ(back.meta.robot_time_s(), cp.meta.robot_time_s());
  EXPECT_EQ(back.meta.wall_time_unix_ms(), cp.meta.wall_time_unix_ms());
  // A different checkpoint really differs (the comparison can fail).
  EXPECT_NE(difference(make_synthetic(8, small_shape()), back), "");
}

TEST(Store, ModulesComeBackSortedByName) {
  const auto dir = scratch_dir("sorted");
  auto store = CheckpointStore::open(dir);
  Checkpoint cp = make_synthetic(3, small_shape());
  std::reverse(cp.modules.begin(), cp.modules.end());
  const auto back = store.load(store.write(cp));
  ASSERT_EQ(back.modules.size(), cp.modules.size());
  for (std::size_t i = 1; i < back.modules.size(); ++i)
    EXPECT_LT(back.modules[i - 1].spec().name(), back.modules[i].spec().name());
}

TEST(Store, IdsIncreaseAndSurviveReopenAndRemoval) {
  const auto dir = scratch_dir("ids");
  {
    auto store = CheckpointStore::open(dir);
    EXPECT_EQ(store.write(make_synthetic(1, small_shape())), 1u);
    EXPECT_EQ(store.write(make_synthetic(2, small_shape())), 2u);
    EXPECT_EQ(store.write(make_synthetic(3, small_shape())), 3u);
    store.remove(3);  // the newest: its id is not reused
    EXPECT_EQ(store.latest_id(), 2u);
  }
  auto store = CheckpointStore::open(dir);
  EXPECT_EQ(store.next_id(), 4u);
  EXPECT_EQ(store.latest_id(), 2u);
  EXPECT_EQ(store.write(make_synthetic(4, small_shape())), 4u);
  const auto metas = store.list();
  ASSERT_EQ(metas.size(), 3u);
  EXPECT_EQ(metas[0].id(), 1u);
  EXPECT_EQ(metas[1].id(), 2u);
  EXPECT_EQ(metas[2].id(), 4u);
  EXPECT_EQ(metas[2].note(), "synthetic 4");
  EXPECT_EQ(difference(store.load_latest(), make_synthetic(4, small_shape())), "");
}

TEST(Store, RemoveDeletesEveryKeyOfTheCheckpointOnly) {
  const auto dir = scratch_dir("remove");
  {
    auto store = CheckpointStore::open(dir);
    store.write(make_synthetic(1, small_shape()));
    store.write(make_synthetic(2, small_shape()));
    store.remove(1);
    EXPECT_EQ(store.latest_id(), 2u);
    EXPECT_THROW(store.load(1), InputError);
    EXPECT_EQ(difference(store.load(2), make_synthetic(2, small_shape())), "");
  }
  for (const auto& k : all_keys(dir)) {
    EXPECT_EQ(k.find(id_hex(1)), std::string::npos) << "left behind: " << k;
  }
  // 3 bookkeeping keys + index + age + 12 modules + 2 models + seal.
  EXPECT_EQ(all_keys(dir).size(), 3u + 1 + 1 + 12 + 2 + 1);
  {
    auto store = CheckpointStore::open(dir);
    store.remove(2);
    EXPECT_FALSE(store.latest_id());
    EXPECT_THROW(store.load_latest(), InputError);
  }
  EXPECT_EQ(all_keys(dir), (std::vector<std::string>{"!format", "!next"}));
}

TEST(Store, RemovingAnUnknownIdIsRefusedAndChangesNothing) {
  const auto dir = scratch_dir("remove_unknown");
  auto store = CheckpointStore::open(dir);
  store.write(make_synthetic(1, small_shape()));
  const auto msg = expect_refusal([&] { store.remove(5); });
  EXPECT_NE(msg.find("no such checkpoint"), std::string::npos) << msg;
  EXPECT_EQ(store.list().size(), 1u);
  EXPECT_EQ(store.latest_id(), 1u);
  EXPECT_NO_THROW(store.verify(1));
}

TEST(Store, KeepNewestPrunesInOneBatch) {
  const auto dir = scratch_dir("keep");
  auto store = CheckpointStore::open(dir);
  for (std::uint64_t s = 1; s <= 5; ++s) store.write(make_synthetic(s, small_shape()));
  EXPECT_EQ(store.keep_newest(2), 3u);
  const auto metas = store.list();
  ASSERT_EQ(metas.size(), 2u);
  EXPECT_EQ(metas[0].id(), 4u);
  EXPECT_EQ(store.keep_newest(2), 0u);
  EXPECT_EQ(store.keep_newest(0), 2u);
  EXPECT_FALSE(store.latest_id());
}

TEST(Store, LoadOfUnknownIdAndEmptyStoreAreRefused) {
  const auto dir = scratch_dir("load_unknown");
  auto store = CheckpointStore::open(dir);
  EXPECT_NE(expect_refusal([&] { store.load_latest(); }).find("holds no checkpoint"), std::string::npos);
  EXPECT_NE(expect_refusal([&] { store.load(3); }).find("no checkpoint 3"), std::string::npos);
}

TEST(Store, BadCheckpointIsRefusedAndNothingIsWritten) {
  const auto dir = scratch_dir("bad_write");
  auto store = CheckpointStore::open(dir);
  store.write(make_synthetic(1, small_shape()));
  Checkpoint bad = make_synthetic(2, small_shape());
  bad.modules[5].mutable_spec()->set_kind("");
  EXPECT_THROW(store.write(bad), InputError);
  Checkpoint dup = make_synthetic(2, small_shape());
  dup.modules.push_back(dup.modules.front());
  EXPECT_THROW(store.write(dup), InputError);
  Checkpoint neg = make_synthetic(2, small_shape());
  neg.meta.set_robot_time_s(-3);
  EXPECT_THROW(store.write(neg), InputError);
  EXPECT_EQ(store.next_id(), 2u);
  EXPECT_EQ(store.list().size(), 1u);
  EXPECT_EQ(store.write(make_synthetic(2, small_shape())), 2u);
}

TEST(Store, StageThenCommit) {
  const auto dir = scratch_dir("stage");
  auto store = CheckpointStore::open(dir);
  const Checkpoint full = make_synthetic(11, small_shape());
  CheckpointBuilder b(full.meta.robot_time_s(), full.meta.wall_time_unix_ms(), full.meta.age_days(), full.meta.note());
  std::vector<std::string> names;
  for (const auto& r : full.modules) names.push_back(r.spec().name());
  b.expect(names);
  for (const auto& [n, bytes] : full.models) b.add_model(n, bytes);
  b.set_age_state(full.age_state);
  // Records arrive in any order, as actors answer.
  for (std::size_t i = full.modules.size(); i-- > 1;) b.add_module(full.modules[i]);
  const auto msg = expect_refusal([&] { store.commit(b); });
  EXPECT_NE(msg.find("1 expected module(s) have not reported (first 'm000000')"), std::string::npos) << msg;
  EXPECT_TRUE(store.list().empty());
  EXPECT_EQ(store.next_id(), 1u);
  b.add_module(full.modules[0]);
  const auto id = store.commit(b);
  EXPECT_EQ(difference(store.load(id), full), "");
}

TEST(Store, ReadOnlyStoreLoadsButRefusesChanges) {
  const auto dir = scratch_dir("read_only");
  {
    auto store = CheckpointStore::open(dir);
    store.write(make_synthetic(1, small_shape()));
  }
  const auto before = snapshot(dir);
  {
    OpenOptions o;
    o.read_only = true;
    auto store = CheckpointStore::open(dir, o);
    EXPECT_EQ(difference(store.load_latest(), make_synthetic(1, small_shape())), "");
    EXPECT_THROW(store.write(make_synthetic(2, small_shape())), InputError);
    EXPECT_THROW(store.remove(1), InputError);
    EXPECT_THROW(store.flush(), InputError);
  }
  EXPECT_EQ(testing::changed_files(before, snapshot(dir)), "");
}

TEST(Store, RefusesPathsThatAreNotCheckpointDirectories) {
  const auto base = scratch_dir("paths");
  std::filesystem::create_directories(base);
  const auto file = base + "/plain_file";
  std::ofstream(file) << "hello";
  EXPECT_NE(expect_refusal([&] { CheckpointStore::open(file); }).find("not a directory"), std::string::npos);
  const auto full = base + "/full";
  std::filesystem::create_directories(full);
  std::ofstream(full + "/notes.txt") << "mine";
  const auto before = snapshot(full);
  EXPECT_NE(expect_refusal([&] { CheckpointStore::open(full); }).find("no CURRENT file"), std::string::npos);
  EXPECT_EQ(testing::changed_files(before, snapshot(full)), "");
  OpenOptions no_create;
  no_create.create_if_missing = false;
  EXPECT_THROW(CheckpointStore::open(base + "/absent", no_create), InputError);
  EXPECT_FALSE(std::filesystem::exists(base + "/absent"));
  EXPECT_THROW(CheckpointStore::open(""), InputError);
}

TEST(Store, SecondWriterIsRefused) {
  const auto dir = scratch_dir("two_writers");
  auto store = CheckpointStore::open(dir);
  store.write(make_synthetic(1, small_shape()));
  const auto msg = expect_refusal([&] { CheckpointStore::open(dir); });
  EXPECT_NE(msg.find("another process"), std::string::npos) << msg;
  EXPECT_EQ(store.write(make_synthetic(2, small_shape())), 2u);
}

TEST(Store, ReadOnlyOpenWhileAWriterHoldsTheStore) {
  const auto dir = scratch_dir("reader_beside_writer");
  auto writer = CheckpointStore::open(dir);
  writer.write(make_synthetic(1, small_shape()));
  OpenOptions o;
  o.read_only = true;
  auto reader = CheckpointStore::open(dir, o);  // e.g. `cog checkpoint ls` while the robot runs
  EXPECT_EQ(reader.latest_id(), 1u);
  writer.write(make_synthetic(2, small_shape()));
  EXPECT_EQ(reader.list().size(), 1u);  // the reader sees the store as it was when opened
  EXPECT_EQ(difference(reader.load(1), make_synthetic(1, small_shape())), "");
}

TEST(Store, TenThousandModules) {
  const auto dir = scratch_dir("large");
  SyntheticShape shape;
  shape.modules = 10000;
  shape.models = 8;
  const Checkpoint cp = make_synthetic(42, shape);
  {
    auto store = CheckpointStore::open(dir);
    EXPECT_EQ(store.write(cp), 1u);
    store.flush();
  }
  auto store = CheckpointStore::open(dir);  // verifies everything on open
  const auto back = store.load_latest();
  EXPECT_EQ(back.meta.module_count(), 10000u);
  EXPECT_EQ(difference(back, cp), "");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cog::persistence
