#pragma once
// Reading and checking a checkpoint database (internal to persistence/): the
// verification of one checkpoint against its seal, the index scan, and the inspection
// that decides whether a database is ours, of our format and undamaged. Every refusal
// is a cog::InputError of one line naming the directory.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <rocksdb/db.h>

#include "persistence/checkpoint.hpp"

namespace cog::persistence::detail {

/// Throws InputError "checkpoint store '<dir>': <what>".
[[noreturn]] void refuse(const std::string& dir, const std::string& what);
/// Throws InputError "... corrupt database (<what>); refusing to use it".
[[noreturn]] void refuse_corrupt(const std::string& dir, const std::string& what);
/// Throws InputError for a failed RocksDB status (corrupt, or corrupt or unreadable).
[[noreturn]] void refuse_status(const std::string& dir, const rocksdb::Status& s);

/// A Slice as a string_view.
std::string_view view(const rocksdb::Slice& s);
/// Exclusive upper bound of the keys starting with prefix (prefix's last byte + 1).
std::string prefix_end(std::string prefix);
/// Read options with block checksums verified.
rocksdb::ReadOptions read_options();

/// Reads checkpoint id, verifying its entries against its seal; fills *out unless null.
/// InputError "no checkpoint <id>" when absent, "corrupt database (...)" when damaged.
void read_checkpoint(rocksdb::DB* db, const std::string& dir, std::uint64_t id, Checkpoint* out);

/// Index entries (id -> serialized CheckpointMeta), ascending id.
std::map<std::uint64_t, std::string> read_index(rocksdb::DB* db, const std::string& dir);

/// What the inspection of an existing database found.
struct Inspection {
  bool fresh = false;  // no keys at all: a database we created but never marked
  std::uint64_t next = 1;
  std::optional<std::uint64_t> latest;
};

/// Checks an open database: marker, format version, bookkeeping keys, index; with
/// verify_all also RocksDB's block checksums and every checkpoint against its seal.
Inspection inspect(rocksdb::DB* db, const std::string& dir, bool verify_all);

}  // namespace cog::persistence::detail
