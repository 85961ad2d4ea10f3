#pragma once
// Stable hashes: identical across runs, builds and machines.
#include <cstdint>
#include <string>
#include <string_view>

namespace cog {

/// 32-bit FNV-1a of the bytes of s.
std::uint32_t fnv1a32(std::string_view s);
/// 64-bit FNV-1a of the bytes of s, continuing from `basis` (chainable).
std::uint64_t fnv1a64(std::string_view s, std::uint64_t basis = 0xcbf29ce484222325ull);

/// The thesis' run-time module name: "_ABC/0xNNNNNNNN", the prefix plus the 32-bit
/// hash of a description of what the module does (same function, same name, every run).
std::string hashed_name(std::string_view prefix, std::string_view description);

}  // namespace cog
