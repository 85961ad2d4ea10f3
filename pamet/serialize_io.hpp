#pragma once
// The byte-level reader and writer behind serialize.hpp's encodings (internal to pamet's
// serialize*.cpp): little-endian integers and doubles, counted strings and vectors, the
// "COGP" header and FNV-1a-64 trailer.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "common/check.hpp"
#include "common/hash.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet::serial {

inline constexpr std::uint8_t kMaxTag = 18;
inline constexpr std::uint8_t kRetiredMemoryTransform = 5;  // before the k-d tree approximator
inline constexpr std::uint8_t kRetiredTransformModel = 9;   // before the transform EM state

inline constexpr char kMagic[4] = {'C', 'O', 'G', 'P'};
inline constexpr std::uint8_t kVersion = 1;
inline constexpr std::uint32_t kMaxCount = 1u << 26;  // sanity limit on any element count

class Writer {
 public:
  void u8(std::uint8_t v) { s_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double d) {
    std::uint64_t v;
    std::memcpy(&v, &d, 8);
    u64(v);
  }
  void str(const std::string& x) {
    u32(static_cast<std::uint32_t>(x.size()));
    s_.append(x);
  }
  void vec(const std::vector<double>& x) {
    u32(static_cast<std::uint32_t>(x.size()));
    for (double d : x) f64(d);
  }
  void bits(const std::vector<bool>& x) {
    u32(static_cast<std::uint32_t>(x.size()));
    for (bool b : x) u8(b ? 1 : 0);
  }
  void gauss(const DiagGaussian& g) { vec(g.mean); vec(g.var); }
  std::string finish(ModelTag tag) {
    Writer h;
    h.s_.append(kMagic, 4);
    h.u8(static_cast<std::uint8_t>(tag));
    h.u8(kVersion);
    h.u32(static_cast<std::uint32_t>(s_.size()));
    h.s_.append(s_);
    h.u64(fnv1a64(h.s_));
    return h.s_;
  }

 private:
  std::string s_;
};

class Reader {
 public:
  explicit Reader(std::string_view b) : b_(b) {}
  std::uint8_t u8() {
    need(1);
    return static_cast<std::uint8_t>(b_[pos_++]);
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t{u8()} << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{u8()} << (8 * i);
    return v;
  }
  double f64() {
    const std::uint64_t v = u64();
    double d;
    std::memcpy(&d, &v, 8);
    return d;
  }
  std::uint32_t count(std::size_t elem_bytes) {
    const std::uint32_t n = u32();
    COG_REQUIRE(n <= kMaxCount && static_cast<std::size_t>(n) * elem_bytes <= b_.size() - pos_,
                "model bytes: element count " << n << " exceeds the data");
    return n;
  }
  std::string str() {
    const std::uint32_t n = count(1);
    std::string s(b_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  std::vector<double> vec() {
    const std::uint32_t n = count(8);
    std::vector<double> x(n);
    for (auto& d : x) d = f64();
    return x;
  }
  std::vector<bool> bits() {
    const std::uint32_t n = count(1);
    std::vector<bool> x(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint8_t v = u8();
      COG_REQUIRE(v <= 1, "model bytes: bad flag value");
      x[i] = v == 1;
    }
    return x;
  }
  DiagGaussian gauss() {
    DiagGaussian g;
    g.mean = vec();
    g.var = vec();
    return g;
  }
  void done() const { COG_REQUIRE(pos_ == b_.size(), "model bytes: trailing data"); }

 private:
  void need(std::size_t n) const { COG_REQUIRE(b_.size() - pos_ >= n, "model bytes: truncated"); }
  std::string_view b_;
  std::size_t pos_ = 0;
};

// Checks header and checksum; returns the payload.
inline std::string_view open(std::string_view bytes, ModelTag* tag_out) {
  COG_REQUIRE(bytes.size() >= 18, "model bytes: too short (" << bytes.size() << " bytes)");
  COG_REQUIRE(std::memcmp(bytes.data(), kMagic, 4) == 0, "model bytes: bad magic");
  const auto version = static_cast<std::uint8_t>(bytes[5]);
  COG_REQUIRE(version == kVersion, "model bytes: unsupported version " << int{version});
  Reader h(bytes.substr(6, 4));
  const std::uint32_t len = h.u32();
  COG_REQUIRE(static_cast<std::size_t>(len) + 18 == bytes.size(), "model bytes: length field does not match");
  Reader c(bytes.substr(bytes.size() - 8));
  COG_REQUIRE(c.u64() == fnv1a64(bytes.substr(0, bytes.size() - 8)), "model bytes: checksum mismatch");
  const auto tag = static_cast<std::uint8_t>(bytes[4]);
  COG_REQUIRE(tag >= 1 && tag <= kMaxTag && tag != kRetiredMemoryTransform && tag != kRetiredTransformModel, "model bytes: unknown type tag " << int{tag});
  *tag_out = static_cast<ModelTag>(tag);
  return bytes.substr(10, len);
}

inline std::string_view open_as(std::string_view bytes, ModelTag want, const char* what) {
  ModelTag tag;
  const auto payload = open(bytes, &tag);
  COG_REQUIRE(tag == want, "model bytes: not a " << what << " (tag " << int(static_cast<std::uint8_t>(tag)) << ")");
  return payload;
}

template <typename T, typename Get>
T decode(std::string_view bytes, ModelTag tag, const char* what, Get get) {
  Reader r(open_as(bytes, tag, what));
  T out = get(r);
  r.done();
  return out;
}


}  // namespace cog::pamet::serial
