#pragma once
// The key schema of a checkpoint database (see checkpoint_store.hpp for the layout) and
// the small fixed encodings of its bookkeeping values. Pure functions, no RocksDB.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace cog::persistence {

/// Version of the on-disk layout this build writes and reads.
inline constexpr std::uint32_t kFormatVersion = 1;

namespace keys {

/// "!format": holds marker_value(version).
std::string format_marker();
/// "!latest": holds encode_u64(id of the newest checkpoint); absent when there is none.
std::string latest();
/// "!next": holds encode_u64(id the next checkpoint will get).
std::string next_id();
/// "i/<id as 16 hex digits>": holds the CheckpointMeta (the index list() scans).
std::string index(std::uint64_t id);
/// "i/": prefix of all index keys.
std::string index_prefix();
/// "c/<id as 16 hex digits>/": prefix of all data keys of one checkpoint.
std::string data_prefix(std::uint64_t id);
/// "c/": prefix of all data keys.
std::string data_root();
/// "c/<id>/a": the robot-age clock state bytes.
std::string age(std::uint64_t id);
/// "c/<id>/m/<module name>": one ModuleRecord.
std::string module(std::uint64_t id, std::string_view name);
/// "c/<id>/r/<model name>": one model of the registry.
std::string model(std::uint64_t id, std::string_view name);
/// "c/<id>/s": the seal (checksum and counts), the last key of a checkpoint.
std::string seal(std::uint64_t id);

/// A decoded data key: which checkpoint, which kind ('a', 'm', 'r', 's'), which name.
struct DataKey {
  std::uint64_t id = 0;
  char kind = 0;
  std::string name;  // module or model name for 'm' / 'r', empty otherwise
};
/// Decodes a "c/..." key; nullopt when it is not one this format writes.
std::optional<DataKey> parse_data(std::string_view key);
/// Decodes an "i/..." key's id; nullopt when malformed.
std::optional<std::uint64_t> parse_index(std::string_view key);

}  // namespace keys

/// 16 lowercase hex digits, so that ids sort numerically as bytes.
std::string id_hex(std::uint64_t id);
/// Parses exactly 16 lowercase hex digits.
std::optional<std::uint64_t> parse_id_hex(std::string_view s);

/// 8 bytes, big-endian.
std::string encode_u64(std::uint64_t v);
/// Inverse of encode_u64; nullopt unless exactly 8 bytes.
std::optional<std::uint64_t> decode_u64(std::string_view s);

/// The format marker's value: "cog-checkpoints v<version>".
std::string marker_value(std::uint32_t version);
/// The version in a marker value; nullopt when the value is not a cog marker.
std::optional<std::uint32_t> parse_marker(std::string_view v);

/// What the seal of one checkpoint records.
struct Seal {
  std::uint64_t checksum = 0;    // EntryHasher over the index entry and all data entries but the seal
  std::uint32_t module_count = 0;
  std::uint32_t model_count = 0;
};
/// 20 bytes: "CKS1", checksum, module count, model count (big-endian).
std::string encode_seal(const Seal& s);
/// Inverse of encode_seal; nullopt when malformed.
std::optional<Seal> decode_seal(std::string_view v);

/// Order-sensitive 64-bit checksum (FNV-1a) of a sequence of key/value entries, each
/// framed by its lengths so that entry boundaries cannot shift unnoticed.
class EntryHasher {
 public:
  /// Adds one entry.
  void add(std::string_view key, std::string_view value);
  /// The checksum of the entries added so far.
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

/// A key made printable for an error message: non-printable bytes as \xNN, at most 60 chars.
std::string printable_key(std::string_view key);

}  // namespace cog::persistence
