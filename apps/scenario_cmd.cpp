// `cog scenario run FILE [--seed S] [--json] [--fast] [--body cog|kinematic] [--db DIR] [--restore DIR] [--report FILE.html]
//  [--groups arm,hand] [--stimuli tactile,visual] [--power-cut]`
// Runs a trainer's scenario (scenarios/scenario.proto) in deterministic virtual time on
// pamet's modules, with a progress line on stderr, prints the measurements, and writes
// an HTML report with the thesis' figures next to the file (FILE without .textproto + .html,
// in the current directory) unless --report says where. --restore starts from the robot a
// checkpoint holds (a deterministic lesson's --db, or a live node's `cog sok dump`).
// --groups/--stimuli boot the robot with those instead of the file's; --power-cut (cog
// life's lessons) prints the result as one JSON line after the checkpoint, closes stdout
// and waits to be killed, as a power cut ends a robot.
// `cog scenario run FILE --node HOST:PORT [--certs DIR] [--fast] [--seed S] [--json]`
// plays the lesson on a live robot instead (booted with `cog node --robot` or `cog boot
// --rack FILE --robot`): a trainer module with the lesson is spawned on the robot (in
// place of one that played an earlier lesson), and the tool waits for its result.
#include <google/protobuf/text_format.h>
#include <unistd.h>

#include <cstdio>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include "actors/requests.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "apps/robot_args.hpp"
#include "apps/tool_client.hpp"
#include "common/check.hpp"
#include "pamet/modules/registry.hpp"
#include "scenarios/robot_plan.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/trainer_module.hpp"

namespace cog::apps {
namespace {

bool exists(ToolClient& tool, const caf::actor& node, const std::string& name) {
  auto r = actors::module_request(msg::ControlRequest::FIND, name);
  const auto reply = tool.must(node, r, "asking the robot's node");
  for (const auto& m : reply.modules())
    if (m.spec().name() == name) return true;
  return false;
}

// Plays the lesson on the robot at `where`; returns the trainer's result.
nlohmann::json run_on_node(const scenario::Scenario& s, const std::string& where, const Args& args, std::uint64_t seed,
                           bool fast) {
  ToolClient tool(tool_net(args));
  const auto node = tool.reach(where);
  const bool cog = exists(tool, node, "sim/world");
  COG_REQUIRE(cog || exists(tool, node, "body"),
              "no robot on " << where << " (boot one with `cog node --robot` or `cog boot --rack FILE --robot`)");
  const auto body = cog ? pamet::kCogBody : pamet::kKinematicBody;
  auto cfg = pamet::robot_config(s, body, fast, seed);
  cfg.vision = cog && exists(tool, node, "eye/vision");
  bool visual = false;
  for (const auto& st : s.stimuli()) visual = visual || st == "visual";
  COG_REQUIRE(!visual || !cog || cfg.vision, "the lesson shows things, and the robot on " << where
                                                  << " has no vision (boot it with --vision)");
  cfg.vision = cfg.vision || visual;
  const auto ports = pamet::plan_robot(cfg).ports;
  if (exists(tool, node, pamet::kTrainerKind)) {  // an earlier lesson's trainer leaves the room
    tool.must(node, actors::module_request(msg::ControlRequest::EXIT, pamet::kTrainerKind), "removing the earlier trainer");
    for (int i = 0; i < 100 && exists(tool, node, pamet::kTrainerKind); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::string text;
  google::protobuf::TextFormat::PrintToString(s, &text);
  const auto plan = pamet::trainer_plan(cfg, ports, text, fast);
  for (const auto& m : plan.modules) tool.must(node, actors::spawn_request(m), "spawning the trainer");
  for (const auto& c : plan.connections) tool.must(node, actors::connect_request(c), "connecting the trainer");
  if (!args.flag("quiet"))
    std::cerr << "lesson " << s.name() << " on " << where << ": the robot learns with the settings it was booted with"
              << std::endl;
  const double timeout_s = args.get_double("timeout", 0);
  const auto t0 = std::chrono::steady_clock::now();
  std::string last_line;
  while (true) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const auto reply = tool.must(node, pamet::find_request(pamet::kTrainerKind), "asking the trainer");
    nlohmann::json memory = nlohmann::json::object();
    for (const auto& m : reply.modules())
      if (m.spec().name() == pamet::kTrainerKind && !m.param_memory().empty()) memory = nlohmann::json::parse(m.param_memory());
    if (memory.contains("result")) {
      if (!last_line.empty()) std::cerr << "\n";
      return memory["result"];
    }
    if (!args.flag("quiet") && memory.contains("progress")) {
      const auto& p = memory["progress"];
      const auto line = "[" + s.name() + "] robot time " + std::to_string(static_cast<long>(p["robot_time_s"].get<double>())) +
                        " s, phase " + p["phase_name"].get<std::string>() + ", learned " + p["learned"].dump();
      if (line != last_line) std::cerr << "\r" << line << "   " << std::flush;
      last_line = line;
    }
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    COG_REQUIRE(timeout_s <= 0 || waited < timeout_s, "the lesson did not end within --timeout " << timeout_s << " s");
  }
}

}  // namespace

int cmd_scenario(int argc, char** argv) {
  Args args(argc, argv, 2, "scenario");
  const auto& pos = args.positional();
  COG_REQUIRE(pos.size() == 2 && pos[0] == "run",
              "usage: cog scenario run FILE [--seed S] [--json] [--fast] [--body cog|kinematic] [--db DIR] [--restore DIR] "
              "[--report FILE.html] [--groups arm,hand] [--stimuli tactile,visual] [--power-cut] "
              "| cog scenario run FILE --node HOST:PORT [--certs DIR] [--fast] [--seed S] [--timeout S] [--json]");
  const auto s = pamet::load_scenario(pos[1]);
  const long seed = args.get_int("seed", 1);
  COG_REQUIRE(seed >= 0, "--seed must be >= 0");
  nlohmann::json r;
  std::string report;
  if (args.has("node")) {
    COG_REQUIRE(!args.has("db") && !args.has("report") && !args.has("body") && !args.has("restore"),
                "--node plays the lesson on a live robot: its body is the robot's; checkpoint it with `cog sok dump`");
    r = run_on_node(s, args.get("node", ""), args, static_cast<std::uint64_t>(seed), args.flag("fast"));
  } else {
    pamet::ScenarioOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    o.fast = args.flag("fast");
    o.db = args.get("db", "");
    o.body = args.get("body", "");
    o.restore = args.get("restore", "");
    if (args.has("groups")) o.groups = split_list(args.get("groups", ""));
    if (args.has("stimuli")) o.stimuli = split_list(args.get("stimuli", ""));
    COG_REQUIRE(!args.flag("power-cut") || (args.has("db") && args.flag("json")),
                "--power-cut waits for a SIGKILL after the checkpoint: it needs --db DIR and --json");
    o.report_html = args.get("report", std::filesystem::path(pos[1]).stem().string() + ".html");
    report = o.report_html;
    if (!args.flag("quiet")) o.progress = &std::cerr;
    r = pamet::run_scenario(s, o);
  }
  r.erase("samples");
  if (args.flag("power-cut")) {  // a life's lesson: the result on one line, then the power goes (cog life's SIGKILL)
    std::cout << r.dump() << std::endl;
    std::fclose(stdout);
    ::close(1);
    for (;;) ::pause();
  }
  if (args.flag("json")) {
    std::cout << r.dump(2) << std::endl;
    return 0;
  }
  std::cout << "scenario " << s.name() << " (seed " << seed << (r["fast"].get<bool>() ? ", fast" : "") << ", body "
            << r["body"].get<std::string>() << ", robot time " << r["robot_time_s"].get<double>() << " s)\n";
  for (auto it = r["measurements"].begin(); it != r["measurements"].end(); ++it)
    std::cout << "  " << it.key() << ": " << it->dump() << "\n";
  std::cout << "  learned: " << r["learned"].dump() << "\n";
  if (!report.empty()) std::cout << "  report: " << report << "\n";
  if (r.contains("db")) std::cout << "  db: " << r["db"].dump() << "\n";
  if (r.contains("spawn_errors"))
    for (const auto& e : r["spawn_errors"]) std::cout << "  spawn error: " << e.get<std::string>() << "\n";
  return 0;
}

}  // namespace cog::apps
