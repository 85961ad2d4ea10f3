// `cog demo [--body B] [--db DIR] [--out DIR] [--seed S] [--jobs N] [--json]`: the main
// job. Runs the chapter-7 curriculum when pamet registers it (the experiment
// "curriculum"), each stage a `cog experiment` child process, in parallel lanes
// (apps/demo_runner.hpp); before that, it booted a node with the example network in
// virtual time, printed sok space, and ran the meso reproductions.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "apps/demo_runner.hpp"
#include "apps/demo_schedule.hpp"
#include "common/check.hpp"

namespace cog::apps {
namespace {

void print_sok_space(const msg::ControlReply& ls) {
  for (const auto& m : ls.modules()) {
    std::cout << "  " << m.spec().name() << "  kind=" << m.spec().kind() << "  state=" << m.state()
              << "  restarts=" << m.restarts();
    if (!m.status().empty()) std::cout << "  " << m.status();
    std::cout << "\n";
  }
}

int example_demo(std::uint64_t seed) {
  actors::KindRegistry kinds;
  register_all_kinds(kinds);
  actors::RuntimeOptions opts;
  opts.node_name = "demo";
  opts.seed = seed;
  opts.deterministic = true;
  opts.digest = true;
  actors::Runtime rt(opts, kinds);
  rt.build(actors::example_network_modules(), actors::example_network_connections());
  rt.advance(10.0);
  std::cout << "sok space after 10 robot-seconds (" << rt.digest().count() << " messages, digest "
            << std::hex << rt.digest().value() << std::dec << "):\n";
  print_sok_space(rt.ls());
  return 0;
}

// A row of the stage table: its key, which experiment, on the simulated Cog or not, fast
// or full, and its cost for the scheduler: the CPU time its child took in a 2-lane demo
// on an otherwise idle 2-core machine (s; `cog demo` prints it per stage).
struct StageSpec {
  std::string key, experiment;
  bool on_cog = false, fast = false;
  double expected_s = 0;
};

// The stand-in curriculum at full length, in the thesis' order.
std::vector<StageSpec> curriculum_stages() {
  return {{"movers", "movers", false, false, 17},
          {"pointing", "pointing", false, false, 1.3},
          {"visual-triggers", "visual-triggers", false, false, 3.7},
          {"toys", "toys", false, false, 4.3},
          {"postures", "postures", false, false, 2.3},
          {"shaping", "shaping", false, false, 4.3}};
}

// Without --body: the simulated Cog (MuJoCo, meso's muscles, touch on its FSR pads, vision)
// runs the curriculum in its fast variants (pointing full was 175 s of CPU, on the path
// that set the demo's wall time: 578 s, against 10 minutes allowed); then
// the stand-in curriculum. With --body: the stand-in curriculum's stages on that body (at
// the stand-in's costs: on Cog their full variants run far longer, movers most).
std::vector<StageSpec> stage_table(bool with_cog) {
  std::vector<StageSpec> t;
  if (with_cog)
    t = {{"movers (Cog, fast)", "movers", true, true, 82},
         {"pointing (Cog, fast)", "pointing", true, true, 65},
         {"postures (Cog, fast)", "postures", true, true, 39},
         {"visual-triggers (Cog, fast)", "visual-triggers", true, true, 391},
         {"shaping (Cog, fast)", "shaping", true, true, 425},
         {"reach (Cog, fast)", "reach", true, true, 7}};
  for (auto& st : curriculum_stages()) t.push_back(st);
  return t;
}

// Where a demo's children write: figures, reports, checkpoints.
struct DemoDirs {
  std::string out, db, body;
  std::uint64_t seed = 1;
};

// The child's command line: `experiment NAME --json --progress --seed S [--fast] [--body B]
// --out DIR [--db DIR]` (its progress lines go to its log).
std::vector<std::string> child_args(const StageSpec& st, const DemoDirs& d) {
  std::vector<std::string> a{"experiment", st.experiment, "--json", "--progress", "--seed", std::to_string(d.seed)};
  if (st.fast) a.push_back("--fast");
  const std::string body = st.on_cog ? "cog" : d.body;
  if (!body.empty()) a.insert(a.end(), {"--body", body});
  a.insert(a.end(), {"--out", st.on_cog ? d.out + "/cog" : d.out});
  if (!d.db.empty()) a.insert(a.end(), {"--db", st.on_cog ? d.db + "/cog" : d.db});
  return a;
}

// Without pamet's curriculum: the example network, then every reproduction in this process.
int reproductions_demo(const ExperimentRegistry& reg, const DemoDirs& d) {
  example_demo(d.seed);
  std::cout << "\nthesis reproductions:\n";
  ExperimentContext ctx;
  ctx.seed = d.seed;
  ctx.out_dir = d.out;
  ctx.db = d.db;
  ctx.body = d.body;
  for (const auto& n : reg.names()) std::cout << "  " << n << ": " << reg.get(n).run(ctx).dump() << "\n";
  return 0;
}

// This executable, for the children: /proc/self/exe, else argv[0].
std::string self_binary(const char* argv0) {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string(argv0);
}

// The number of online CPUs (-1 when unknown).
long online_cpus() { return sysconf(_SC_NPROCESSORS_ONLN); }

// The demo's first line: how many stages in how many lanes, the expected wall time.
void say_plan(const std::vector<ChildStage>& stages, int lanes, const std::string& dir) {
  std::vector<double> cost;
  for (const auto& st : stages) cost.push_back(st.expected_s);
  std::cout << "[demo] " << stages.size() << " stages in " << lanes << " lane" << (lanes == 1 ? "" : "s")
            << ", longest first (expected about " << static_cast<long>(plan_wall_s(plan_lanes(cost, lanes)))
            << " s); each a `cog experiment` child, its JSON and log under " << dir << std::endl;
}

}  // namespace

int cmd_demo(int argc, char** argv) {
  Args args(argc, argv, 2, "demo");
  const auto t0 = std::chrono::steady_clock::now();  // the demo's wall time, for the summary only
  const char* bin = std::getenv("COG_BINARY_DIR");
  DemoDirs dirs;
  dirs.seed = static_cast<std::uint64_t>(args.get_int("seed", 1));
  dirs.out = args.get("out", std::string(bin ? bin : "build") + "/experiments");
  dirs.db = args.get("db", std::string(bin ? bin : "build") + "/demo-checkpoints");  // one RocksDB per stage
  dirs.body = args.get("body", "");
  ExperimentRegistry reg;
  register_all_experiments(reg);
  const auto names = reg.names();
  if (std::find(names.begin(), names.end(), "curriculum") == names.end()) return reproductions_demo(reg, dirs);
  std::vector<ChildStage> stages;
  for (const auto& st : stage_table(dirs.body.empty()))
    stages.push_back({st.key, reg.get(st.experiment).description, child_args(st, dirs), st.expected_s});
  const std::optional<long> jobs = args.has("jobs") ? std::optional<long>(args.get_int("jobs", 0)) : std::nullopt;
  const int lanes = lane_count(jobs, online_cpus(), stages.size());
  say_plan(stages, lanes, dirs.out + "/demo");
  const int status = run_demo(self_binary(argv[0]), stages, lanes, dirs.out + "/demo", args.flag("json"), std::cout);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "demo finished in " << wall << " s wall time; figures under " << dirs.out << "\n";
  return status;
}

}  // namespace cog::apps
