// The robot on real `cog node` processes (loopback), measured:
//   BM_RobotTimeScale/C   the time scale the simulated Cog holds (its sim time against the
//                         wall clock, as the node reports it) at --time-scale 1, 2, 4, 8 —
//                         C = 0: one node, no rendering; 1: one node, the two wide cameras
//                         and eye/vision; 2: a 3-node rack (body + meso, perception, pamet)
//                         with the cameras. Counters held_xK; max_scale = the largest K held
//                         within 5 %.
//   BM_RobotStreams       on the 3-node rack at x1: the rates of motor/msprings' STATE.arm
//                         (50 Hz) and eye/vision's STATE.features (30 Hz) read on pamet's
//                         node, in the first seconds (while pamet spawns its 30 mover
//                         modellers) and later; the round trip of the robot's own streams —
//                         the pots (glue/uei:STATE.theta, Vector[14], 500 Hz) and a camera's
//                         frames (Image, 49 KB, 30 Hz) — from n1 through a relay on n2 and
//                         back, beside the same relay on n1 (lag modules, actors/generic_kinds.hpp).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "tests/process.hpp"

namespace cog::testing {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return scratch_dir(name); }

int port(int k) { return 23000 + (getpid() % 1000) * 4 + k; }

std::string rack_file(const fs::path& dir) {
  const auto f = (dir / "rack.textproto").string();
  std::ofstream o(f);
  o << "name: \"bench3\"\n";
  for (int i = 0; i < 3; ++i)
    o << "nodes { name: \"n" << i + 1 << "\" host: \"127.0.0.1\" port: " << port(i) << " }\n";
  for (const char* p : {"sim/", "glue/", "motor/", "probe/"}) o << "placements { prefix: \"" << p << "\" node: \"n1\" }\n";
  for (const char* p : {"touch", "eye/", "head/", "relay/"}) o << "placements { prefix: \"" << p << "\" node: \"n2\" }\n";
  for (const char* p : {"movers/", "proto-", "_", "emo/", "age", "watch/"}) o << "placements { prefix: \"" << p << "\" node: \"n3\" }\n";
  return f;
}

// A robot booted for a measurement: one node or the 3-node rack; `world` is the node of sim/world.
struct BootedRobot {
  std::vector<std::unique_ptr<Daemon>> nodes;
  Daemon* world = nullptr;
  BootedRobot(int config, double scale, const fs::path& dir) {
    const auto k = std::to_string(scale);
    if (config < 2) {
      std::vector<std::string> args{"node", "--insecure", "--listen", "127.0.0.1:" + std::to_string(port(0)), "--robot",
                                    "--time-scale", k, "--db", (dir / "db").string()};
      if (config == 1) args.push_back("--vision");
      nodes.push_back(std::make_unique<Daemon>(args, "listening on"));
    } else {
      const auto rack = rack_file(dir);
      for (int i = 0; i < 3; ++i)
        nodes.push_back(std::make_unique<Daemon>(
            std::vector<std::string>{"node", "--insecure", "--rack", rack, "--name", "n" + std::to_string(i + 1), "--time-scale",
                                     k, "--db", (dir / ("db" + std::to_string(i))).string()},
            "listening on"));
      const auto boot = run_cog({"boot", "--rack", rack, "--robot", "--vision"});
      if (boot.exit_code != 0) throw std::runtime_error("cog boot: " + boot.err);
    }
    world = nodes[0].get();
  }
  // The factor the body held over the node's next 10 s report.
  double held() {
    const auto line = world->wait_for("the simulated body held", 40);
    static const std::regex x(R"(held x([0-9.eE+-]+))");
    std::smatch m;
    return std::regex_search(line, m, x) ? std::stod(m[1]) : 0.0;
  }
};

void BM_RobotTimeScale(benchmark::State& state) {
  const int config = static_cast<int>(state.range(0));
  for (auto _ : state) {
    double max_scale = 0;
    for (double k : {1.0, 2.0, 4.0, 8.0}) {
      const auto dir = scratch("robot_scale");
      BootedRobot robot(config, k, dir);
      robot.held();  // the first report includes the boot
      const double h = robot.held();
      state.counters["held_x" + std::to_string(static_cast<int>(k))] = h;
      if (h >= 0.95 * k) max_scale = k;
    }
    state.counters["max_scale"] = max_scale;
  }
}
BENCHMARK(BM_RobotTimeScale)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// "n=… rate=…Hz lag p50=…ms p99=…ms max=…ms" of a lag module, as numbers.
std::map<std::string, double> lag_status(const std::string& module, const std::string& node) {
  const auto r = run_cog({"sok", "ls", "--json", "--node", node});
  std::map<std::string, double> out;
  if (r.exit_code != 0) return out;
  for (const auto& m : nlohmann::json::parse(r.out))
    if (m["name"] == module) {
      static const std::regex kv(R"(([a-z0-9]+)=([0-9.eE+-]+))");
      const std::string s = m["status"];
      for (auto it = std::sregex_iterator(s.begin(), s.end(), kv); it != std::sregex_iterator(); ++it)
        out[(*it)[1]] = std::stod((*it)[2]);
    }
  return out;
}

void must(const Run& r) {
  if (r.exit_code != 0) throw std::runtime_error(r.err);
}

void BM_RobotStreams(benchmark::State& state) {
  for (auto _ : state) {
    const auto dir = scratch("robot_streams");
    BootedRobot robot(2, 1.0, dir);
    const auto n1 = "127.0.0.1:" + std::to_string(port(0)), n3 = "127.0.0.1:" + std::to_string(port(2));
    // pamet's node watches the body's loops (placed on n3 by watch/).
    must(run_cog({"sok", "spawn", "lag", "watch/arm", "--node", n1}));
    must(run_cog({"sok", "connect", "motor/msprings:STATE.arm", "watch/arm:STATE.in", "--node", n1}));
    must(run_cog({"sok", "spawn", "lag", "watch/features", "--node", n1}));
    must(run_cog({"sok", "connect", "eye/vision:STATE.features", "watch/features:STATE.in", "--node", n1}));
    std::this_thread::sleep_for(std::chrono::seconds(5));
    const auto arm_early = lag_status("watch/arm", n3), features_early = lag_status("watch/features", n3);
    // Round trips n1 → n2 → n1 of the pots and the frames, and the same through a relay on n1.
    for (const auto& [what, src, type] :
         std::vector<std::tuple<std::string, std::string, std::string>>{
             {"pots", "glue/uei:STATE.theta", "cog.msg.Vector"},
             {"frames", "glue/framegrabber/right_wide:STATE.image", "cog.msg.Image"}}) {
      for (const std::string where : {"relay/", "local/"}) {  // relay/ is placed on n2, local/ stays on n1
        const auto relay = where + what, lag = "probe/" + where.substr(0, where.size() - 1) + "-" + what;
        must(run_cog({"sok", "spawn", "relay", relay, "type=" + type, "--node", n1}));
        must(run_cog({"sok", "spawn", "lag", lag, "type=" + type, "--node", n1}));
        must(run_cog({"sok", "connect", src, relay + ":STATE.in", "--node", n1}));
        must(run_cog({"sok", "connect", relay + ":STATE.out", lag + ":STATE.in", "--node", n1}));
      }
    }
    std::this_thread::sleep_for(std::chrono::seconds(15));
    const auto arm = lag_status("watch/arm", n3), features = lag_status("watch/features", n3);
    state.counters["arm_hz_while_spawning"] = arm_early.count("rate") ? arm_early.at("rate") : 0;
    state.counters["arm_hz"] = arm.count("rate") ? arm.at("rate") : 0;
    state.counters["features_hz_while_spawning"] = features_early.count("rate") ? features_early.at("rate") : 0;
    state.counters["features_hz"] = features.count("rate") ? features.at("rate") : 0;
    for (const std::string what : {"pots", "frames"})
      for (const std::string where : {"relay", "local"}) {
        const auto s = lag_status("probe/" + where + "-" + what, n1);
        const auto key = what + (where == "relay" ? "_rtt_n2" : "_rtt_n1");
        state.counters[key + "_p50_ms"] = s.count("p50") ? s.at("p50") : -1;
        state.counters[key + "_p99_ms"] = s.count("p99") ? s.at("p99") : -1;
        state.counters[key + "_hz"] = s.count("rate") ? s.at("rate") : -1;
      }
  }
}
BENCHMARK(BM_RobotStreams)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace cog::testing

BENCHMARK_MAIN();
