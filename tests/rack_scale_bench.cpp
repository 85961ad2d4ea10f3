// A rack at scale, through real `cog node` processes on loopback (issue 15): N modules
// (relays in chains of 10, a tenth of the chains crossing to the next node) across a
// 3-node rack, booted from a network file by `cog boot --rack … --network …`. Counters:
//   boot_s        cog boot's wall time (every spawn and connection a request to its node)
//   ls_s          `cog sok ls --json` of the three nodes at once (N modules of their own checked)
//   dump_s        `cog sok dump` of the three nodes at once
//   lost_s        n3 SIGKILLed → n1 logs "peer n3 lost" (the rack's detection time)
//   restore_s     n3 started again with --restore → "restored checkpoint"
//   rss_mb_n1     n1's resident memory after the boot (MB; n1 also hosts the locator)
#include <benchmark/benchmark.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "tests/process.hpp"

namespace cog::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

fs::path scratch(const std::string& name) { return scratch_dir(name); }

int port(int k) { return 26000 + (getpid() % 1000) * 4 + k; }

const char* kPrefix[] = {"a/", "b/", "c/"};

std::string write_rack(const fs::path& dir) {
  const auto f = (dir / "rack.textproto").string();
  std::ofstream o(f);
  o << "name: \"scale\"\n";
  for (int i = 0; i < 3; ++i) o << "nodes { name: \"n" << i + 1 << "\" host: \"127.0.0.1\" port: " << port(i) << " }\n";
  for (int i = 0; i < 3; ++i) o << "placements { prefix: \"" << kPrefix[i] << "\" node: \"n" << i + 1 << "\" }\n";
  return f;
}

// n modules: relay i on node i % 3, in chains of 10 on one node; every tenth chain's end
// feeds the next node's chain.
std::string write_network(const fs::path& dir, int n) {
  const auto f = (dir / "network.textproto").string();
  std::ofstream o(f);
  auto name = [](int i) { return std::string(kPrefix[(i / 10) % 3]) + "relay/" + std::to_string(i); };
  for (int i = 0; i < n; ++i) o << "modules { kind: \"relay\" name: \"" << name(i) << "\" }\n";
  for (int i = 0; i + 1 < n; ++i)
    if ((i + 1) % 10 != 0 || (i / 10) % 10 == 0)
      o << "connections { src_module: \"" << name(i) << "\" src_port: \"STATE.out\" dst_module: \"" << name(i + 1)
        << "\" dst_port: \"STATE.in\" }\n";
  return f;
}

double rss_mb(int pid) {
  std::ifstream s("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(s, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

void BM_RackScale(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto dir = scratch("rack_scale");
    const auto rack = write_rack(dir);
    const auto network = write_network(dir, n);
    auto node = [&](int i, bool restore) {
      std::vector<std::string> a{"node", "--insecure", "--rack", rack, "--name", "n" + std::to_string(i + 1), "--db",
                                 (dir / ("db" + std::to_string(i))).string()};
      if (restore) a.push_back("--restore");
      return std::make_unique<Daemon>(a, "listening on");
    };
    std::vector<std::unique_ptr<Daemon>> nodes;
    for (int i = 0; i < 3; ++i) nodes.push_back(node(i, false));
    auto t0 = Clock::now();
    const auto boot = run_cog({"boot", "--rack", rack, "--network", network});
    if (boot.exit_code != 0) return state.SkipWithError(("cog boot: " + boot.err).c_str());
    state.counters["boot_s"] = since(t0);
    state.counters["rss_mb_n1"] = rss_mb(nodes[0]->pid());
    std::vector<std::vector<std::string>> lss;
    for (int i = 0; i < 3; ++i) lss.push_back({"sok", "ls", "--json", "--node", "127.0.0.1:" + std::to_string(port(i))});
    t0 = Clock::now();
    std::size_t listed = 0;  // each node's own modules (a node lists its peers' as remote)
    for (const auto& r : run_cogs(lss)) {
      if (r.exit_code != 0) return state.SkipWithError(("sok ls: " + r.err).c_str());
      for (const auto& m : nlohmann::json::parse(r.out))
        if (m["state"] != "remote" && m["state"] != "lost") ++listed;
    }
    state.counters["ls_s"] = since(t0);
    if (listed != static_cast<std::size_t>(n))
      return state.SkipWithError(("sok ls listed " + std::to_string(listed) + " modules").c_str());
    std::vector<std::vector<std::string>> dumps;
    for (int i = 0; i < 3; ++i)
      dumps.push_back({"sok", "dump", "--node", "127.0.0.1:" + std::to_string(port(i)), "--db", (dir / ("db" + std::to_string(i))).string()});
    t0 = Clock::now();
    for (const auto& r : run_cogs(dumps))
      if (r.exit_code != 0) return state.SkipWithError(("sok dump: " + r.err).c_str());
    state.counters["dump_s"] = since(t0);
    nodes[0]->drain();
    t0 = Clock::now();
    nodes[2]->stop(SIGKILL);
    nodes[0]->wait_for("peer n3 lost", 120);
    state.counters["lost_s"] = since(t0);
    t0 = Clock::now();
    nodes[2] = node(2, true);
    nodes[2]->wait_for("restored checkpoint", 300);
    state.counters["restore_s"] = since(t0);
    state.counters["modules"] = n;
  }
}
BENCHMARK(BM_RackScale)->Arg(1000)->Arg(10000)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace cog::testing

BENCHMARK_MAIN();
