// Damaged, foreign and newer-format databases: each is refused with its own clear
// message, and the refusal changes nothing on disk (byte-exact directory snapshots).
#include <gtest/gtest.h>
#include <rocksdb/db.h>

#include <filesystem>
#include <fstream>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "persistence/checkpoint_store.hpp"
#include "persistence/store_keys.hpp"
#include "persistence/synthetic.hpp"
#include "persistence/test_util.hpp"

namespace cog::persistence {
namespace {

namespace fs = std::filesystem;
using testing::scratch_dir;
using testing::snapshot;

SyntheticShape shape() {
  SyntheticShape s;
  s.modules = 40;
  s.models = 2;
  s.model_bytes = 300;
  return s;
}

/// A store in dir holding checkpoints 1 and 2, flushed to SST files.
void make_store(const std::string& dir) {
  auto store = CheckpointStore::open(dir);
  store.write(make_synthetic(1, shape()));
  store.write(make_synthetic(2, shape()));
  store.flush();
}

/// Runs f on the raw database in dir, then closes it.
void with_raw_db(const std::string& dir, const std::function<void(rocksdb::DB&)>& f,
                 bool create = false) {
  rocksdb::Options o;
  o.create_if_missing = create;
  rocksdb::DB* raw = nullptr;
  auto s = rocksdb::DB::Open(o, dir, &raw);
  ASSERT_TRUE(s.ok()) << s.ToString();
  std::unique_ptr<rocksdb::DB> db(raw);
  f(*db);
  ASSERT_TRUE(db->Flush(rocksdb::FlushOptions()).ok());
}

/// Overwrites n bytes of file p at offset (clamped to fit) with seeded garbage.
void garble(const fs::path& p, std::size_t offset, std::size_t n, std::uint64_t seed) {
  const auto size = fs::file_size(p);
  ASSERT_GT(size, 0u) << p;
  if (n > size) n = size;
  if (offset + n > size) offset = size - n;
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(offset));
  Rng rng(seed);
  for (std::size_t i = 0; i < n; ++i) f.put(static_cast<char>(rng.next_u64() & 0xff));
}

/// The files in dir whose names start with prefix or end with suffix.
std::vector<fs::path> files(const std::string& dir, const std::string& prefix, const std::string& suffix = "") {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if ((!prefix.empty() && n.rfind(prefix, 0) == 0) ||
        (!suffix.empty() && n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0))
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Opens dir expecting a refusal; checks the message holds `want` and that nothing on
/// disk changed. Returns the message.
std::string refused(const std::string& dir, const std::string& want, const OpenOptions& o = {}) {
  const auto before = snapshot(dir);
  std::string msg;
  try {
    CheckpointStore::open(dir, o);
    ADD_FAILURE() << "opened a database that should be refused: " << dir;
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find(want), std::string::npos) << "message: " << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
  EXPECT_EQ(testing::changed_files(before, snapshot(dir)), "") << "refused open changed files in " << dir;
  return msg;
}

TEST(Damaged, IntactStoreOpensAndVerifies) {
  const auto dir = scratch_dir("intact");
  make_store(dir);
  ASSERT_FALSE(files(dir, "", ".sst").empty());
  auto store = CheckpointStore::open(dir);
  EXPECT_EQ(difference(store.load(1), make_synthetic(1, shape())), "");
}

TEST(Damaged, ForeignDatabaseIsRefused) {
  const auto dir = scratch_dir("foreign");
  with_raw_db(
      dir, [](rocksdb::DB& db) { ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), "user:1", "alice").ok()); }, true);
  const auto msg = refused(dir, "foreign database");
  EXPECT_NE(msg.find("first 'user:1'"), std::string::npos) << msg;
}

TEST(Damaged, ForeignDatabaseWithColumnFamiliesIsRefused) {
  const auto dir = scratch_dir("foreign_cf");
  with_raw_db(
      dir,
      [](rocksdb::DB& db) {
        rocksdb::ColumnFamilyHandle* h = nullptr;
        ASSERT_TRUE(db.CreateColumnFamily(rocksdb::ColumnFamilyOptions(), "extra", &h).ok());
        ASSERT_TRUE(db.DestroyColumnFamilyHandle(h).ok());
      },
      true);
  refused(dir, "foreign database: it has 2 column families");
}

TEST(Damaged, NewerFormatIsRefused) {
  const auto dir = scratch_dir("newer");
  make_store(dir);
  with_raw_db(dir, [](rocksdb::DB& db) {
    ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::format_marker(), marker_value(kFormatVersion + 1)).ok());
  });
  refused(dir, "newer format: written in format version 2, this build reads version 1");
  with_raw_db(dir, [](rocksdb::DB& db) {
    ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::format_marker(), marker_value(0)).ok());
  });
  refused(dir, "corrupt database (unsupported format version 0)");
}

TEST(Damaged, GarbageInSstIsRefused) {
  const auto dir = scratch_dir("sst");
  make_store(dir);
  const auto ssts = files(dir, "", ".sst");
  ASSERT_FALSE(ssts.empty());
  garble(ssts.front(), fs::file_size(ssts.front()) / 3, 64, 11);
  refused(dir, "corrupt database");
}

TEST(Damaged, GarbageInSstFooterIsRefused) {
  const auto dir = scratch_dir("sst_footer");
  make_store(dir);
  const auto ssts = files(dir, "", ".sst");
  ASSERT_FALSE(ssts.empty());
  garble(ssts.front(), fs::file_size(ssts.front()) - 48, 48, 12);
  refused(dir, "corrupt database");
}

TEST(Damaged, GarbageInManifestIsRefused) {
  const auto dir = scratch_dir("manifest");
  make_store(dir);
  const auto manifests = files(dir, "MANIFEST-");
  ASSERT_EQ(manifests.size(), 1u);
  garble(manifests.front(), fs::file_size(manifests.front()) / 2, 32, 13);
  refused(dir, "corrupt");
}

TEST(Damaged, GarbageInCurrentIsRefused) {
  const auto dir = scratch_dir("current");
  make_store(dir);
  garble(fs::path(dir) / "CURRENT", 0, 64, 14);
  refused(dir, "corrupt");
}

TEST(Damaged, GarbageInTheWalIsRefused) {
  const auto dir = scratch_dir("wal");
  {
    auto store = CheckpointStore::open(dir);  // not flushed: the checkpoints live in the WAL
    store.write(make_synthetic(1, shape()));
    store.write(make_synthetic(2, shape()));
  }
  const auto wals = files(dir, "", ".log");
  ASSERT_EQ(wals.size(), 1u);
  garble(wals.front(), fs::file_size(wals.front()) / 4, 64, 15);
  refused(dir, "corrupt database");
}

TEST(Damaged, ChangedModuleRecordFailsTheChecksum) {
  const auto dir = scratch_dir("value_changed");
  make_store(dir);
  with_raw_db(dir, [](rocksdb::DB& db) {
    auto rec = make_synthetic(1, shape()).modules[3];
    rec.set_param_memory("tampered");
    ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::module(1, rec.spec().name()), rec.SerializeAsString()).ok());
  });
  refused(dir, "corrupt database (checkpoint 1: checksum mismatch");
}

TEST(Damaged, GarbageModuleRecordIsRefused) {
  const auto dir = scratch_dir("value_garbage");
  make_store(dir);
  with_raw_db(dir, [](rocksdb::DB& db) {
    ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::module(2, "m000005"), std::string("\xff\xff\xff\x07", 4)).ok());
  });
  refused(dir, "corrupt database (checkpoint 2: module record 'm000005' does not parse");
}

TEST(Damaged, GarbageMetaIsRefused) {
  const auto dir = scratch_dir("meta_garbage");
  make_store(dir);
  with_raw_db(dir, [](rocksdb::DB& db) {
    ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::index(1), std::string("\x0a\xff", 2)).ok());
  });
  refused(dir, "checkpoint 1: its index entry does not parse");
}

TEST(Damaged, GarbageSealOrMissingSealIsRefused) {
  const auto dir = scratch_dir("seal");
  make_store(dir);
  with_raw_db(dir, [](rocksdb::DB& db) { ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::seal(2), "junk").ok()); });
  refused(dir, "checkpoint 2: its seal is unreadable");
  OpenOptions shallow;
  shallow.verify_all = false;
  refused(dir, "checkpoint 2 has no readable seal", shallow);
  with_raw_db(dir, [](rocksdb::DB& db) { ASSERT_TRUE(db.Delete(rocksdb::WriteOptions(), keys::seal(2)).ok()); });
  refused(dir, "checkpoint 2: it has no seal");
}

TEST(Damaged, GarbageMarkerIsRefused) {
  const auto dir = scratch_dir("marker");
  make_store(dir);
  with_raw_db(dir, [](rocksdb::DB& db) {
    ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::format_marker(), "\x01\x02garbage").ok());
  });
  refused(dir, "unreadable format marker");
}

TEST(Damaged, StrayKeysAreRefused) {
  const auto dir = scratch_dir("stray");
  make_store(dir);
  with_raw_db(dir, [](rocksdb::DB& db) { ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::age(9), "").ok()); });
  refused(dir, "data of checkpoint 9 which has no index entry");
  const auto dir2 = scratch_dir("stray2");
  make_store(dir2);
  with_raw_db(dir2, [](rocksdb::DB& db) { ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), "zzz", "").ok()); });
  refused(dir2, "unexpected key 'zzz'");
}

TEST(Damaged, LatestPointerMismatchIsRefused) {
  const auto dir = scratch_dir("latest");
  make_store(dir);
  with_raw_db(dir, [](rocksdb::DB& db) {
    ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::latest(), encode_u64(1)).ok());
  });
  refused(dir, "'!latest' does not name the newest checkpoint");
}

TEST(Damaged, ShallowOpenDefersTheChecksumToLoad) {
  const auto dir = scratch_dir("shallow");
  make_store(dir);
  with_raw_db(dir, [](rocksdb::DB& db) {
    auto rec = make_synthetic(1, shape()).modules[0];
    rec.set_restarts(rec.restarts() + 1);
    ASSERT_TRUE(db.Put(rocksdb::WriteOptions(), keys::module(1, rec.spec().name()), rec.SerializeAsString()).ok());
  });
  OpenOptions shallow;
  shallow.verify_all = false;
  shallow.read_only = true;
  auto store = CheckpointStore::open(dir, shallow);
  EXPECT_EQ(store.list().size(), 2u);
  EXPECT_THROW(store.verify(1), InputError);
  try {
    store.load(1);
    FAIL() << "damaged checkpoint loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint 1: checksum mismatch"), std::string::npos) << e.what();
  }
  EXPECT_EQ(difference(store.load(2), make_synthetic(2, shape())), "");
}

}  // namespace
}  // namespace cog::persistence
