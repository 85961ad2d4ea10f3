#pragma once
// What the round-trip benchmarks (tests/net_roundtrip_bench.cpp, tests/net_roundtrip_ros1.cpp)
// share: the round-trip count per iteration, the timing of single round trips, and the
// counters they report.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <vector>

namespace cog::netbench {

constexpr int kRounds = 500;  // round trips per benchmark iteration

/// Counts round trips and times each (the gap between two returns, µs); says whether
/// another one is wanted.
struct Rounds {
  std::mutex m;
  std::condition_variable cv;
  long count = 0, target = 0;
  std::chrono::steady_clock::time_point last;
  std::vector<double> us;  // every round trip of the run
  bool hit() {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> g(m);
    if (count > 0) us.push_back(std::chrono::duration<double, std::micro>(now - last).count());
    last = now;
    if (++count >= target) cv.notify_all();
    return count < target;
  }
  /// Adds round trips timed elsewhere (another process), µs.
  void add(const std::vector<double>& more) {
    std::lock_guard<std::mutex> g(m);
    us.insert(us.end(), more.begin(), more.end());
  }
  void arm(long n) {
    std::lock_guard<std::mutex> g(m);
    count = 0;
    target = n;
  }
  /// The q-quantile of the round trips so far (µs).
  double quantile(double q) {
    std::lock_guard<std::mutex> g(m);
    if (us.empty()) return 0;
    auto v = us;
    const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
  }
  void wait() {
    std::unique_lock<std::mutex> g(m);
    cv.wait(g, [&] { return count >= target; });
  }
};

/// Mean round trip (µs) from the timing loop; median, 90th and 99th percentile of single
/// round trips when they were timed one by one (robust to a loaded machine).
inline void report(benchmark::State& state, Rounds* r = nullptr) {
  state.SetItemsProcessed(state.iterations() * kRounds);
  state.counters["us_per_round_trip"] =
      benchmark::Counter(state.iterations() * kRounds, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  if (r) {
    state.counters["p50_us"] = r->quantile(0.5);
    state.counters["p90_us"] = r->quantile(0.9);
    state.counters["p99_us"] = r->quantile(0.99);
  }
}

/// This run's scratch directory (children inherit it through $COG_NET_SCRATCH).
std::filesystem::path scratch();

/// ROS 1 roscpp ping-pong (tests/net_roundtrip_ros1.cpp; built only where roscpp is).
void BM_NetRos1(benchmark::State& state);

}  // namespace cog::netbench
