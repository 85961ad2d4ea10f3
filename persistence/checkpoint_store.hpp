#pragma once
// CheckpointStore: checkpoints of sok space in one RocksDB database directory.
//
// On-disk layout (format version 1; one default column family, bytewise key order):
//   "!format"                 "cog-checkpoints v1"               format marker (magic + version)
//   "!next"                   u64 big-endian                     id the next checkpoint gets
//   "!latest"                 u64 big-endian                     id of the newest checkpoint (absent if none)
//   "c/<id>/a"                bytes                              robot-age clock state
//   "c/<id>/m/<module name>"  msg::ModuleRecord                  one per module
//   "c/<id>/r/<model name>"   bytes                              model registry, one per model
//   "c/<id>/s"                seal: "CKS1", u64 checksum, u32 module count, u32 model count
//   "i/<id>"                  msg::CheckpointMeta                index entry, what list() scans
// <id> is 16 lowercase hex digits. The seal's checksum (FNV-1a 64, length-framed) covers
// the index entry and then every "c/<id>/" entry before the seal, in key order.
// A checkpoint (all of its keys, "!latest" and "!next") is written in one WriteBatch
// with sync=true, and removed in one batch, so a crash leaves whole checkpoints only.
//
// Opening first inspects the directory read-only (no files created or changed), and
// refuses with one cog::InputError line a database that is foreign (keys but no
// marker), of a newer format, corrupt (RocksDB reports corruption, a record does not
// parse, a checksum or count mismatches), or in use by another process.
// One CheckpointStore per directory and process; not thread-safe.
//
// Use (the gathering actor stages, a detached worker commits: a 10,000-module commit
// takes ~150 ms of CPU, see checkpoint_bench.cpp, so keep it off control loops):
//   auto store = CheckpointStore::open(dir);
//   CheckpointBuilder b(robot_time_s, wall_time_unix_ms, age_days, "periodic");
//   b.expect(names_of_running_modules);
//   ... b.add_module(record) as each module answers; b.add_model(name, bytes) ...
//   if (b.complete()) store.commit(b);
//   Checkpoint cp = store.load_latest();
//   require_restorable(cp, is_known_kind);   // before spawning anything
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "messages/checkpoint.pb.h"
#include "persistence/checkpoint.hpp"

namespace rocksdb {
class DB;
}

namespace cog::persistence {

/// Thrown when the storage itself fails (I/O error, disk full) while writing.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How to open a store.
struct OpenOptions {
  bool create_if_missing = true;  // create the directory and database when absent
  bool read_only = false;         // list/load only; write/remove/flush are refused
  bool verify_all = true;         // at open, check RocksDB block checksums and every seal (reads all data)
};

class CheckpointStore {
 public:
  /// Opens (or creates) the store in directory dir; see the header comment for refusals.
  static CheckpointStore open(const std::string& dir, const OpenOptions& options = {});
  /// Closes the database.
  ~CheckpointStore();
  /// Movable, not copyable (it owns the open database).
  CheckpointStore(CheckpointStore&&) noexcept;
  CheckpointStore& operator=(CheckpointStore&&) noexcept;
  CheckpointStore(const CheckpointStore&) = delete;
  CheckpointStore& operator=(const CheckpointStore&) = delete;

  /// Validates cp and commits it as a new checkpoint; returns its id.
  std::uint64_t write(const Checkpoint& cp);
  /// Commits a staged checkpoint (refused while expected modules are missing); returns its id.
  std::uint64_t commit(const CheckpointBuilder& staged);
  /// Metas of all checkpoints, ascending id.
  std::vector<msg::CheckpointMeta> list() const;
  /// Loads checkpoint id, verifying its checksum and counts; InputError when unknown or damaged.
  Checkpoint load(std::uint64_t id) const;
  /// Loads the newest checkpoint; InputError when there is none.
  Checkpoint load_latest() const;
  /// Verifies checkpoint id's checksum and counts without building it; InputError when damaged.
  void verify(std::uint64_t id) const;
  /// Id of the newest checkpoint, if any.
  std::optional<std::uint64_t> latest_id() const { return latest_; }
  /// Id the next write will return.
  std::uint64_t next_id() const { return next_; }
  /// Removes checkpoint id and all of its keys atomically; InputError when unknown.
  void remove(std::uint64_t id);
  /// Removes all but the newest `keep` checkpoints in one atomic batch; returns how many went.
  std::size_t keep_newest(std::size_t keep);
  /// Writes memtables to SST files (durability does not need it: writes are synced to the WAL).
  void flush();
  /// The directory this store lives in.
  const std::string& dir() const { return dir_; }

 private:
  CheckpointStore() = default;
  void require_writable(const char* what) const;

  std::string dir_;
  std::unique_ptr<rocksdb::DB> db_;
  bool read_only_ = false;
  std::uint64_t next_ = 1;
  std::optional<std::uint64_t> latest_;
};

}  // namespace cog::persistence
