#pragma once
// Deterministic synthetic checkpoints of realistic size, for tests, the crash child and
// the benchmark: modules with a few parameters, outgoing connections and 256 B - 4 KiB
// of parameter memory, and a small model registry. Same seed, same checkpoint.
#include <cstddef>
#include <cstdint>
#include <string>

#include "persistence/checkpoint.hpp"

namespace cog::persistence {

/// Shape of a synthetic checkpoint.
struct SyntheticShape {
  std::size_t modules = 100;            // number of module records
  std::size_t min_param_bytes = 256;    // parameter memory per module, lower bound (bytes)
  std::size_t max_param_bytes = 4096;   // upper bound (bytes, inclusive)
  std::size_t connections = 3;          // outgoing connections per module
  std::size_t models = 4;               // models in the registry
  std::size_t model_bytes = 8192;       // bytes per model
};

/// A checkpoint determined by seed and shape; modules named "m000000"... in name order,
/// meta.id 0 and meta.module_count = shape.modules.
Checkpoint make_synthetic(std::uint64_t seed, const SyntheticShape& shape);

/// "" when a and b hold the same content (meta ids ignored), else what differs first.
std::string difference(const Checkpoint& a, const Checkpoint& b);

}  // namespace cog::persistence
