#pragma once
// A small, fast, portable random generator (xoshiro256**) with distributions whose
// results do not depend on the standard library, so a seed gives the same run on
// every machine. One per module: seed it with Rng::for_module(run_seed, name).
#include <cstdint>
#include <string_view>

namespace cog {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1);
  /// A generator for one module: seeded from the run's seed and the module's name.
  static Rng for_module(std::uint64_t run_seed, std::string_view module_name);

  std::uint64_t next_u64();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Standard normal (Box-Muller), mean 0, sd 1.
  double normal();
  /// Exponential with the given rate (events per unit time); rate must be > 0.
  double exponential(double rate);
  /// Uniform integer in [0, n); n must be > 0.
  std::uint64_t below(std::uint64_t n);

  // UniformRandomBitGenerator, so std::shuffle etc. work (results then depend on the
  // standard library; prefer the members above in models).
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return next_u64(); }

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace cog
