// Benchmarks of pamet's batch analyses: the mover modeller on a 200 s episode batch
// (the §7.1 dataset size) and the trigger modeller with its lag search. A copy of the
// same batch is the baseline for ratios. The memory-based transform's estimate through
// its k-d tree against the linear scan it replaces (1k and 10k stored samples, the same
// estimator, 256 queries).
#include <benchmark/benchmark.h>

#include <cmath>

#include "common/rng.hpp"
#include "pamet/action_model.hpp"
#include "pamet/memory_approximator.hpp"
#include "pamet/mover_modeller.hpp"
#include "pamet/trigger_model.hpp"

namespace {

using namespace cog::pamet;

// 200 s of activity at 50 Hz over an 8-axis state (6 arm joints + 2 hand joints).
std::vector<MoverEpisode> episodes_200s() {
  cog::Rng rng(1);
  std::vector<MoverEpisode> eps;
  std::vector<double> th(8, 0.0);
  std::size_t total = 0;
  while (total < 10000) {
    MoverEpisode e;
    const double a = rng.uniform(-1, 1);
    const std::size_t n = 50 + rng.below(100);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < 8; ++k) th[k] += 0.02 * (k == 3 ? 0.05 * a : 0.01 * rng.normal());
      e.state.push_back(th);
      e.activation.push_back(a);
    }
    total += n;
    eps.push_back(std::move(e));
  }
  return eps;
}

void BM_CopyEpisodes200s(benchmark::State& st) {
  const auto eps = episodes_200s();
  for (auto _ : st) {
    auto copy = eps;
    benchmark::DoNotOptimize(copy);
  }
}
BENCHMARK(BM_CopyEpisodes200s)->Unit(benchmark::kMillisecond);

void BM_MoverModeller200s(benchmark::State& st) {
  const auto eps = episodes_200s();
  const MoverModellerParams p;
  for (auto _ : st) {
    auto m = analyse_mover(p, eps, "E+", "STATE.arm");
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_MoverModeller200s)->Unit(benchmark::kMillisecond);

struct TriggerBatch {
  std::vector<std::vector<double>> s;
  std::vector<bool> a;
  std::vector<double> r;
};
// 240 s of a 6-element feature vector, an actor active 2 s in every 10 s, reward after
// every other action, a cue on component 0.
TriggerBatch trigger_batch() {
  cog::Rng rng(2);
  TriggerBatch b;
  double r = 0;
  for (int i = 0; i < 12000; ++i) {
    const double t = i * 0.02, ph = std::fmod(t, 10.0);
    const bool trained = static_cast<int>(t / 10) % 2 == 0;
    r = r * std::exp(-0.01) + (trained && ph >= 3.5 && ph < 4 ? 0.05 : 0.0);
    std::vector<double> s(6);
    for (auto& v : s) v = rng.uniform();
    if (trained && ph >= 1.5 && ph < 2.5) s[0] = 0.9;
    b.s.push_back(std::move(s));
    b.a.push_back(ph >= 1 && ph < 3);
    b.r.push_back(r);
  }
  return b;
}

void BM_CopyTriggerBatch240s(benchmark::State& st) {
  const auto b = trigger_batch();
  for (auto _ : st) {
    auto copy = b;
    benchmark::DoNotOptimize(copy);
  }
}
BENCHMARK(BM_CopyTriggerBatch240s)->Unit(benchmark::kMillisecond);

void BM_TriggerModeller240s(benchmark::State& st) {
  const auto b = trigger_batch();
  const auto p = default_trigger_params(TriggerBasis::kActionOnset);  // 7 lags, 0..3 s
  for (auto _ : st) {
    auto an = analyse_trigger(p, b.s, b.a, b.r, "STATE.features", "_PCA/x");
    benchmark::DoNotOptimize(an);
  }
}
BENCHMARK(BM_TriggerModeller240s)->Unit(benchmark::kMillisecond);

void BM_ActionModeller120s(benchmark::State& st) {
  const auto b = trigger_batch();
  std::vector<std::vector<double>> s(b.s.begin(), b.s.begin() + 6000);
  std::vector<double> r(b.r.begin(), b.r.begin() + 6000);
  const ActionModellerParams p;
  for (auto _ : st) {
    auto an = analyse_position_constant(p, s, r, "STATE.arm");
    benchmark::DoNotOptimize(an);
  }
}
BENCHMARK(BM_ActionModeller120s)->Unit(benchmark::kMillisecond);

// Stored samples of a 4-joint arm's image position (joint angles in a box of about 1.5 rad,
// as the eye-arm recordings), and 256 query points in the same box.
struct MemoryCase {
  MemoryApprox m;
  std::vector<std::vector<double>> queries;
};
MemoryCase memory_case(std::size_t n) {
  cog::Rng rng(7);
  SampleSet s;
  auto draw = [&rng] {
    return std::vector<double>{rng.uniform(-0.6, 2.2), rng.uniform(-0.1, 1.5), rng.uniform(-1.2, 1.2), rng.uniform(0, 2.1)};
  };
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = draw();
    add_sample(s, x, {64 + 30 * std::sin(x[0]) * std::cos(x[3]), 64 + 30 * std::cos(x[1] + x[2])});
  }
  MemoryParams p;
  p.sigma = 0.1;
  MemoryCase c{make_memory_approx(p), {}};
  fit(c.m, s, std::vector<double>(n, 1.0));
  for (int q = 0; q < 256; ++q) c.queries.push_back(draw());
  return c;
}

void BM_MemoryKdTree(benchmark::State& st) {
  const auto c = memory_case(static_cast<std::size_t>(st.range(0)));
  for (auto _ : st)
    for (const auto& q : c.queries) benchmark::DoNotOptimize(predict(c.m, q));
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(c.queries.size()));
}
BENCHMARK(BM_MemoryKdTree)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_MemoryLinearScan(benchmark::State& st) {
  const auto c = memory_case(static_cast<std::size_t>(st.range(0)));
  for (auto _ : st)
    for (const auto& q : c.queries) benchmark::DoNotOptimize(predict_linear(c.m, q));
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(c.queries.size()));
}
BENCHMARK(BM_MemoryLinearScan)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
