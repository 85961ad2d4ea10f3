// `cog life FILE [--seed S] [--fast] [--body cog|kinematic] [--out DIR] [--db DIR] [--json]`
// One robot through a life's lessons (scenarios/life.proto). Each lesson, and the test of
// every skill learned so far that follows it, runs in a new `cog scenario run` process
// that restores the checkpoint the previous one left in DIR (robot time and age going on),
// checkpoints the robot when done, prints its result and is then ended by SIGKILL — a
// power cut between lessons. Prints the per-lesson, per-skill table (or the JSON).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <google/protobuf/text_format.h>

#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"
#include "scenarios/life.hpp"
#include "scenarios/scenario_file.hpp"

extern char** environ;

namespace cog::apps {
namespace {

std::string self_exe(const char* argv0) {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string(argv0);
}

std::string joined(const google::protobuf::RepeatedPtrField<std::string>& v, const char* fallback) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s.empty() ? fallback : s;
}

// Runs `exe args` (a `cog scenario run … --power-cut`): reads its one JSON line until it
// closes stdout, then cuts its power (SIGKILL) and checks that it was still waiting, so
// the checkpoint it wrote is the robot's last state. stderr goes to log.
nlohmann::json run_and_cut(const std::string& exe, const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int fds[2];
  COG_REQUIRE(::pipe2(fds, O_CLOEXEC) == 0, "life: cannot make a pipe");  // the child keeps only its dup as stdout
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    COG_REQUIRE(false, "life: cannot start " << exe << ": " << std::strerror(rc));
  }
  std::string out;
  char buf[65536];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  ::kill(pid, SIGKILL);  // the power cut
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool cut = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  COG_REQUIRE(cut, "life: the lesson's process ended by itself (" << (WIFEXITED(status) ? "exit status " : "status ")
                                                                  << (WIFEXITED(status) ? WEXITSTATUS(status) : status)
                                                                  << "; see " << log << ")");
  auto j = nlohmann::json::parse(out, nullptr, false);
  COG_REQUIRE(j.is_object(), "life: the lesson's process printed no result (see " << log << ")");
  return j;
}

}  // namespace

int cmd_life(int argc, char** argv) {
  Args args(argc, argv, 2, "life");
  const auto& pos = args.positional();
  COG_REQUIRE(pos.size() == 1,
              "usage: cog life FILE [--seed S] [--fast] [--body cog|kinematic] [--out DIR] [--db DIR] [--json]");
  const auto loaded = pamet::load_life(pos[0]);
  const auto& life = loaded.life;
  const long seed = args.get_int("seed", 1);
  COG_REQUIRE(seed >= 0, "--seed must be >= 0");
  const bool fast = args.flag("fast");
  const std::string body = args.get("body", life.body().empty() ? pamet::kCogBody : life.body());
  COG_REQUIRE(body == pamet::kCogBody || body == pamet::kKinematicBody, "--body must be cog or kinematic, got '" << body << "'");
  const std::string out = args.get("out", "build/life/" + life.name() + "-" + body + "-seed" + std::to_string(seed));
  const std::string db = args.get("db", out + "/db");
  std::filesystem::create_directories(out);
  COG_REQUIRE(!std::filesystem::exists(db) || std::filesystem::is_empty(db) || !args.has("db"),
              "life: --db " << db << " holds another robot's checkpoints: give an empty or new folder");
  std::filesystem::remove_all(db);  // a life begins with a new robot (the default db is this command's own)
  const std::string exe = self_exe(argv[0]);
  const std::string groups = joined(life.groups(), "arm,hand"), stimuli = joined(life.stimuli(), "tactile,visual");

  nlohmann::json report{{"name", life.name()}, {"seed", seed}, {"body", body}, {"fast", fast}, {"db", db},
                        {"lessons", nlohmann::json::array()}};
  bool all = true;
  double robot_t = 0;
  auto run = [&](const std::string& file, bool f, std::uint64_t s, bool restore, const std::string& stem) {
    std::vector<std::string> a{"scenario", "run", file, "--seed", std::to_string(s), "--body", body, "--groups", groups,
                               "--stimuli", stimuli, "--db", db, "--json", "--power-cut", "--report", out + "/" + stem + ".html"};
    if (f) a.push_back("--fast");
    if (restore) a.insert(a.end(), {"--restore", db});
    return run_and_cut(exe, a, out + "/" + stem + ".log");
  };
  for (std::size_t k = 0; k < loaded.steps.size(); ++k) {
    const auto& st = loaded.steps[k];
    const bool f = fast || st.lesson.fast();
    const auto stem = std::to_string(k + 1) + "-" + st.skill;
    std::cerr << "[life] lesson " << k + 1 << "/" << loaded.steps.size() << " " << st.skill << " (" << (f ? "fast" : "full")
              << ")" << std::endl;
    // Seeds: the first lesson the life's own (as `cog scenario run --seed S` of it), then S + 1000 k,
    // and S + 1000 k + 500 for each retention test.
    const auto lesson_seed = static_cast<std::uint64_t>(seed) + 1000 * k;
    const auto lesson = run(st.path, f, lesson_seed, k > 0, stem);
    std::vector<pamet::LifeStep> learned(loaded.steps.begin(), loaded.steps.begin() + static_cast<long>(k) + 1);
    const auto test = pamet::retention_scenario(life, learned, fast);
    std::string text;
    google::protobuf::TextFormat::PrintToString(test, &text);
    const auto test_file = out + "/" + stem + "-retention.textproto";
    std::ofstream(test_file) << text;
    std::cerr << "[life] retention test after " << st.skill << std::endl;
    const auto retention = run(test_file, false, lesson_seed + 500, true, stem + "-retention");
    const double t0 = robot_t;
    robot_t = retention["robot_time_s"].get<double>();
    nlohmann::json row{{"index", k},
                       {"skill", st.skill},
                       {"fast", f},
                       {"robot_time_s", lesson["robot_time_s"]},
                       {"lesson_s", lesson["robot_time_s"].get<double>() - t0},
                       {"retention_end_s", robot_t},
                       {"rewards", lesson["measurements"].value("rewards", nlohmann::json())},
                       {"learned", lesson["learned"]},
                       {"lesson", pamet::skill_row(st, lesson["measurements"], "")},
                       {"retention", nlohmann::json::array()}};
    bool pass = row["lesson"]["pass"].get<bool>();
    for (const auto& s : learned) {
      auto r = pamet::skill_row(s, retention["measurements"], s.skill + "/");
      pass = pass && r["pass"].get<bool>();
      row["retention"].push_back(r);
    }
    row["pass"] = pass;
    all = all && pass;
    report["lessons"].push_back(row);
    std::ofstream(out + "/" + stem + ".json") << lesson.dump(1);
    std::ofstream(out + "/" + stem + "-retention.json") << retention.dump(1);
  }
  report["pass"] = all;
  std::ofstream(out + "/life.json") << report.dump(2);
  if (args.flag("json"))
    std::cout << report.dump(2) << std::endl;
  else
    std::cout << pamet::life_table(report);
  return all ? 0 : 1;
}

}  // namespace cog::apps
