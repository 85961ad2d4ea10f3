#include "persistence/checkpoint_store.hpp"

#include <rocksdb/db.h>
#include <rocksdb/env.h>
#include <rocksdb/iterator.h>
#include <rocksdb/options.h>
#include <rocksdb/write_batch.h>

#include <cstdarg>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "common/check.hpp"
#include "persistence/store_keys.hpp"

namespace cog::persistence {

namespace {

namespace fs = std::filesystem;

/// Discards RocksDB's info log, so that the read-only inspection creates no LOG file.
class NullLogger : public rocksdb::Logger {
 public:
  using rocksdb::Logger::Logv;
  void Logv(const char*, va_list) override {}
};

[[noreturn]] void refuse(const std::string& dir, const std::string& what) {
  throw InputError("checkpoint store '" + dir + "': " + what);
}

[[noreturn]] void refuse_corrupt(const std::string& dir, const std::string& what) {
  refuse(dir, "corrupt database (" + what + "); refusing to use it");
}

[[noreturn]] void refuse_status(const std::string& dir, const rocksdb::Status& s) {
  if (s.IsCorruption()) refuse_corrupt(dir, s.ToString());
  refuse(dir, "corrupt or unreadable database (" + s.ToString() + "); refusing to use it");
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

std::string_view view(const rocksdb::Slice& s) { return {s.data(), s.size()}; }

/// Exclusive upper bound of the keys starting with prefix (prefix's last byte + 1).
std::string prefix_end(std::string prefix) {
  COG_CHECK(!prefix.empty() && static_cast<unsigned char>(prefix.back()) != 0xff, "prefix_end");
  prefix.back() = static_cast<char>(prefix.back() + 1);
  return prefix;
}

rocksdb::ReadOptions read_options() {
  rocksdb::ReadOptions r;
  r.verify_checksums = true;
  return r;
}

/// Verifies (and optionally builds) one checkpoint from its index entry and its data
/// entries fed in key order. Every failure is a "corrupt database" InputError.
class CheckpointReader {
 public:
  CheckpointReader(const std::string& dir, std::uint64_t id, std::string_view index_key,
                   std::string_view index_value, Checkpoint* out)
      : dir_(dir), id_(id), out_(out) {
    if (!meta_.ParseFromArray(index_value.data(), static_cast<int>(index_value.size())))
      bail("its index entry does not parse");
    if (meta_.id() != id) bail("its index entry names id " + std::to_string(meta_.id()));
    hasher_.add(index_key, index_value);
    if (out_) out_->meta = meta_;
  }

  void feed(const keys::DataKey& k, std::string_view key, std::string_view value) {
    if (sealed_) bail("entries after its seal");
    switch (k.kind) {
      case 'a':
        if (seen_age_) bail("two age entries");
        seen_age_ = true;
        hasher_.add(key, value);
        if (out_) out_->age_state.assign(value);
        break;
      case 'm': {
        if (!seen_age_) bail("no age entry");
        hasher_.add(key, value);
        ++modules_;
        msg::ModuleRecord local;
        msg::ModuleRecord& rec = out_ ? out_->modules.emplace_back() : local;
        if (!rec.ParseFromArray(value.data(), static_cast<int>(value.size())))
          bail("module record '" + k.name + "' does not parse");
        if (rec.spec().name() != k.name) bail("module record under '" + k.name + "' names '" + rec.spec().name() + "'");
        break;
      }
      case 'r':
        if (!seen_age_) bail("no age entry");
        hasher_.add(key, value);
        ++models_;
        if (out_) out_->models.emplace(k.name, std::string(value));
        break;
      case 's': {
        auto seal = decode_seal(value);
        if (!seal) bail("its seal is unreadable");
        if (!seen_age_) bail("no age entry");
        if (seal->checksum != hasher_.value()) {
          std::ostringstream os;
          os << "checksum mismatch: sealed " << std::hex << seal->checksum << ", computed " << hasher_.value();
          bail(os.str());
        }
        if (seal->module_count != modules_ || seal->model_count != models_ || meta_.module_count() != modules_)
          bail("counts mismatch: sealed " + std::to_string(seal->module_count) + " modules and " +
               std::to_string(seal->model_count) + " models, index says " + std::to_string(meta_.module_count()) +
               ", found " + std::to_string(modules_) + " and " + std::to_string(models_));
        sealed_ = true;
        break;
      }
      default:
        bail("an entry of unknown kind");
    }
  }

  void finish() const {
    if (!sealed_) bail("it has no seal");
  }

 private:
  [[noreturn]] void bail(const std::string& what) const {
    refuse_corrupt(dir_, "checkpoint " + std::to_string(id_) + ": " + what);
  }

  const std::string& dir_;
  std::uint64_t id_;
  Checkpoint* out_;
  msg::CheckpointMeta meta_;
  EntryHasher hasher_;
  bool seen_age_ = false;
  bool sealed_ = false;
  std::uint32_t modules_ = 0;
  std::uint32_t models_ = 0;
};

/// Reads checkpoint id from db through a CheckpointReader; InputError when absent.
void read_checkpoint(rocksdb::DB* db, const std::string& dir, std::uint64_t id, Checkpoint* out) {
  const std::string ikey = keys::index(id);
  std::string ivalue;
  rocksdb::Status s = db->Get(read_options(), ikey, &ivalue);
  if (s.IsNotFound()) refuse(dir, "no checkpoint " + std::to_string(id));
  if (!s.ok()) refuse_status(dir, s);
  CheckpointReader reader(dir, id, ikey, ivalue, out);
  const std::string prefix = keys::data_prefix(id);
  const std::string end = prefix_end(prefix);
  rocksdb::Slice upper(end);
  rocksdb::ReadOptions r = read_options();
  r.iterate_upper_bound = &upper;
  std::unique_ptr<rocksdb::Iterator> it(db->NewIterator(r));
  for (it->Seek(prefix); it->Valid(); it->Next()) {
    auto k = keys::parse_data(view(it->key()));
    if (!k || k->id != id) refuse_corrupt(dir, "malformed key '" + printable_key(view(it->key())) + "'");
    reader.feed(*k, view(it->key()), view(it->value()));
  }
  if (!it->status().ok()) refuse_status(dir, it->status());
  reader.finish();
}

/// Ids and metas of the index, ascending.
std::map<std::uint64_t, std::string> read_index(rocksdb::DB* db, const std::string& dir) {
  std::map<std::uint64_t, std::string> out;
  const std::string prefix = keys::index_prefix();
  std::unique_ptr<rocksdb::Iterator> it(db->NewIterator(read_options()));
  for (it->Seek(prefix); it->Valid(); it->Next()) {
    std::string_view key = view(it->key());
    if (!starts_with(key, prefix)) refuse_corrupt(dir, "unexpected key '" + printable_key(key) + "'");
    auto id = keys::parse_index(key);
    if (!id) refuse_corrupt(dir, "malformed index key '" + printable_key(key) + "'");
    out.emplace(*id, std::string(view(it->value())));
  }
  if (!it->status().ok()) refuse_status(dir, it->status());
  return out;
}

/// What the inspection of an existing database found.
struct Inspection {
  bool fresh = false;  // no keys at all: a database we created but never marked
  std::uint64_t next = 1;
  std::optional<std::uint64_t> latest;
};

/// Checks an open database for being ours, of our format and undamaged (see the header).
Inspection inspect(rocksdb::DB* db, const std::string& dir, bool verify_all) {
  Inspection ins;
  if (verify_all) {
    rocksdb::Status s = db->VerifyChecksum();
    if (!s.ok()) refuse_status(dir, s);
  }
  std::unique_ptr<rocksdb::Iterator> first(db->NewIterator(read_options()));
  first->SeekToFirst();
  if (!first->status().ok()) refuse_status(dir, first->status());
  if (!first->Valid()) {
    ins.fresh = true;
    return ins;
  }
  const rocksdb::ReadOptions r = read_options();
  std::string v;
  rocksdb::Status s = db->Get(r, keys::format_marker(), &v);
  if (s.IsNotFound())
    refuse(dir, "foreign database: it holds keys (first '" + printable_key(view(first->key())) +
                    "') but no cog checkpoint format marker; refusing to use it");
  if (!s.ok()) refuse_status(dir, s);
  auto version = parse_marker(v);
  if (!version) refuse_corrupt(dir, "unreadable format marker '" + printable_key(v) + "'");
  if (*version > kFormatVersion)
    refuse(dir, "newer format: written in format version " + std::to_string(*version) +
                    ", this build reads version " + std::to_string(kFormatVersion) + "; refusing to open it");
  if (*version != kFormatVersion) refuse_corrupt(dir, "unsupported format version " + std::to_string(*version));

  s = db->Get(r, keys::next_id(), &v);
  if (!s.ok() && !s.IsNotFound()) refuse_status(dir, s);
  auto next = s.ok() ? decode_u64(v) : std::nullopt;
  if (!next || *next == 0) refuse_corrupt(dir, "'!next' is missing or unreadable");
  ins.next = *next;
  s = db->Get(r, keys::latest(), &v);
  if (!s.ok() && !s.IsNotFound()) refuse_status(dir, s);
  if (s.ok()) {
    auto latest = decode_u64(v);
    if (!latest) refuse_corrupt(dir, "'!latest' is unreadable");
    ins.latest = *latest;
  }

  const auto index = read_index(db, dir);
  for (const auto& [id, meta] : index)
    if (id == 0 || id >= ins.next) refuse_corrupt(dir, "checkpoint " + std::to_string(id) + " is not below '!next'");
  const std::optional<std::uint64_t> newest =
      index.empty() ? std::nullopt : std::optional<std::uint64_t>(index.rbegin()->first);
  if (newest != ins.latest) refuse_corrupt(dir, "'!latest' does not name the newest checkpoint");

  if (!verify_all) {
    for (const auto& [id, meta] : index) {
      s = db->Get(r, keys::seal(id), &v);
      if (!s.ok() && !s.IsNotFound()) refuse_status(dir, s);
      if (!s.ok() || !decode_seal(v)) refuse_corrupt(dir, "checkpoint " + std::to_string(id) + " has no readable seal");
    }
    return ins;
  }

  // Every key before the index: bookkeeping or data of an indexed checkpoint, each
  // checkpoint complete and matching its seal.
  std::set<std::uint64_t> seen;
  std::optional<CheckpointReader> reader;
  std::uint64_t reader_id = 0;
  std::unique_ptr<rocksdb::Iterator> it(db->NewIterator(r));
  for (it->SeekToFirst(); it->Valid(); it->Next()) {
    std::string_view key = view(it->key());
    if (starts_with(key, keys::index_prefix())) break;
    if (key == keys::format_marker() || key == keys::next_id() || key == keys::latest()) continue;
    auto k = keys::parse_data(key);
    if (!k) refuse_corrupt(dir, "unexpected key '" + printable_key(key) + "'");
    if (!reader || reader_id != k->id) {
      if (reader) reader->finish();
      auto found = index.find(k->id);
      if (found == index.end())
        refuse_corrupt(dir, "data of checkpoint " + std::to_string(k->id) + " which has no index entry");
      if (seen.count(k->id)) refuse_corrupt(dir, "checkpoint " + std::to_string(k->id) + " is interleaved");
      reader.reset();
      reader.emplace(dir, k->id, keys::index(k->id), found->second, nullptr);
      reader_id = k->id;
      seen.insert(k->id);
    }
    reader->feed(*k, key, view(it->value()));
  }
  if (!it->status().ok()) refuse_status(dir, it->status());
  if (reader) reader->finish();
  for (const auto& [id, meta] : index)
    if (!seen.count(id)) refuse_corrupt(dir, "checkpoint " + std::to_string(id) + " has an index entry but no data");
  return ins;
}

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
