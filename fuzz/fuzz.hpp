#pragma once
// What every cog fuzz target shares (libFuzzer, `make fuzz`, docs/fuzzing.md).
//
// A target calls its input's consumer inside guard(): bad input must end as a
// cog::InputError (a one-line refusal) or be accepted; anything else that escapes — an
// InvariantError, another exception — aborts, and libFuzzer records the input as a crash.
// Sanitizer reports (ASan, UBSan, LeakSanitizer) and timeouts are libFuzzer's own.
//
// COG_FUZZ_WRITE_SEEDS=DIR: the target writes its seed inputs into DIR and exits (how
// fuzz/corpus/<target>/ was made).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include <google/protobuf/stubs/logging.h>

#include "common/check.hpp"

namespace cog::fuzz {

/// Runs f(); returns normally for success or a cog::InputError, aborts for anything else.
template <class F>
void guard(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cog fuzz: escaped %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "cog fuzz: escaped a non-standard exception\n");
    std::abort();
  }
}

/// Protobuf's complaints about fuzzed strings (invalid UTF-8 ...) are noise: silenced.
inline void quiet_protobuf() { google::protobuf::SetLogHandler(nullptr); }

/// With COG_FUZZ_WRITE_SEEDS set, writes `seeds` as DIR/seed-N and exits.
inline void maybe_write_seeds(const std::vector<std::string>& seeds) {
  const char* dir = std::getenv("COG_FUZZ_WRITE_SEEDS");
  if (!dir) return;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    std::ofstream(std::string(dir) + "/seed-" + std::to_string(i), std::ios::binary) << seeds[i];
  std::exit(0);
}

/// Defines libFuzzer's LLVMFuzzerInitialize for a target with generated seeds: written on
/// request (maybe_write_seeds), protobuf quiet.
#define COG_FUZZ_INITIALIZE(seeds_fn)                 \
  extern "C" int LLVMFuzzerInitialize(int*, char***) { \
    cog::fuzz::maybe_write_seeds(seeds_fn());          \
    cog::fuzz::quiet_protobuf();                       \
    return 0;                                          \
  }

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Reads an input as fields from the front: bytes, and strings prefixed with their length
/// (1 or 2 bytes, little-endian), cut short where the input ends.
class InputReader {
 public:
  InputReader(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
  bool empty() const { return p_ == end_; }
  std::uint8_t byte() { return empty() ? 0 : *p_++; }
  /// A string of up to 255 (len_bytes 1) or 65535 (len_bytes 2) bytes.
  std::string string(int len_bytes) {
    std::size_t n = byte();
    if (len_bytes == 2) n |= static_cast<std::size_t>(byte()) << 8;
    n = std::min<std::size_t>(n, static_cast<std::size_t>(end_ - p_));
    std::string s(reinterpret_cast<const char*>(p_), n);
    p_ += n;
    return s;
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

/// The inverse of InputReader::string: `s` (at most 255 or 65535 bytes) with its length.
inline std::string field(const std::string& s, int len_bytes) {
  std::string out(1, static_cast<char>(s.size() & 0xff));
  if (len_bytes == 2) out += static_cast<char>((s.size() >> 8) & 0xff);
  return out + s;
}

}  // namespace cog::fuzz
