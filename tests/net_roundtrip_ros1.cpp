// BM_NetRos1: the ROS 1 baseline of the node-to-node round trip, in the same run as the
// other BM_Net* benchmarks. A private rosmaster on a free loopback port, an echo node and
// a ping node (bin/ros1_pingpong, roscpp, tcp_nodelay): the ping node times each round
// trip (one in flight) and hands the times to this process per iteration. Built only
// where CMake found roscpp; every process it starts is stopped at the end. All ROS
// addresses are 127.0.0.1 (roscpp's servers still listen on every interface).
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/net_rounds.hpp"

extern char** environ;

namespace cog::netbench {
namespace {

namespace fs = std::filesystem;

// A child process: stdin and stdout are pipes to us, stderr goes to a log file. On
// destruction: stdin closed, `stop_signal` sent, up to 5 s to exit, then SIGKILL. The
// child is SIGKILLed too if this process dies first.
class Proc {
 public:
  Proc(const std::string& exe, const std::vector<std::string>& args, const std::vector<std::string>& env,
       const fs::path& log, int stop_signal)
      : stop_signal_(stop_signal) {
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::vector<char*> envp;
    for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    const int err = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    int in[2], out[2];
    if (err < 0 || pipe2(in, O_CLOEXEC) || pipe2(out, O_CLOEXEC)) throw std::runtime_error("pipe");
    const pid_t parent = getpid();
    pid_ = fork();
    if (pid_ == 0) {  // only async-signal-safe calls until exec
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(127);
      signal(SIGINT, SIG_DFL);  // a background shell's "ignore" would be inherited
      signal(SIGTERM, SIG_DFL);
      dup2(in[0], 0);
      dup2(out[1], 1);
      dup2(err, 2);
      execve(exe.c_str(), argv.data(), envp.data());
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    close(err);
    to_ = in[1];
    from_ = fdopen(out[0], "r");
  }
  ~Proc() {
    close(to_);
    if (stop_signal_) kill(pid_, stop_signal_);
    bool gone = false;
    for (int i = 0; i < 500 && !gone; ++i) {
      gone = waitpid(pid_, nullptr, WNOHANG) == pid_;
      if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!gone) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    fclose(from_);
  }
  Proc(const Proc&) = delete;
  Proc& operator=(const Proc&) = delete;

  /// One line of the child's stdout ("" when it closed).
  std::string line() {
    std::string s;
    for (int c; (c = fgetc(from_)) != EOF && c != '\n';) s += static_cast<char>(c);
    return s;
  }
  bool send(const std::string& s) { return write(to_, s.data(), s.size()) == static_cast<ssize_t>(s.size()); }

 private:
  pid_t pid_ = -1;
  int to_ = -1;
  FILE* from_ = nullptr;
  int stop_signal_ = 0;
};

// A loopback TCP port that was free a moment ago.
int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  socklen_t len = sizeof a;
  const bool ok = !bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) &&
                  !getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  close(s);
  return ok ? ntohs(a.sin_port) : 0;
}

// The first `name` on $PATH that is executable, or "".
std::string on_path(const std::string& name) {
  std::stringstream path(std::getenv("PATH") ? std::getenv("PATH") : "");
  for (std::string dir; std::getline(path, dir, ':');)
    if (!dir.empty() && access((dir + "/" + name).c_str(), X_OK) == 0) return dir + "/" + name;
  return "";
}

// Our environment without ROS_* and with the private master's.
std::vector<std::string> ros_env(int master_port, const fs::path& home) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "ROS_", 4) != 0) env.emplace_back(*e);
  env.push_back("ROS_MASTER_URI=http://127.0.0.1:" + std::to_string(master_port));
  env.push_back("ROS_HOSTNAME=127.0.0.1");
  env.push_back("ROS_HOME=" + home.string());
  env.push_back("ROS_LOG_DIR=" + (home / "log").string());
  return env;
}

}  // namespace

void BM_NetRos1(benchmark::State& state) {
  const char* bin = std::getenv("COG_BINARY_DIR");
  const std::string helper = std::string(bin ? bin : ".") + "/bin/ros1_pingpong";
  const std::string master = on_path("rosmaster");
  if (master.empty()) return state.SkipWithError("no rosmaster on PATH (scripts/deps-bench.sh installs it)");
  if (access(helper.c_str(), X_OK) != 0) return state.SkipWithError(("no " + helper).c_str());
  const fs::path home = scratch() / "ros1";
  fs::create_directories(home);
  const int port = free_port();
  const auto env = ros_env(port, home);
  // Declared in start order, so destroyed ping, echo, master.
  Proc core(master, {"--core", "-p", std::to_string(port)}, env, home / "rosmaster.log", SIGTERM);
  Proc echo(helper, {"echo"}, env, home / "echo.log", 0);
  Proc ping(helper, {"ping"}, env, home / "ping.log", 0);
  const auto echo_ready = echo.line(), ping_ready = ping.line();
  if (echo_ready != "ready" || ping_ready != "ready")
    return state.SkipWithError(("the ROS 1 nodes did not start ('" + echo_ready + "', '" + ping_ready +
                                "'); logs in " + home.string())
                                   .c_str());
  Rounds rounds;
  for (auto _ : state) {
    if (!ping.send(std::to_string(kRounds) + "\n")) return state.SkipWithError("ping node gone");
    std::stringstream gaps(ping.line());
    std::vector<double> us;
    for (double v; gaps >> v;) us.push_back(v);
    if (us.size() != static_cast<std::size_t>(kRounds - 1)) return state.SkipWithError("ping node: short reply");
    rounds.add(us);
  }
  report(state, &rounds);
}

}  // namespace cog::netbench
