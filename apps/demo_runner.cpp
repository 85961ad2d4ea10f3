#include "apps/demo_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>

#include "apps/demo_schedule.hpp"
#include "common/check.hpp"

extern char** environ;

namespace cog::apps {
namespace {

using Clock = std::chrono::steady_clock;

// A started child: which stage, where its output goes, when it began.
struct Running {
  std::size_t index;
  std::string json_path, log_path;
  Clock::time_point t0;
};

// Starts `binary ARGS...` with stdin from /dev/null, stdout into json_path and stderr into
// log_path; returns the child's pid, or -errno when it could not start.
pid_t spawn_child(const std::string& binary, const std::vector<std::string>& args, const std::string& json_path,
                  const std::string& log_path) {
  std::vector<char*> argv{const_cast<char*>(binary.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, json_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -rc;
}

// Why a child's exit status (waitpid form) is a failure, or "" when it exited 0.
std::string exit_failure(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status) == 0 ? "" : "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  return "stopped with wait status " + std::to_string(status);
}

// The child's JSON object from its stdout file; a discarded value when it is not one.
nlohmann::json read_json(const std::string& path) {
  std::ifstream f(path);
  std::stringstream text;
  text << f.rdbuf();
  auto j = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  return j.is_object() ? j : nlohmann::json(nlohmann::json::value_t::discarded);
}

StageOutcome failed(const std::string& why, const std::string& log_path, double wall_s, double cpu_s) {
  return {false, {{"failed", why}, {"log", log_path}}, wall_s, cpu_s};
}

// User + system CPU time of a reaped child (s).
double cpu_of(const rusage& ru) {
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(ru.ru_utime) + s(ru.ru_stime);
}

// The outcome of a child that ended with `status` after `cpu_s` of CPU: its JSON, or why it failed.
StageOutcome outcome_of(const Running& r, int status, double cpu_s) {
  const double wall = std::chrono::duration<double>(Clock::now() - r.t0).count();
  if (const auto why = exit_failure(status); !why.empty()) return failed(why, r.log_path, wall, cpu_s);
  auto j = read_json(r.json_path);
  if (j.is_discarded()) return failed("exit status 0 but its output is not a JSON object", r.log_path, wall, cpu_s);
  return {true, std::move(j), wall, cpu_s};
}

void say_start(std::ostream& out, const ChildStage& st, const Running& r) {
  out << "[demo] start " << st.key << ": " << st.description << " ... (log " << r.log_path << ")" << std::endl;
}

void say_end(std::ostream& out, const ChildStage& st, const StageOutcome& o) {
  char wall[32], cpu[32];
  std::snprintf(wall, sizeof wall, "%.1f", o.wall_s);
  std::snprintf(cpu, sizeof cpu, "%.1f", o.cpu_s);
  if (o.ok)
    out << "[demo] " << st.key << " done in " << wall << " s (body " << o.json.value("body", std::string("?"))
        << ", robot time " << o.json.value("robot_time_s", 0.0) << " s, CPU " << cpu << " s)" << std::endl;
  else
    out << "[demo] " << st.key << " FAILED after " << wall << " s: " << o.json["failed"].get<std::string>()
        << " (log " << o.json["log"].get<std::string>() << ")" << std::endl;
}

// The metrics a row shows, "name=value ..." for those present.
std::string metrics_of(const nlohmann::json& st) {
  std::string metrics;
  for (const char* k : {"precision", "recall", "elbow_r2", "thumb_r2", "hit_rate", "false_rate", "correct_rate",
                        "wrong_rate", "raise_rad", "triggered", "reach_success", "reach_time_s"})
    if (st.contains(k) && st[k].is_number()) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s%s=%.3g", metrics.empty() ? "" : " ", k, st[k].get<double>());
      metrics += buf;
    }
  return metrics;
}

// A key left-aligned in `width` columns.
std::string padded(const std::string& key, std::size_t width) {
  return key + std::string(width > key.size() ? width - key.size() : 0, ' ');
}

void print_row(const std::string& key, std::size_t width, const nlohmann::json& st, std::ostream& out) {
  int pass = 0, total = 0;
  if (st.contains("criteria"))
    for (const auto& c : st["criteria"]) {
      ++total;
      pass += c.is_boolean() && c.get<bool>() ? 1 : 0;
    }
  const double rewards = st.contains("rewards") && st["rewards"].is_number() ? st["rewards"].get<double>() : 0;
  const double robot_s = st.contains("robot_time_s") && st["robot_time_s"].is_number() ? st["robot_time_s"].get<double>() : 0;
  const std::string body = st.contains("body") && st["body"].is_string() ? st["body"].get<std::string>() : "?";
  char line[96];
  std::snprintf(line, sizeof line, " %-10s %3d/%-6d %8.0f %10.0f  ", body.c_str(), pass, total, rewards, robot_s);
  out << "  " << padded(key, width) << line << metrics_of(st) << "\n";
  const std::string indent = "  " + std::string(width, ' ') + " ";
  if (st.contains("report") && st["report"].is_string()) out << indent << "report: " << st["report"].get<std::string>() << "\n";
  if (st.contains("db") && st["db"].is_object())
    out << indent << "checkpoint: " << st["db"].value("dir", std::string("?")) << " id " << st["db"]["checkpoint_id"].dump()
        << "\n";
}

}  // namespace

std::string stage_file_stem(const std::string& key) {
  std::string stem;
  for (const char c : key) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      stem += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!stem.empty() && stem.back() != '-')
      stem += '-';
  }
  while (!stem.empty() && stem.back() == '-') stem.pop_back();
  return stem;
}

std::vector<StageOutcome> run_child_stages(const std::string& binary, const std::vector<ChildStage>& stages,
                                           int lanes, const std::string& dir, std::ostream& progress) {
  COG_CHECK(lanes >= 1, "run_child_stages: lanes must be >= 1, got " << lanes);
  std::filesystem::create_directories(dir);
  std::vector<double> cost;
  for (const auto& st : stages) cost.push_back(st.expected_s);
  const auto order = start_order(cost);
  std::deque<std::size_t> waiting(order.begin(), order.end());
  std::vector<StageOutcome> outcomes(stages.size());
  std::map<pid_t, Running> running;
  while (!waiting.empty() || !running.empty()) {
    while (static_cast<int>(running.size()) < lanes && !waiting.empty()) {
      const auto i = waiting.front();
      waiting.pop_front();
      const auto stem = (std::filesystem::path(dir) / stage_file_stem(stages[i].key)).string();
      Running r{i, stem + ".json", stem + ".log", Clock::now()};
      say_start(progress, stages[i], r);
      const pid_t pid = spawn_child(binary, stages[i].args, r.json_path, r.log_path);
      if (pid > 0) {
        running.emplace(pid, r);
        continue;
      }
      outcomes[i] = failed(std::string("could not start ") + binary + ": " + std::strerror(-pid), r.log_path, 0, 0);
      say_end(progress, stages[i], outcomes[i]);
    }
    if (running.empty()) continue;
    int status = 0;
    rusage ru{};
    const pid_t pid = wait4(-1, &status, 0, &ru);
    if (pid < 0 && errno == EINTR) continue;
    COG_CHECK(pid > 0, "run_child_stages: wait4 failed: " << std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const auto i = it->second.index;
    outcomes[i] = outcome_of(it->second, status, cpu_of(ru));
    running.erase(it);
    say_end(progress, stages[i], outcomes[i]);
  }
  return outcomes;
}

void print_summary(const std::vector<ChildStage>& stages, const std::vector<StageOutcome>& outcomes, std::ostream& out) {
  COG_CHECK(stages.size() == outcomes.size(), "print_summary: " << stages.size() << " stages, " << outcomes.size() << " outcomes");
  std::size_t width = 20;
  for (const auto& st : stages) width = std::max(width, st.key.size());
  out << "\nchapter-7 curriculum summary\n";
  char head[96];
  std::snprintf(head, sizeof head, " %-10s %-10s %8s %10s  %s\n", "body", "criteria", "rewards", "robot_s", "metrics");
  out << "  " << padded("stage", width) << head;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const auto& j = outcomes[i].json;
    if (outcomes[i].ok) {
      print_row(stages[i].key, width, j, out);
      continue;
    }
    out << "  " << padded(stages[i].key, width) << " FAILED: " << j.value("failed", std::string("?")) << "; log " << j.value("log", std::string("?"))
        << "\n";
  }
}

bool criteria_met(const nlohmann::json& stage) {
  if (!stage.is_object() || !stage.contains("criteria")) return true;
  for (const auto& c : stage["criteria"])
    if (!c.is_boolean() || !c.get<bool>()) return false;
  return true;
}

int run_demo(const std::string& binary, const std::vector<ChildStage>& stages, int lanes, const std::string& dir,
             bool json, std::ostream& out) {
  const auto outcomes = run_child_stages(binary, stages, lanes, dir, out);
  if (json) {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t i = 0; i < stages.size(); ++i) j[stages[i].key] = outcomes[i].json;
    out << j.dump(2) << "\n";
  }
  print_summary(stages, outcomes, out);
  const bool all_ok = std::all_of(outcomes.begin(), outcomes.end(), [](const StageOutcome& o) { return o.ok; });
  std::string missed;
  for (std::size_t i = 0; i < stages.size(); ++i)
    if (outcomes[i].ok && !criteria_met(outcomes[i].json)) missed += (missed.empty() ? "" : ", ") + stages[i].key;
  if (!missed.empty()) out << "[demo] missed a criterion: " << missed << "\n";
  return all_ok && missed.empty() ? 0 : 1;
}

}  // namespace cog::apps
