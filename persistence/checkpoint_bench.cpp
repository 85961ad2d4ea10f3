// Checkpoint write, commit, load and open times at 1,000 and 10,000 modules of
// realistic size (3 connections, 256 B - 4 KiB of parameter memory each). Baseline:
// staging (validating and serializing) the same records without any database.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "persistence/checkpoint_store.hpp"
#include "persistence/synthetic.hpp"

namespace cog::persistence {
namespace {

namespace fs = std::filesystem;

std::string bench_dir(const char* what, std::int64_t n) {
  auto p = fs::temp_directory_path() / ("cog_persistence_bench_" + std::string(what) + "_" + std::to_string(n));
  fs::remove_all(p);
  return p.string();
}

SyntheticShape shape(std::int64_t n) {
  SyntheticShape s;
  s.modules = static_cast<std::size_t>(n);
  s.models = 8;
  s.model_bytes = 16384;
  return s;
}

std::size_t payload_bytes(const Checkpoint& cp) {
  std::size_t b = cp.age_state.size();
  for (const auto& r : cp.modules) b += r.ByteSizeLong();
  for (const auto& [n, m] : cp.models) b += m.size();
  return b;
}

/// Throughput and the size of one checkpoint's payload (MB).
void report(benchmark::State& st, const Checkpoint& cp) {
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * payload_bytes(cp)));
  st.counters["payload_MB"] = static_cast<double>(payload_bytes(cp)) / 1e6;
}

void BM_Stage(benchmark::State& st) {
  const Checkpoint cp = make_synthetic(1, shape(st.range(0)));
  for (auto _ : st) {
    auto b = CheckpointBuilder::from(cp);
    benchmark::DoNotOptimize(b.staged_bytes());
  }
  report(st, cp);
}

void BM_Commit(benchmark::State& st) {
  const auto dir = bench_dir("commit", st.range(0));
  const Checkpoint cp = make_synthetic(1, shape(st.range(0)));
  const auto staged = CheckpointBuilder::from(cp);
  {
    auto store = CheckpointStore::open(dir);
    for (auto _ : st) {
      const auto id = store.commit(staged);
      st.PauseTiming();
      store.remove(id);
      st.ResumeTiming();
    }
  }
  report(st, cp);
  fs::remove_all(dir);
}

void BM_Write(benchmark::State& st) {
  const auto dir = bench_dir("write", st.range(0));
  const Checkpoint cp = make_synthetic(1, shape(st.range(0)));
  {
    auto store = CheckpointStore::open(dir);
    for (auto _ : st) {
      const auto id = store.write(cp);
      st.PauseTiming();
      store.remove(id);
      st.ResumeTiming();
    }
  }
  report(st, cp);
  fs::remove_all(dir);
}

void BM_Load(benchmark::State& st) {
  const auto dir = bench_dir("load", st.range(0));
  const Checkpoint cp = make_synthetic(1, shape(st.range(0)));
  {
    auto store = CheckpointStore::open(dir);
    const auto id = store.write(cp);
    store.flush();
    for (auto _ : st) {
      auto back = store.load(id);
      benchmark::DoNotOptimize(back.modules.data());
    }
  }
  report(st, cp);
  fs::remove_all(dir);
}

void BM_OpenVerifyAll(benchmark::State& st) {
  const auto dir = bench_dir("open", st.range(0));
  const Checkpoint cp = make_synthetic(1, shape(st.range(0)));
  {
    auto store = CheckpointStore::open(dir);
    store.write(cp);
    store.flush();
  }
  OpenOptions o;
  o.read_only = true;
  for (auto _ : st) {
    auto store = CheckpointStore::open(dir, o);
    benchmark::DoNotOptimize(store.next_id());
  }
  report(st, cp);
  fs::remove_all(dir);
}

BENCHMARK(BM_Stage)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Commit)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Write)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Load)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenVerifyAll)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cog::persistence

BENCHMARK_MAIN();
