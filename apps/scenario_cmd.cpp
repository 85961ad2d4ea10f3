// `cog scenario run FILE [--seed S] [--json] [--fast] [--body cog|kinematic] [--db DIR] [--report FILE.html]`
// Runs a trainer's scenario (scenarios/scenario.proto) in deterministic virtual time on
// pamet's modules, with a progress line on stderr, prints the measurements, and writes
// an HTML report with the thesis' figures next to the file (FILE without .textproto + .html,
// in the current directory) unless --report says where.
#include <filesystem>
#include <iostream>

#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"
#include "scenarios/runner.hpp"

namespace cog::apps {

int cmd_scenario(int argc, char** argv) {
  Args args(argc, argv, 2, {"json", "fast", "quiet"}, {"seed", "db", "report", "body"});
  const auto& pos = args.positional();
  COG_REQUIRE(pos.size() == 2 && pos[0] == "run",
              "usage: cog scenario run FILE [--seed S] [--json] [--fast] [--body cog|kinematic] [--db DIR] [--report FILE.html]");
  const auto s = pamet::load_scenario(pos[1]);
  pamet::ScenarioOptions o;
  const long seed = args.get_int("seed", 1);
  COG_REQUIRE(seed >= 0, "--seed must be >= 0");
  o.seed = static_cast<std::uint64_t>(seed);
  o.fast = args.flag("fast");
  o.db = args.get("db", "");
  o.body = args.get("body", "");
  o.report_html = args.get("report", std::filesystem::path(pos[1]).stem().string() + ".html");
  if (!args.flag("quiet")) o.progress = &std::cerr;
  const auto r = pamet::run_scenario(s, o);
  if (args.flag("json")) {
    std::cout << r.dump(2) << std::endl;
    return 0;
  }
  std::cout << "scenario " << s.name() << " (seed " << o.seed << (o.fast ? ", fast" : "") << ", body " << r["body"].get<std::string>()
            << ", robot time " << r["robot_time_s"].get<double>() << " s)\n";
  for (auto it = r["measurements"].begin(); it != r["measurements"].end(); ++it)
    std::cout << "  " << it.key() << ": " << it->dump() << "\n";
  std::cout << "  learned: " << r["learned"].dump() << "\n  report: " << o.report_html << "\n";
  if (r.contains("db")) std::cout << "  db: " << r["db"].dump() << "\n";
  for (const auto& e : r["spawn_errors"]) std::cout << "  spawn error: " << e.get<std::string>() << "\n";
  return 0;
}

}  // namespace cog::apps
