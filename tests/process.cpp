#include "tests/process.hpp"

#include <filesystem>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace cog::testing {
namespace {

std::vector<char*> argv_of(const std::string& bin, const std::vector<std::string>& args) {
  std::vector<char*> v;
  v.push_back(const_cast<char*>(bin.c_str()));
  for (auto& a : args) v.push_back(const_cast<char*>(a.c_str()));
  v.push_back(nullptr);
  return v;
}

std::string read_all(int fd) {
  std::string s;
  char buf[4096];
  ssize_t n;
  while ((n = read(fd, buf, sizeof buf)) > 0) s.append(buf, n);
  return s;
}

}  // namespace

std::string source_path(const std::string& rel) {
  const char* s = std::getenv("COG_SOURCE_DIR");
  return std::string(s ? s : ".") + "/" + rel;
}

std::string scratch_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const char* b = std::getenv("COG_BINARY_DIR");
  auto d = fs::path(b ? b : fs::temp_directory_path().string()) / "scratch" / (name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string cog_binary() {
  const char* dir = std::getenv("COG_BINARY_DIR");
  if (!dir) throw std::runtime_error("COG_BINARY_DIR is not set (run the test through ctest)");
  return std::string(dir) + "/bin/cog";
}

// Longest a `cog` command may run in a test (s).
constexpr int kRunTimeoutS = 90;

namespace {

// A started `cog` command whose output is still being read.
struct Child {
  pid_t pid = -1;
  pollfd fds[2];  // stdout, stderr (fd < 0 once closed)
  Run run;
};

Child start_cog(const std::string& bin, const std::vector<std::string>& args) {
  int out[2], err[2];
  if (pipe(out) || pipe(err)) throw std::runtime_error("pipe failed");
  auto v = argv_of(bin, args);  // before fork: the child only dup2s and execs
  Child c;
  c.pid = fork();
  if (c.pid == 0) {
    dup2(out[1], 1);
    dup2(err[1], 2);
    close(out[0]);
    close(err[0]);
    unsetenv("COG_CERTS");  // tests name their certificates explicitly
    execv(bin.c_str(), v.data());
    _exit(127);
  }
  close(out[1]);
  close(err[1]);
  c.fds[0] = {out[0], POLLIN, 0};
  c.fds[1] = {err[0], POLLIN, 0};
  return c;
}

}  // namespace

Run run_cog(const std::vector<std::string>& args) { return run_cogs({args})[0]; }

std::vector<Run> run_cogs(const std::vector<std::vector<std::string>>& commands) {
  const auto bin = cog_binary();
  std::vector<Child> kids;
  for (const auto& args : commands) kids.push_back(start_cog(bin, args));
  // Read every pipe without deadlocking on a full one.
  std::vector<pollfd> fds;
  int waited_ms = 0;
  char buf[4096];
  for (;;) {
    fds.clear();
    for (auto& k : kids)
      for (auto& f : k.fds)
        if (f.fd >= 0) fds.push_back(f);
    if (fds.empty()) break;
    const int ready = poll(fds.data(), fds.size(), 100);
    if (ready < 0) break;
    if (ready == 0) {  // a command that hangs fails the test with what it printed, not ctest's timeout
      if ((waited_ms += 100) < kRunTimeoutS * 1000) continue;
      for (auto& k : kids)
        if (k.fds[0].fd >= 0 || k.fds[1].fd >= 0) {
          kill(k.pid, SIGKILL);
          k.run.err += "\n(killed by the test: no exit within " + std::to_string(kRunTimeoutS) + " s)";
        }
      break;
    }
    std::size_t j = 0;
    for (auto& k : kids)
      for (int i = 0; i < 2; ++i) {
        if (k.fds[i].fd < 0) continue;
        const auto revents = fds[j++].revents;
        if (!(revents & (POLLIN | POLLHUP))) continue;
        const ssize_t n = read(k.fds[i].fd, buf, sizeof buf);
        if (n <= 0) {
          close(k.fds[i].fd);
          k.fds[i].fd = -1;
        } else {
          (i == 0 ? k.run.out : k.run.err).append(buf, n);
        }
      }
  }
  std::vector<Run> runs;
  for (auto& k : kids) {
    for (auto& f : k.fds)
      if (f.fd >= 0) close(f.fd);
    int status = 0;
    waitpid(k.pid, &status, 0);
    k.run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    runs.push_back(std::move(k.run));
  }
  return runs;
}

Daemon::Daemon(const std::vector<std::string>& args, const std::string& ready_marker) {
  const auto bin = cog_binary();
  int out[2];
  if (pipe(out)) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ == 0) {
    dup2(out[1], 1);
    close(out[0]);
    auto v = argv_of(bin, args);
    unsetenv("COG_CERTS");  // tests name their certificates explicitly
    execv(bin.c_str(), v.data());
    _exit(127);
  }
  close(out[1]);
  out_fd_ = out[0];
  std::string line;
  char c;
  while (read(out_fd_, &c, 1) == 1) {  // blocks until the daemon speaks: no sleeps
    if (c != '\n') {
      line += c;
      continue;
    }
    if (line.find(ready_marker) != std::string::npos) {
      ready_line_ = line;
      return;
    }
    line.clear();
  }
  throw std::runtime_error("daemon exited before printing '" + ready_marker + "'");
}

std::string Daemon::wait_for(const std::string& marker, int timeout_s) { return wait_for_all({marker}, timeout_s)[0]; }

std::vector<std::string> Daemon::wait_for_all(const std::vector<std::string>& markers, int timeout_s) {
  std::vector<std::string> found(markers.size());
  std::vector<bool> seen_marker(markers.size(), false);
  std::size_t missing = markers.size();
  std::string line, seen;
  char c;
  for (int waited_ms = 0;;) {
    pollfd p{out_fd_, POLLIN, 0};
    const int r = poll(&p, 1, 100);
    if (r == 0) {
      waited_ms += 100;
      if (waited_ms >= timeout_s * 1000) {
        std::string want;
        for (std::size_t i = 0; i < markers.size(); ++i)
          if (!seen_marker[i]) want += (want.empty() ? "'" : ", '") + markers[i] + "'";
        throw std::runtime_error("no " + want + " from the daemon within " + std::to_string(timeout_s) +
                                 " s; it printed: " + seen + line);
      }
      continue;
    }
    if (r < 0 || read(out_fd_, &c, 1) != 1) break;
    if (c != '\n') {
      line += c;
      continue;
    }
    for (std::size_t i = 0; i < markers.size(); ++i)
      if (!seen_marker[i] && line.find(markers[i]) != std::string::npos) {
        seen_marker[i] = true;
        found[i] = line;
        --missing;
        break;
      }
    if (missing == 0) return found;
    seen += line + " | ";
    line.clear();
  }
  throw std::runtime_error("daemon exited before printing '" + markers[0] + "'" + (markers.size() > 1 ? " ..." : ""));
}

std::string Daemon::drain() {
  std::string s;
  char buf[4096];
  for (pollfd p{out_fd_, POLLIN, 0}; poll(&p, 1, 0) > 0 && (p.revents & POLLIN);) {
    const ssize_t n = read(out_fd_, buf, sizeof buf);
    if (n <= 0) break;
    s.append(buf, n);
  }
  return s;
}

int Daemon::port() const {
  const auto pos = ready_line_.rfind(':');
  return pos == std::string::npos ? -1 : std::atoi(ready_line_.c_str() + pos + 1);
}

int Daemon::stop(int sig) {
  if (pid_ <= 0) return -1;
  kill(pid_, sig);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return status;
}

int Daemon::wait_exit(int timeout_s) {
  if (pid_ <= 0) return -1;
  bool open = true;
  for (int waited_ms = 0; waited_ms < timeout_s * 1000; waited_ms += 100) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return status;
    }
    pollfd p{open ? out_fd_ : -1, POLLIN, 0};  // -1: poll only waits
    if (poll(&p, 1, 100) > 0 && drain().empty()) open = false;  // read: a full pipe would stall its exit; "": closed
  }
  stop(SIGKILL);
  return -1;
}

Daemon::~Daemon() {
  if (pid_ > 0) stop(SIGKILL);
  if (out_fd_ >= 0) close(out_fd_);
}

}  // namespace cog::testing
