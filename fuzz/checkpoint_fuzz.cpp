// Checkpoint records read back from RocksDB: the input is a set of key/value entries (and
// a flag) written into a database — as a damaged disk, a foreign tool or an older build
// could leave it — which is then read as CheckpointStore::open and load do: the
// inspection (marker, format, bookkeeping, index, every checkpoint against its seal),
// each checkpoint in full, and the restore checks a node runs before spawning anything
// (known kinds, dangling connections, each module's parameters declared by its kind).
// With the flag set the harness seals each indexed checkpoint correctly first, so that
// mutations reach the records behind the checksum.
#include <rocksdb/db.h>
#include <rocksdb/env.h>
#include <rocksdb/write_batch.h>

#include <map>
#include <memory>

#include "actors/generic_kinds.hpp"
#include "fuzz/fuzz.hpp"
#include "persistence/checkpoint_store.hpp"
#include "persistence/store_inspect.hpp"
#include "persistence/store_keys.hpp"
#include "persistence/synthetic.hpp"

namespace {

namespace p = cog::persistence;

// One in-memory database for the whole run (opening one costs ~100 ms under ASan). Each
// input deletes the last one's entries; every 256 inputs a compaction drops the tombstones
// (each read would wade through them). Never destroyed at exit: RocksDB's own statics may
// be gone by then.
rocksdb::DB* db() {
  static rocksdb::DB* db = [] {
    rocksdb::Options o;
    o.env = rocksdb::NewMemEnv(rocksdb::Env::Default());
    o.create_if_missing = true;
    o.paranoid_checks = true;
    o.disable_auto_compactions = true;
    // Small memtables: each compaction starts a new one, and its arena is touched afresh.
    o.write_buffer_size = 1 << 20;
    o.arena_block_size = 64 << 10;
    o.stats_dump_period_sec = 0;
    o.stats_persist_period_sec = 0;
    rocksdb::DB* d = nullptr;
    if (!rocksdb::DB::Open(o, "/fuzz", &d).ok()) std::abort();
    return d;
  }();
  return db;
}

// Replaces the database's entries by `kv`.
void store(rocksdb::DB* d, const std::map<std::string, std::string>& kv) {
  static std::vector<std::string> last;
  static int writes = 0;
  rocksdb::WriteBatch batch;
  for (const auto& k : last) batch.Delete(k);
  last.clear();
  for (const auto& [k, v] : kv) {
    batch.Put(k, v);
    last.push_back(k);
  }
  rocksdb::WriteOptions w;
  w.disableWAL = true;
  if (!d->Write(w, &batch).ok()) std::abort();
  if (++writes % 256 == 0 && !d->CompactRange(rocksdb::CompactRangeOptions(), nullptr, nullptr).ok()) std::abort();
}

// The seal a correct writer would have put after checkpoint id's entries in `kv`.
std::string seal_for(const std::map<std::string, std::string>& kv, std::uint64_t id) {
  p::EntryHasher h;
  p::Seal s;
  const auto ikey = p::keys::index(id);
  if (auto i = kv.find(ikey); i != kv.end()) h.add(i->first, i->second);
  const auto prefix = p::keys::data_prefix(id);
  for (auto it = kv.lower_bound(prefix); it != kv.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it) {
    auto k = p::keys::parse_data(it->first);
    if (!k || k->kind == 's') continue;
    h.add(it->first, it->second);
    s.module_count += k->kind == 'm';
    s.model_count += k->kind == 'r';
  }
  s.checksum = h.value();
  return p::encode_seal(s);
}

// Input: a flag byte (bit 0: reseal), then entries (key: 1-byte length, value: 2-byte length).
std::map<std::string, std::string> entries(const std::uint8_t* data, std::size_t size, bool& reseal) {
  cog::fuzz::InputReader in(data, size);
  reseal = in.byte() & 1;
  std::map<std::string, std::string> kv;
  while (!in.empty()) {
    auto key = in.string(1);
    kv[key] = in.string(2);
  }
  if (reseal)
    for (const auto& [k, v] : std::map<std::string, std::string>(kv))
      if (auto id = p::keys::parse_index(k)) kv[p::keys::seal(*id)] = seal_for(kv, *id);
  return kv;
}

const cog::actors::KindRegistry& kinds() {
  static const cog::actors::KindRegistry reg = [] {
    cog::actors::KindRegistry r;
    cog::actors::register_generic_kinds(r);
    return r;
  }();
  return reg;
}

// What a node does with a stored database before it spawns anything.
void read_back(rocksdb::DB* d) {
  const std::string dir = "fuzz";
  p::detail::inspect(d, dir, true);
  for (const auto& entry : p::detail::read_index(d, dir)) {
    const auto id = entry.first;
    p::Checkpoint cp;
    cog::fuzz::guard([&] {
      p::detail::read_checkpoint(d, dir, id, &cp);
      p::require_restorable(cp, [](const std::string& k) { return kinds().has(k); });
      for (const auto& m : cp.modules) kinds().get(m.spec().kind()).declare(m.spec());
    });
  }
}

// A checkpoint of generic modules (signal "src" → accumulator "acc") as a store writes it.
p::Checkpoint generic_checkpoint() {
  p::CheckpointBuilder b(12.5, 1700000000000, 3.25, "seed");
  cog::msg::ModuleRecord src, acc;
  src.mutable_spec()->set_kind("signal");
  src.mutable_spec()->set_name("src");
  (*src.mutable_spec()->mutable_params())["rate"] = "10";
  auto* c = src.add_connections();
  c->set_src_module("src");
  c->set_src_port("STATE.out");
  c->set_dst_module("acc");
  c->set_dst_port("STATE.in");
  acc.mutable_spec()->set_kind("accumulator");
  acc.mutable_spec()->set_name("acc");
  acc.set_param_memory(std::string(16, '\x01'));
  b.add_module(src);
  b.add_module(acc);
  b.add_model("_PCMod/0x00000001", "model bytes");
  b.set_age_state("age");
  p::Checkpoint cp;
  cp.meta = b.meta();
  for (const auto& [name, bytes] : b.module_bytes()) cp.modules.emplace_back().ParseFromString(bytes);
  cp.models = b.models();
  cp.age_state = b.age_state();
  return cp;
}

// Seeds: stores holding that checkpoint (and a synthetic one) in this harness' input format.
std::vector<std::string> seeds() {
  p::SyntheticShape shape;
  shape.modules = 3;
  shape.models = 1;
  shape.model_bytes = 64;
  shape.max_param_bytes = 256;
  std::vector<std::string> out;
  for (const auto& cp : {generic_checkpoint(), p::make_synthetic(1, shape)}) {
    std::map<std::string, std::string> kv;
    kv[p::keys::format_marker()] = p::marker_value(p::kFormatVersion);
    kv[p::keys::next_id()] = p::encode_u64(2);
    kv[p::keys::latest()] = p::encode_u64(1);
    const auto b = p::CheckpointBuilder::from(cp);
    auto meta = b.meta();
    meta.set_id(1);
    kv[p::keys::index(1)] = meta.SerializeAsString();
    kv[p::keys::age(1)] = b.age_state();
    for (const auto& [name, bytes] : b.module_bytes()) kv[p::keys::module(1, name)] = bytes;
    for (const auto& [name, bytes] : b.models()) kv[p::keys::model(1, name)] = bytes;
    kv[p::keys::seal(1)] = seal_for(kv, 1);
    std::string s(1, '\x01');  // reseal
    for (const auto& [k, v] : kv) s += cog::fuzz::field(k, 1) + cog::fuzz::field(v, 2);
    out.push_back(s);
  }
  return out;
}

}  // namespace

COG_FUZZ_INITIALIZE(seeds)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bool reseal = false;
  const auto kv = entries(data, size, reseal);
  auto* d = db();
  store(d, kv);
  cog::fuzz::guard([&] { read_back(d); });
  return 0;
}
