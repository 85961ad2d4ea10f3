#include "persistence/store_inspect.hpp"

#include <rocksdb/iterator.h>

#include <set>
#include <sstream>

#include "common/check.hpp"
#include "persistence/store_keys.hpp"

namespace cog::persistence::detail {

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

namespace {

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

}  // namespace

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

}  // namespace cog::persistence::detail
