// `cog demo`: the main job. Runs the chapter-7 curriculum when pamet registers it (the
// experiment "curriculum"); before that, it boots a node with the example network in
// virtual time, prints sok space, and runs the meso reproductions.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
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

// One row per curriculum stage: its criteria, rewards given, robot time, report.
void print_summary(const nlohmann::json& j) {
  std::cout << "\nchapter-7 curriculum summary\n";
  std::printf("  %-20s %-10s %-10s %8s %10s  %s\n", "stage", "body", "criteria", "rewards", "robot_s", "metrics");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!it->is_object()) continue;
    const auto& st = *it;
    int pass = 0, total = 0;
    if (st.contains("criteria"))
      for (auto c = st["criteria"].begin(); c != st["criteria"].end(); ++c) {
        ++total;
        pass += c->get<bool>() ? 1 : 0;
      }
    std::string metrics;
    for (const char* k : {"precision", "recall", "elbow_r2", "thumb_r2", "hit_rate", "false_rate", "correct_rate",
                          "wrong_rate", "raise_rad", "triggered"})
      if (st.contains(k) && st[k].is_number()) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "%s%s=%.3g", metrics.empty() ? "" : " ", k, st[k].get<double>());
        metrics += buf;
      }
    const double rewards = st.contains("rewards") && st["rewards"].is_number() ? st["rewards"].get<double>() : 0;
    const double robot_s = st.contains("robot_time_s") ? st["robot_time_s"].get<double>() : 0;
    const std::string body = st.contains("body") && st["body"].is_string() ? st["body"].get<std::string>() : "?";
    std::printf("  %-20s %-10s %3d/%-6d %8.0f %10.0f  %s\n", it.key().c_str(), body.c_str(), pass, total, rewards,
                robot_s, metrics.c_str());
    if (st.contains("report")) std::cout << "  " << std::string(20, ' ') << " report: " << st["report"].get<std::string>() << "\n";
    if (st.contains("db"))
      std::cout << "  " << std::string(20, ' ') << " checkpoint: " << st["db"]["dir"].get<std::string>() << " id "
                << st["db"]["checkpoint_id"].dump() << "\n";
  }
}

}  // namespace

int cmd_demo(int argc, char** argv) {
  Args args(argc, argv, 2, {"json"}, {"seed", "out", "db", "body"});
  const auto seed = static_cast<std::uint64_t>(args.get_int("seed", 1));
  const auto t0 = std::chrono::steady_clock::now();  // the demo's wall time, for the summary only
  ExperimentRegistry reg;
  register_all_experiments(reg);
  const char* bin = std::getenv("COG_BINARY_DIR");
  ExperimentContext ctx;
  ctx.seed = seed;
  ctx.out_dir = args.get("out", std::string(bin ? bin : "build") + "/experiments");
  ctx.db = args.get("db", std::string(bin ? bin : "build") + "/demo-checkpoints");  // one RocksDB per stage
  ctx.body = args.get("body", "");
  const auto names = reg.names();
  if (std::find(names.begin(), names.end(), "curriculum") != names.end()) {
    // The curriculum's stages, one by one with a progress line each. Without --body the
    // demo first runs the simulated Cog (MuJoCo, meso's muscles, touch on its FSR pads):
    // it discovers its movers (fast variant), learns to point on a touch and learns the
    // postures it is guided to (full length); then every stage runs at full length on
    // each scenario file's body.
    struct Stage {
      std::string key, experiment;
      ExperimentContext ctx;
    };
    std::vector<Stage> stages;
    if (ctx.body.empty()) {
      ExperimentContext on_cog = ctx;
      on_cog.body = "cog";
      on_cog.fast = true;
      on_cog.out_dir = ctx.out_dir + "/cog";
      on_cog.db = ctx.db.empty() ? "" : ctx.db + "/cog";
      stages.push_back({"movers (Cog, fast)", "movers", on_cog});
      on_cog.fast = false;
      stages.push_back({"pointing (Cog)", "pointing", on_cog});
      stages.push_back({"postures (Cog)", "postures", on_cog});
    }
    for (const char* stage : {"movers", "pointing", "visual-triggers", "postures", "shaping"})
      stages.push_back({stage, stage, ctx});
    nlohmann::json j = nlohmann::json::object();
    for (const auto& st : stages) {
      const auto s0 = std::chrono::steady_clock::now();
      std::cout << "[demo] " << st.key << ": " << reg.get(st.experiment).description << " ..." << std::flush;
      j[st.key] = reg.get(st.experiment).run(st.ctx);
      std::cout << " done in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count()
                << " s (body " << j[st.key].value("body", std::string("?")) << ", robot time "
                << j[st.key].value("robot_time_s", 0.0) << " s)" << std::endl;
    }
    if (args.flag("json")) std::cout << j.dump(2) << "\n";
    print_summary(j);
  } else {
    example_demo(seed);
    std::cout << "\nthesis reproductions:\n";
    for (const auto& n : names) {
      const auto j = reg.get(n).run(ctx);
      std::cout << "  " << n << ": " << j.dump() << "\n";
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "demo finished in " << wall << " s wall time; figures under " << ctx.out_dir << "\n";
  return 0;
}

}  // namespace cog::apps
