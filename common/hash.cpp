#include "common/hash.hpp"

#include <cstdio>

namespace cog {

std::uint32_t fnv1a32(std::string_view s) {
  std::uint32_t h = 0x811c9dc5u;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x01000193u;
  }
  return h;
}

std::uint64_t fnv1a64(std::string_view s, std::uint64_t basis) {
  std::uint64_t h = basis;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hashed_name(std::string_view prefix, std::string_view description) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", fnv1a32(description));
  std::string out;
  out.reserve(prefix.size() + 12);
  out += '_';
  out += prefix;
  out += '/';
  out += buf;
  return out;
}

}  // namespace cog
