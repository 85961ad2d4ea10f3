#pragma once
// Helpers for tests that run real `cog` processes on loopback.
#include <string>
#include <vector>

namespace cog::testing {

/// Path of the built `cog` binary (from COG_BINARY_DIR, set by ctest).
std::string cog_binary();
/// A fresh, empty folder for one test's files: $COG_BINARY_DIR/scratch/NAME_PID (else under
/// the system's temporary folder).
std::string scratch_dir(const std::string& name);
/// A path in the source tree: $COG_SOURCE_DIR/REL (else ./REL).
std::string source_path(const std::string& rel);

/// Result of running a command to completion.
struct Run {
  int exit_code = -1;
  std::string out;
  std::string err;
};
/// Runs `cog ARGS...` and waits for it.
Run run_cog(const std::vector<std::string>& args);
/// Runs several `cog` commands at once and waits for all; results in the order given.
std::vector<Run> run_cogs(const std::vector<std::vector<std::string>>& commands);

/// A background `cog node` (or other long-running cog command). The constructor waits
/// until the process prints a line containing `ready_marker`; the destructor kills it.
class Daemon {
 public:
  Daemon(const std::vector<std::string>& args, const std::string& ready_marker);
  ~Daemon();
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;
  /// The line that contained the marker.
  const std::string& ready_line() const { return ready_line_; }
  /// The port from a "listening on HOST:PORT" ready line.
  int port() const;
  int pid() const { return pid_; }
  /// The read end of the daemon's stdout (to poll on with other files).
  int out_fd() const { return out_fd_; }
  /// Reads the daemon's output until a line containing `marker`; returns that line
  /// (throws if the daemon exits first, or after timeout_s seconds with what it printed).
  std::string wait_for(const std::string& marker, int timeout_s = 60);
  /// The same for several markers printed in any order (a node's "restored checkpoint" and
  /// "peer … connected" race); returns the matching lines in the order of `markers`.
  std::vector<std::string> wait_for_all(const std::vector<std::string>& markers, int timeout_s = 60);
  /// What the daemon printed since the last read, without waiting for more.
  std::string drain();
  /// Sends a signal and waits for exit; returns the exit status (waitpid form).
  int stop(int sig);
  /// Waits for the daemon to exit by itself (reading its output meanwhile), at most
  /// timeout_s seconds; returns the exit status (waitpid form), or -1 after SIGKILLing a
  /// daemon that did not exit in time.
  int wait_exit(int timeout_s);

 private:
  int pid_ = -1;
  int out_fd_ = -1;
  std::string ready_line_;
};

}  // namespace cog::testing
