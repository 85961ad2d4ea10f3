// The soak (issue 15): the whole robot (pamet's stand-in body, the movers, the learner's
// proto-modules, emo, age) in deterministic virtual time with periodic checkpoints (every
// 30 robot-minutes) for COG_SOAK_HOURS robot-hours (default 24, a robot-day), or until
// COG_SOAK_WALL_S wall seconds (default 900) run out — whichever comes first. Every
// robot-10-minutes it samples the process' resident memory and the number of modules; at
// the end it dumps, restores the dump into a fresh runtime and compares the two (each
// module's kind, state, connections and parameter memory). Figures in build/bench/soak.json;
// counters here:
//   robot_h            robot-hours reached
//   rss_mb_first/last  resident memory after the first robot-hour / at the end (MB)
//   rss_growth_mb_per_h  least-squares slope of RSS over robot time after the first hour
//   modules_first/last module count after the first hour / at the end
//   restore_equal      1 if the restored sok space equals the live one
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "actors/runtime.hpp"
#include "apps/commands.hpp"
#include "scenarios/robot_plan.hpp"
#include "tests/process.hpp"

namespace cog::testing {
namespace {

using Clock = std::chrono::steady_clock;
using Op = msg::ControlRequest;

double rss_mb() {
  std::ifstream s("/proc/self/status");
  std::string line;
  while (std::getline(s, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

double env_or(const char* name, double dflt) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : dflt;
}

msg::ControlReply op(actors::Runtime& rt, Op::Op o, const std::string& db = {}) {
  msg::ControlRequest r;
  r.set_op(o);
  r.set_db(db);
  return rt.control(r);
}

// Each module as the comparison sees it: kind, state, connections and parameter memory.
std::map<std::string, std::string> space(actors::Runtime& rt) {
  std::map<std::string, std::string> out;
  msg::ControlRequest r;
  r.set_op(Op::FIND);
  r.set_with_params(true);
  const auto reply = rt.control(r);
  for (const auto& m : reply.modules()) {
    std::set<std::string> sorted;  // in no particular order on either side
    for (const auto& c : m.connections())
      sorted.insert(c.src_module() + ":" + c.src_port() + ">" + c.dst_module() + ":" + c.dst_port());
    std::string conns;
    for (const auto& c : sorted) conns += c + ";";
    out[m.spec().name()] = m.spec().kind() + "|" + m.state() + "|" + conns + "|" + m.param_memory();
  }
  return out;
}

actors::RuntimeOptions options(const std::string& db) {
  actors::RuntimeOptions o;
  o.node_name = "soak";
  o.deterministic = true;
  o.node.db_dir = db;
  return o;
}

void BM_Soak(benchmark::State& state) {
  for (auto _ : state) {
    const double hours = env_or("COG_SOAK_HOURS", 24), wall_budget = env_or("COG_SOAK_WALL_S", 900);
    const auto dir = scratch_dir("soak");
    const auto db = dir + "/db";
    actors::KindRegistry kinds;
    apps::register_all_kinds(kinds);
    pamet::RobotConfig cfg;
    cfg.body = pamet::kKinematicBody;
    cfg.stimuli = {"tactile"};
    const auto plan = pamet::plan_robot(cfg);
    auto opts = options(db);
    opts.node.checkpoint_every_min = 30;
    actors::Runtime rt(opts, kinds);
    rt.build(plan.plan);
    nlohmann::json samples = nlohmann::json::array();
    const auto t0 = Clock::now();
    auto wall = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    double robot_s = 0;
    const double step_s = 600;
    while (robot_s < hours * 3600 && wall() < wall_budget) {
      rt.advance(step_s, plan.ports.tick_s);
      robot_s += step_s;
      samples.push_back({{"robot_h", robot_s / 3600}, {"wall_s", wall()}, {"rss_mb", rss_mb()},
                         {"modules", rt.ls().modules_size()}});
    }
    // The slope of RSS over robot time after the first hour (least squares), MB per robot-hour.
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& s : samples)
      if (s["robot_h"].get<double>() > 1.0) {
        const double x = s["robot_h"], y = s["rss_mb"];
        n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
    const double slope = n > 1 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : 0;
    const auto dump = op(rt, Op::DUMP, db);
    if (!dump.ok()) return state.SkipWithError(("dump: " + dump.error()).c_str());
    const auto live = space(rt);
    bool equal = false;
    std::size_t restored_modules = 0;
    std::vector<std::string> differ;  // modules whose kind, state, connections or parameter memory differ
    {
      actors::Runtime back(options(db), kinds);
      const auto r = op(back, Op::RESTORE, db);
      if (!r.ok()) return state.SkipWithError(("restore: " + r.error()).c_str());
      const auto again = space(back);
      restored_modules = again.size();
      equal = again == live;
      for (const auto& [name, what] : live) {
        auto it = again.find(name);
        if (it == again.end() || it->second != what) differ.push_back(name);
      }
    }
    const auto& first = samples.size() > 6 ? samples[5] : samples.front();
    const auto& last = samples.back();
    state.counters["robot_h"] = robot_s / 3600;
    state.counters["rss_mb_first"] = first["rss_mb"].get<double>();
    state.counters["rss_mb_last"] = last["rss_mb"].get<double>();
    state.counters["rss_growth_mb_per_h"] = slope;
    state.counters["modules_first"] = first["modules"].get<double>();
    state.counters["modules_last"] = last["modules"].get<double>();
    state.counters["restore_equal"] = equal ? 1 : 0;
    const char* b = std::getenv("COG_BINARY_DIR");
    const auto out = std::filesystem::path(b ? b : ".") / "bench";
    std::filesystem::create_directories(out);
    std::ofstream(out / "soak.json") << nlohmann::json{{"robot_h", robot_s / 3600},
                                                       {"wall_s", wall()},
                                                       {"rss_growth_mb_per_h", slope},
                                                       {"restore_equal", equal},
                                                       {"live_modules", live.size()},
                                                       {"restored_modules", restored_modules},
                                                       {"differ", differ},
                                                       {"dump", dump.text()},
                                                       {"samples", samples}}
                                            .dump(1)
                                     << "\n";
  }
}
BENCHMARK(BM_Soak)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace cog::testing

BENCHMARK_MAIN();
