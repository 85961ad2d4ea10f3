#include "persistence/checkpoint_store.hpp"

#include <rocksdb/db.h>
#include <rocksdb/env.h>
#include <rocksdb/iterator.h>
#include <rocksdb/options.h>
#include <rocksdb/write_batch.h>

#include <cstdarg>
#include <filesystem>
#include <map>

#include "common/check.hpp"
#include "persistence/store_inspect.hpp"
#include "persistence/store_keys.hpp"

namespace cog::persistence {

namespace {

namespace fs = std::filesystem;
using namespace detail;

/// Discards RocksDB's info log, so that the read-only inspection creates no LOG file.
class NullLogger : public rocksdb::Logger {
 public:
  using rocksdb::Logger::Logv;
  void Logv(const char*, va_list) override {}
};

/// Adds to batch the deletion of checkpoint id's index entry and data keys.
void delete_checkpoint(rocksdb::DB* db, const std::string& dir, std::uint64_t id, rocksdb::WriteBatch& batch) {
  batch.Delete(keys::index(id));
  const std::string prefix = keys::data_prefix(id);
  const std::string end = prefix_end(prefix);
  rocksdb::Slice upper(end);
  rocksdb::ReadOptions r = read_options();
  r.iterate_upper_bound = &upper;
  std::unique_ptr<rocksdb::Iterator> it(db->NewIterator(r));
  for (it->Seek(prefix); it->Valid(); it->Next()) batch.Delete(it->key());
  if (!it->status().ok()) refuse_status(dir, it->status());
}

rocksdb::Options base_options() {
  rocksdb::Options o;
  o.create_if_missing = false;
  o.paranoid_checks = true;
  o.keep_log_file_num = 2;
  // A torn last WAL record is what a crash mid-write leaves and is dropped (that write
  // never committed); damage anywhere else in the WAL is reported, not silently cut.
  o.wal_recovery_mode = rocksdb::WALRecoveryMode::kTolerateCorruptedTailRecords;
  return o;
}

}  // namespace

CheckpointStore::~CheckpointStore() = default;
CheckpointStore::CheckpointStore(CheckpointStore&&) noexcept = default;
CheckpointStore& CheckpointStore::operator=(CheckpointStore&&) noexcept = default;

CheckpointStore CheckpointStore::open(const std::string& dir, const OpenOptions& options) {
  COG_REQUIRE(!dir.empty(), "checkpoint store: empty directory name");
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  const bool exists = fs::exists(st);
  if (exists && !fs::is_directory(st)) refuse(dir, "exists and is not a directory");
  const bool has_current = exists && fs::exists(fs::path(dir) / "CURRENT", ec);

  CheckpointStore store;
  store.dir_ = dir;
  store.read_only_ = options.read_only;
  Inspection ins;
  if (!has_current) {
    if (exists && !fs::is_empty(dir, ec))
      refuse(dir, "is not empty and holds no RocksDB database (no CURRENT file); refusing to use it");
    if (!options.create_if_missing || options.read_only) refuse(dir, "no checkpoint database here");
    fs::create_directories(dir, ec);
    if (ec) refuse(dir, "cannot create the directory (" + ec.message() + ")");
    ins.fresh = true;
    rocksdb::Options o = base_options();
    o.create_if_missing = true;
    rocksdb::DB* raw = nullptr;
    rocksdb::Status s = rocksdb::DB::Open(o, dir, &raw);
    if (!s.ok()) refuse(dir, "cannot create the database (" + s.ToString() + ")");
    store.db_.reset(raw);
  } else {
    // Inspect read-only first: nothing on disk changes if the database is refused.
    std::vector<std::string> families;
    rocksdb::Options ro = base_options();
    ro.info_log = std::make_shared<NullLogger>();
    rocksdb::Status s = rocksdb::DB::ListColumnFamilies(rocksdb::DBOptions(ro), dir, &families);
    if (!s.ok()) refuse_status(dir, s);
    if (families.size() != 1)
      refuse(dir, "foreign database: it has " + std::to_string(families.size()) +
                      " column families, a cog checkpoint database has only 'default'; refusing to use it");
    rocksdb::DB* raw = nullptr;
    s = rocksdb::DB::OpenForReadOnly(ro, dir, &raw);
    if (!s.ok()) refuse_status(dir, s);
    std::unique_ptr<rocksdb::DB> check(raw);
    ins = inspect(check.get(), dir, options.verify_all);
    if (options.read_only) {
      store.db_ = std::move(check);
      store.next_ = ins.next;
      store.latest_ = ins.latest;
      return store;
    }
    check.reset();
    raw = nullptr;
    s = rocksdb::DB::Open(base_options(), dir, &raw);
    if (!s.ok()) refuse(dir, "cannot open the database for writing, is another process using it? (" + s.ToString() + ")");
    store.db_.reset(raw);
  }
  if (ins.fresh) {
    rocksdb::WriteBatch batch;
    batch.Put(keys::format_marker(), marker_value(kFormatVersion));
    batch.Put(keys::next_id(), encode_u64(1));
    rocksdb::WriteOptions w;
    w.sync = true;
    rocksdb::Status s = store.db_->Write(w, &batch);
    if (!s.ok()) throw StoreError("checkpoint store '" + dir + "': cannot write the format marker (" + s.ToString() + ")");
  }
  store.next_ = ins.next;
  store.latest_ = ins.latest;
  return store;
}

void CheckpointStore::require_writable(const char* what) const {
  COG_REQUIRE(!read_only_, "checkpoint store '" << dir_ << "': opened read-only, cannot " << what);
}

std::uint64_t CheckpointStore::write(const Checkpoint& cp) { return commit(CheckpointBuilder::from(cp)); }

std::uint64_t CheckpointStore::commit(const CheckpointBuilder& staged) {
  require_writable("write a checkpoint");
  if (!staged.complete()) {
    auto missing = staged.missing();
    refuse(dir_, "cannot commit: " + std::to_string(missing.size()) + " expected module(s) have not reported (first '" +
                     missing.front() + "')");
  }
  const std::uint64_t id = next_;
  msg::CheckpointMeta meta = staged.meta();
  meta.set_id(id);
  const std::string meta_bytes = meta.SerializeAsString();
  EntryHasher h;
  rocksdb::WriteBatch batch(static_cast<std::size_t>(staged.staged_bytes() + 64 * (staged.module_count() + 8)));
  auto put = [&](const std::string& key, const std::string& value) {
    h.add(key, value);
    batch.Put(key, value);
  };
  put(keys::index(id), meta_bytes);
  put(keys::age(id), staged.age_state());
  for (const auto& [name, bytes] : staged.module_bytes()) put(keys::module(id, name), bytes);
  for (const auto& [name, bytes] : staged.models()) put(keys::model(id, name), bytes);
  Seal seal{h.value(), static_cast<std::uint32_t>(staged.module_count()),
            static_cast<std::uint32_t>(staged.models().size())};
  batch.Put(keys::seal(id), encode_seal(seal));
  batch.Put(keys::latest(), encode_u64(id));
  batch.Put(keys::next_id(), encode_u64(id + 1));
  rocksdb::WriteOptions w;
  w.sync = true;
  rocksdb::Status s = db_->Write(w, &batch);
  if (!s.ok()) throw StoreError("checkpoint store '" + dir_ + "': writing checkpoint failed (" + s.ToString() + ")");
  next_ = id + 1;
  latest_ = id;
  return id;
}

std::vector<msg::CheckpointMeta> CheckpointStore::list() const {
  std::vector<msg::CheckpointMeta> out;
  for (const auto& [id, bytes] : read_index(db_.get(), dir_)) {
    msg::CheckpointMeta& m = out.emplace_back();
    if (!m.ParseFromString(bytes) || m.id() != id)
      refuse_corrupt(dir_, "checkpoint " + std::to_string(id) + ": its index entry does not parse");
  }
  return out;
}

Checkpoint CheckpointStore::load(std::uint64_t id) const {
  Checkpoint cp;
  read_checkpoint(db_.get(), dir_, id, &cp);
  return cp;
}

Checkpoint CheckpointStore::load_latest() const {
  if (!latest_) refuse(dir_, "holds no checkpoint");
  return load(*latest_);
}

void CheckpointStore::verify(std::uint64_t id) const { read_checkpoint(db_.get(), dir_, id, nullptr); }

std::size_t CheckpointStore::keep_newest(std::size_t keep) {
  require_writable("remove checkpoints");
  const auto index = read_index(db_.get(), dir_);
  if (index.size() <= keep) return 0;
  const std::size_t drop = index.size() - keep;
  rocksdb::WriteBatch batch;
  std::optional<std::uint64_t> newest;
  std::size_t n = 0;
  for (const auto& [id, meta] : index) {
    if (n++ < drop) {
      delete_checkpoint(db_.get(), dir_, id, batch);
    } else {
      newest = id;
    }
  }
  if (newest) batch.Put(keys::latest(), encode_u64(*newest));
  else batch.Delete(keys::latest());
  rocksdb::WriteOptions w;
  w.sync = true;
  rocksdb::Status s = db_->Write(w, &batch);
  if (!s.ok()) throw StoreError("checkpoint store '" + dir_ + "': removing checkpoints failed (" + s.ToString() + ")");
  latest_ = newest;
  return drop;
}

void CheckpointStore::remove(std::uint64_t id) {
  require_writable("remove a checkpoint");
  const auto index = read_index(db_.get(), dir_);
  if (!index.count(id)) refuse(dir_, "cannot remove checkpoint " + std::to_string(id) + ": no such checkpoint");
  rocksdb::WriteBatch batch;
  delete_checkpoint(db_.get(), dir_, id, batch);
  std::optional<std::uint64_t> newest;
  for (const auto& [other, meta] : index)
    if (other != id) newest = other;
  if (newest) batch.Put(keys::latest(), encode_u64(*newest));
  else batch.Delete(keys::latest());
  rocksdb::WriteOptions w;
  w.sync = true;
  rocksdb::Status s = db_->Write(w, &batch);
  if (!s.ok()) throw StoreError("checkpoint store '" + dir_ + "': removing checkpoint failed (" + s.ToString() + ")");
  latest_ = newest;
}

void CheckpointStore::flush() {
  require_writable("flush");
  rocksdb::Status s = db_->Flush(rocksdb::FlushOptions());
  if (!s.ok()) throw StoreError("checkpoint store '" + dir_ + "': flush failed (" + s.ToString() + ")");
}

}  // namespace cog::persistence
