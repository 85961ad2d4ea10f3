#include "persistence/store_keys.hpp"

#include <cstdio>

#include "common/hash.hpp"

namespace cog::persistence {

namespace {
constexpr std::string_view kMarkerMagic = "cog-checkpoints v";
constexpr std::string_view kSealMagic = "CKS1";

void put_be(std::string& out, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
std::uint64_t get_be(std::string_view s, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}
bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
}  // namespace

namespace keys {
std::string format_marker() { return "!format"; }
std::string latest() { return "!latest"; }
std::string next_id() { return "!next"; }
std::string index(std::uint64_t id) { return "i/" + id_hex(id); }
std::string index_prefix() { return "i/"; }
std::string data_prefix(std::uint64_t id) { return "c/" + id_hex(id) + "/"; }
std::string data_root() { return "c/"; }
std::string age(std::uint64_t id) { return data_prefix(id) + "a"; }
std::string module(std::uint64_t id, std::string_view name) {
  return data_prefix(id) + "m/" + std::string(name);
}
std::string model(std::uint64_t id, std::string_view name) {
  return data_prefix(id) + "r/" + std::string(name);
}
std::string seal(std::uint64_t id) { return data_prefix(id) + "s"; }

std::optional<DataKey> parse_data(std::string_view key) {
  // "c/" + 16 hex + "/" + kind [+ "/" + name]
  if (!starts_with(key, "c/") || key.size() < 2 + 16 + 2 || key[18] != '/') return std::nullopt;
  auto id = parse_id_hex(key.substr(2, 16));
  if (!id) return std::nullopt;
  DataKey d;
  d.id = *id;
  d.kind = key[19];
  std::string_view rest = key.substr(20);
  if (d.kind == 'a' || d.kind == 's') {
    if (!rest.empty()) return std::nullopt;
  } else if (d.kind == 'm' || d.kind == 'r') {
    if (rest.size() < 2 || rest[0] != '/') return std::nullopt;
    d.name = std::string(rest.substr(1));
  } else {
    return std::nullopt;
  }
  return d;
}

std::optional<std::uint64_t> parse_index(std::string_view key) {
  if (!starts_with(key, "i/") || key.size() != 18) return std::nullopt;
  return parse_id_hex(key.substr(2));
}
}  // namespace keys

std::string id_hex(std::uint64_t id) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(id));
  return std::string(buf, 16);
}

std::optional<std::uint64_t> parse_id_hex(std::string_view s) {
  if (s.size() != 16) return std::nullopt;
  std::uint64_t v = 0;
  for (char c : s) {
    int d;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    else return std::nullopt;
    v = (v << 4) | static_cast<std::uint64_t>(d);
  }
  return v;
}

std::string encode_u64(std::uint64_t v) {
  std::string out;
  put_be(out, v, 8);
  return out;
}

std::optional<std::uint64_t> decode_u64(std::string_view s) {
  if (s.size() != 8) return std::nullopt;
  return get_be(s, 0, 8);
}

std::string marker_value(std::uint32_t version) {
  return std::string(kMarkerMagic) + std::to_string(version);
}

std::optional<std::uint32_t> parse_marker(std::string_view v) {
  if (!starts_with(v, kMarkerMagic)) return std::nullopt;
  std::string_view digits = v.substr(kMarkerMagic.size());
  if (digits.empty() || digits.size() > 9) return std::nullopt;
  std::uint32_t out = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    out = out * 10 + static_cast<std::uint32_t>(c - '0');
  }
  return out;
}

std::string encode_seal(const Seal& s) {
  std::string out(kSealMagic);
  put_be(out, s.checksum, 8);
  put_be(out, s.module_count, 4);
  put_be(out, s.model_count, 4);
  return out;
}

std::optional<Seal> decode_seal(std::string_view v) {
  if (v.size() != 20 || !starts_with(v, kSealMagic)) return std::nullopt;
  Seal s;
  s.checksum = get_be(v, 4, 8);
  s.module_count = static_cast<std::uint32_t>(get_be(v, 12, 4));
  s.model_count = static_cast<std::uint32_t>(get_be(v, 16, 4));
  return s;
}

void EntryHasher::add(std::string_view key, std::string_view value) {
  h_ = fnv1a64(encode_u64(key.size()), h_);
  h_ = fnv1a64(key, h_);
  h_ = fnv1a64(encode_u64(value.size()), h_);
  h_ = fnv1a64(value, h_);
}

std::string printable_key(std::string_view key) {
  std::string out;
  for (unsigned char c : key) {
    if (out.size() >= 60) {
      out += "...";
      break;
    }
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}

}  // namespace cog::persistence
