// Checkpoints and restarts through the runtime (deterministic runtime, wall time of the
// whole operation including the RocksDB commit): DUMP and RESTORE of N accumulators with
// one connection each, body restart and shell restart (kill --shell) latency.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "persistence/checkpoint_store.hpp"

namespace {

using namespace cog;
namespace fs = std::filesystem;

const actors::KindRegistry& kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    actors::register_generic_kinds(r);
    return r;
  }();
  return reg;
}

actors::RuntimeOptions det() {
  actors::RuntimeOptions o;
  o.deterministic = true;
  return o;
}

std::string scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("cog_bench_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}

// N accumulators in pairs a_i -> b_i, each with a little parameter memory.
void populate(actors::Runtime& rt, int n) {
  for (int i = 0; i < n; ++i) rt.spawn("accumulator", "m" + std::to_string(i));
  for (int i = 0; i + 1 < n; i += 2) rt.connect("m" + std::to_string(i) + ":STATE.sum", "m" + std::to_string(i + 1) + ":STATE.in");
}

msg::ControlReply op(actors::Runtime& rt, msg::ControlRequest::Op o, const std::string& db = {},
                     const std::string& module = {}, bool shell = false) {
  msg::ControlRequest r;
  r.set_op(o);
  r.set_db(db);
  r.set_module(module);
  r.set_shell(shell);
  return rt.control(r);
}

void BM_Dump(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto db = scratch("dump");
  actors::Runtime rt(det(), kinds());
  populate(rt, n);
  for (auto _ : state) {
    auto r = op(rt, msg::ControlRequest::DUMP, db);
    if (!r.ok()) state.SkipWithError(r.error().c_str());
  }
  state.counters["modules"] = n;
  fs::remove_all(db);
}
BENCHMARK(BM_Dump)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Restore(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto db = scratch("restore");
  {
    actors::Runtime rt(det(), kinds());
    populate(rt, n);
    op(rt, msg::ControlRequest::DUMP, db);
  }
  for (auto _ : state) {
    state.PauseTiming();
    auto rt = std::make_unique<actors::Runtime>(det(), kinds());
    state.ResumeTiming();
    auto r = op(*rt, msg::ControlRequest::RESTORE, db);
    if (!r.ok()) state.SkipWithError(r.error().c_str());
    state.PauseTiming();
    rt.reset();
    state.ResumeTiming();
  }
  state.counters["modules"] = n;
  fs::remove_all(db);
}
BENCHMARK(BM_Restore)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(3);

// Kill the body, run until the shell has respawned it.
void BM_BodyRestart(benchmark::State& state) {
  actors::Runtime rt(det(), kinds());
  rt.spawn("accumulator", "acc");
  for (auto _ : state) {
    op(rt, msg::ControlRequest::KILL, {}, "acc");
    rt.run();
    state.PauseTiming();
    rt.advance(1.0, 1.0);  // stay inside the body restart intensity
    state.ResumeTiming();
  }
}
BENCHMARK(BM_BodyRestart)->Unit(benchmark::kMicrosecond)->Iterations(2000);

// kill --shell: answered once the supervisor's new shell has its two connections back.
void BM_ShellRestart(benchmark::State& state) {
  actors::Runtime rt(det(), kinds());
  rt.spawn("accumulator", "a");
  rt.spawn("accumulator", "acc");
  rt.spawn("accumulator", "b");
  rt.connect("a:STATE.sum", "acc:STATE.in");
  rt.connect("acc:STATE.sum", "b:STATE.in");
  for (auto _ : state) {
    auto r = op(rt, msg::ControlRequest::KILL, {}, "acc", true);
    if (!r.ok()) {
      state.SkipWithError(r.error().c_str());
      break;
    }
    rt.run();
    state.PauseTiming();
    rt.advance(1.0, 1.0);  // stay inside the restart intensity (20 in 10 s)
    state.ResumeTiming();
  }
}
BENCHMARK(BM_ShellRestart)->Unit(benchmark::kMicrosecond)->Iterations(2000);

}  // namespace

BENCHMARK_MAIN();
