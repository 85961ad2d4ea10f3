// The chaos run at length (issue 15; tests/chaos_run.*): a 3-node rack on loopback, a
// sequence-numbered stream on every link, random SIGKILLs of bodies, shells and whole
// nodes (back with --restore) for COG_CHAOS_SECONDS (default 240) wall seconds. The whole
// run's figures go to build/bench/chaos.json; the counters here are their totals:
//   lost_between_live  numbers lost between live modules on live nodes (the goal: 0)
//   lost_to_faults     numbers lost to a dead node or a restarting shell
//   duplicated         duplicates not explained by a node's replay from its checkpoint
//   replayed           numbers re-sent by a sender whose node came back from its checkpoint
//   detect_s_max       SIGKILL of a node → its peers' "peer … lost", the slowest
//   restore_s_max      a node's restart → restored and connected, the slowest
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/chaos_run.hpp"

namespace cog::testing {
namespace {

void BM_Chaos(benchmark::State& state) {
  for (auto _ : state) {
    ChaosOptions o;
    o.name = "chaos_bench";
    const char* s = std::getenv("COG_CHAOS_SECONDS");
    o.seconds = s ? std::atof(s) : 240;
    o.seed = static_cast<std::uint64_t>(state.range(0));
    const auto r = run_chaos(o);
    const char* b = std::getenv("COG_BINARY_DIR");
    const auto out = std::filesystem::path(b ? b : ".") / "bench";
    std::filesystem::create_directories(out);
    std::ofstream(out / ("chaos-seed" + std::to_string(o.seed) + ".json")) << r.to_json().dump(1) << "\n";
    double live = 0, faults = 0, dup = 0, replay = 0, detect = 0, restore = 0;
    for (const auto& l : r.ledgers) {
      live += l.lost_between_live();
      faults += l.lost - l.lost_between_live();
      dup += l.duplicated;
      replay += l.replayed;
    }
    for (const auto& n : r.losses) {
      for (double d : n.detect_s) detect = std::max(detect, d);
      restore = std::max(restore, n.restore_s);
    }
    state.counters["lost_between_live"] = live;
    state.counters["lost_to_faults"] = faults;
    state.counters["duplicated"] = dup;
    state.counters["replayed"] = replay;
    state.counters["faults"] = static_cast<double>(r.faults.size());
    state.counters["node_kills"] = static_cast<double>(r.losses.size());
    state.counters["detect_s_max"] = detect;
    state.counters["restore_s_max"] = restore;
    state.counters["problems"] = static_cast<double>(r.problems.size());
    if (!r.problems.empty()) state.SetLabel(r.problems.front().substr(0, 120));
  }
}
BENCHMARK(BM_Chaos)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace cog::testing

BENCHMARK_MAIN();
