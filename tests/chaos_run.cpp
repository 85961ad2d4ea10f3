#include "tests/chaos_run.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <fstream>
#include <functional>
#include <map>
#include <memory>

#include "common/rng.hpp"
#include "tests/process.hpp"

namespace cog::testing {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kNodes = 3;

std::string node_name(int i) { return "n" + std::to_string(i + 1); }
// Ports below the ephemeral range, apart from the other process tests' (from the pid).
int node_port(int i) { return 9000 + (getpid() % 250) * 4 + i; }
std::string addr(int i) { return "127.0.0.1:" + std::to_string(node_port(i)); }
int node_index(const std::string& name) { return std::stoi(name.substr(1)) - 1; }

// One link's receiver record, read as it grows.
struct Tail {
  std::string path;
  std::ifstream::pos_type offset = 0;
  std::string partial;
  std::vector<Arrival> arrivals;
};

class Chaos {
 public:
  explicit Chaos(const ChaosOptions& o) : o_(o), rng_(o.seed), dir_(scratch_dir(o.name)) {
    for (int a = 0; a < kNodes; ++a) add_link(a, (a + 1) % kNodes);
    for (int a = 0; a < kNodes; ++a) add_link(a, a);
    write_rack();
    write_network();
    inotify_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    inotify_add_watch(inotify_, dir_.c_str(), IN_MODIFY | IN_CREATE);
  }
  ~Chaos() {
    if (inotify_ >= 0) close(inotify_);
  }

  ChaosResult run() {
    t0_ = Clock::now();
    for (int i = 0; i < kNodes; ++i) start_node(i, false);
    const auto boot = run_cog({"boot", "--rack", rack_, "--network", network_});
    if (boot.exit_code != 0) return fail("cog boot: " + boot.err);
    if (!settle()) problem("the streams did not start");
    double last_node_kill = seconds();
    while (seconds() < o_.seconds && !broken_) {
      const bool node_ok = seconds() - last_node_kill >= o_.node_gap_s;
      if (node_ok && rng_.uniform() < o_.node_share) {
        kill_node(static_cast<int>(rng_.below(kNodes)));
        last_node_kill = seconds();
      } else {
        kill_module(rng_.uniform() < 0.6 ? Fault::Kind::body : Fault::Kind::shell);
      }
      if (!settle()) problem("a link stalled after the " + kind_name(res_.faults.back().kind) + " fault on " +
                             res_.faults.back().target + " at " + std::to_string(res_.faults.back().from_s) + " s");
    }
    finish();
    return std::move(res_);
  }

 private:
  void add_link(int a, int b) {
    LinkSpec l;
    l.name = node_name(a) + "-" + node_name(b);
    l.src = node_name(a) + "/seq/" + l.name;
    l.dst = node_name(b) + "/chk/" + l.name;
    l.src_node = node_name(a);
    l.dst_node = node_name(b);
    l.rate_hz = o_.rate_hz;
    res_.links.push_back(l);
    Tail t;
    t.path = dir_ + "/" + l.name + ".txt";
    tails_.push_back(std::move(t));
  }
  void write_rack() {
    rack_ = dir_ + "/rack.textproto";
    std::ofstream f(rack_);
    f << "name: \"chaos\"\n";
    for (int i = 0; i < kNodes; ++i)
      f << "nodes { name: \"" << node_name(i) << "\" host: \"127.0.0.1\" port: " << node_port(i) << " }\n";
    for (int i = 0; i < kNodes; ++i) f << "placements { prefix: \"" << node_name(i) << "/\" node: \"" << node_name(i) << "\" }\n";
  }
  void write_network() {
    network_ = dir_ + "/network.textproto";
    std::ofstream f(network_);
    for (std::size_t k = 0; k < res_.links.size(); ++k) {
      const auto& l = res_.links[k];
      f << "modules { kind: \"sequence\" name: \"" << l.src << "\" params { key: \"rate\" value: \"" << o_.rate_hz << "\" } }\n"
        << "modules { kind: \"sequence_check\" name: \"" << l.dst << "\" params { key: \"file\" value: \"" << tails_[k].path
        << "\" } }\n"
        << "connections { src_module: \"" << l.src << "\" src_port: \"STATE.out\" dst_module: \"" << l.dst
        << "\" dst_port: \"STATE.in\" }\n";
    }
  }

  double seconds() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  void problem(const std::string& p) { res_.problems.push_back(p); }
  ChaosResult fail(const std::string& p) {
    problem(p);
    return std::move(res_);
  }

  // A node's process (its first line goes into its log: the restore's and the peers'
  // lines race with "listening on").
  void start_node(int i, bool restore) {
    std::vector<std::string> a{"node", "--insecure", "--rack", rack_, "--name", node_name(i), "--db",
                               dir_ + "/db-" + node_name(i), "--checkpoint-every", std::to_string(o_.checkpoint_every_min)};
    if (restore) a.push_back("--restore");
    nodes_[i] = std::make_unique<Daemon>(a, "");
    logs_[i] += nodes_[i]->ready_line() + "\n";
  }

  // Reads what grew: the receivers' files and the nodes' output; waits up to `ms` for news.
  void pump(int ms) {
    std::vector<pollfd> fds{{inotify_, POLLIN, 0}};
    for (auto& n : nodes_)
      if (n) fds.push_back({n->out_fd(), POLLIN, 0});
    if (poll(fds.data(), fds.size(), ms) > 0 && (fds[0].revents & POLLIN)) {
      char buf[4096];
      while (read(inotify_, buf, sizeof buf) > 0) {
      }
    }
    const double now = seconds();
    for (auto& t : tails_) read_tail(t, now);
    for (int i = 0; i < kNodes; ++i)
      if (nodes_[i]) logs_[i] += nodes_[i]->drain();
  }
  static void read_tail(Tail& t, double now) {
    std::ifstream f(t.path, std::ios::binary);
    if (!f) return;
    f.seekg(t.offset);
    std::string chunk((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    t.offset += static_cast<std::streamoff>(chunk.size());
    t.partial += chunk;
    std::size_t start = 0;
    for (std::size_t nl; (nl = t.partial.find('\n', start)) != std::string::npos; start = nl + 1)
      if (nl > start) t.arrivals.push_back({std::stoull(t.partial.substr(start, nl - start)), now});
    t.partial.erase(0, start);
  }
  // Pumps until `done` holds (true) or `timeout_s` passes (false).
  bool wait_until(const std::function<bool()>& done, double timeout_s) {
    const double until = seconds() + timeout_s;
    while (!done()) {
      if (seconds() > until) return false;
      pump(50);
    }
    return true;
  }
  bool logged(int i, const std::string& marker, std::size_t from) const { return logs_[i].find(marker, from) != std::string::npos; }

  // Every link advances by settle_s of its stream (false after 15 s without).
  bool settle() {
    std::vector<std::size_t> at;
    for (const auto& t : tails_) at.push_back(t.arrivals.size());
    const auto want = static_cast<std::size_t>(o_.rate_hz * o_.settle_s);
    return wait_until(
        [&] {
          for (std::size_t k = 0; k < tails_.size(); ++k)
            if (tails_[k].arrivals.size() < at[k] + want) return false;
          return true;
        },
        15);
  }

  // `sok kill` (a body) or `sok kill --shell` of a random sender or receiver.
  void kill_module(Fault::Kind kind) {
    const auto& l = res_.links[rng_.below(res_.links.size())];
    const bool src = rng_.uniform() < 0.5;
    const auto& name = src ? l.src : l.dst;
    const int node = node_index(src ? l.src_node : l.dst_node);
    Fault f{kind, name, seconds(), 0};
    std::vector<std::string> cmd{"sok", "kill", name, "--node", addr(node)};
    if (kind == Fault::Kind::shell) cmd.push_back("--shell");
    const auto r = run_cog(cmd);
    f.to_s = seconds();
    if (r.exit_code != 0) problem("sok kill " + name + (kind == Fault::Kind::shell ? " --shell" : "") + ": " + r.err);
    res_.faults.push_back(f);
  }

  // SIGKILL of node i; its peers' detection; its return with --restore.
  void kill_node(int i) {
    NodeLoss loss;
    loss.node = node_name(i);
    std::array<std::size_t, kNodes> from{};
    for (int j = 0; j < kNodes; ++j) from[j] = logs_[j].size();
    Fault f{Fault::Kind::node, loss.node, seconds(), 0};
    nodes_[i]->stop(SIGKILL);
    nodes_[i].reset();
    logs_[i].clear();
    for (int j = 0; j < kNodes; ++j) {
      if (j == i) continue;
      loss.peers.push_back(node_name(j));
      const bool seen = wait_until([&] { return logged(j, "peer " + loss.node + " lost", from[j]); }, 60);
      loss.detect_s.push_back(seen ? seconds() - f.from_s : -1);
      if (!seen) problem(node_name(j) + " never reported " + loss.node + " lost");
    }
    wait_until([] { return false; }, o_.node_down_s);  // the streams run on meanwhile
    const double restart = seconds();
    try {
      start_node(i, true);
    } catch (const std::exception& e) {  // say so and end the faults: the rack is short of a node
      problem(loss.node + " did not start again: " + e.what());
      res_.faults.push_back(f);
      res_.losses.push_back(loss);
      broken_ = true;
      return;
    }
    const bool back = wait_until(
        [&] {
          if (!logged(i, "restored checkpoint", 0)) return false;
          for (int j = 0; j < kNodes; ++j)
            if (j != i && (!logged(i, "peer " + node_name(j) + " connected", 0) ||
                           !logged(j, "peer " + loss.node + " connected", from[j])))
              return false;
          return true;
        },
        60);
    if (!back) problem(loss.node + " did not come back with its checkpoint and its peers: " + logs_[i]);
    f.to_s = seconds();
    loss.restore_s = f.to_s - restart;
    loss.down_s = f.to_s - f.from_s;
    res_.faults.push_back(f);
    res_.losses.push_back(loss);
  }

  // Stops the senders, lets the links drain, reads each sender's last number and each
  // receiver's own tally, and accounts.
  void finish() {
    for (const auto& l : res_.links) {
      const auto r = run_cog({"sok", "suspend", l.src, "--node", addr(node_index(l.src_node))});
      if (r.exit_code != 0) problem("sok suspend " + l.src + ": " + r.err);
    }
    for (std::size_t quiet = 0; quiet < 20;) {  // 1 s without a new arrival
      std::size_t before = 0, after = 0;
      for (const auto& t : tails_) before += t.arrivals.size();
      pump(50);
      for (const auto& t : tails_) after += t.arrivals.size();
      quiet = after == before ? quiet + 1 : 0;
    }
    std::map<std::string, std::string> status;
    for (int i = 0; i < kNodes; ++i) {
      const auto r = run_cog({"sok", "ls", "--json", "--node", addr(i)});
      if (r.exit_code != 0) {
        problem("sok ls " + node_name(i) + ": " + r.err);
        continue;
      }
      for (const auto& m : nlohmann::json::parse(r.out))
        if (m["node"] == node_name(i)) status[m["name"]] = m["status"];
    }
    res_.wall_s = seconds();
    for (std::size_t k = 0; k < res_.links.size(); ++k) {
      const auto& l = res_.links[k];
      const auto s = status[l.src];
      const std::uint64_t next = s.rfind("next=", 0) == 0 ? std::stoull(s.substr(5)) : 0;
      if (next == 0) problem(l.src + " reports no next number: '" + s + "'");
      res_.ledgers.push_back(account(l, tails_[k].arrivals, next, res_.faults));
      res_.check_status.push_back(status[l.dst]);
    }
    res_.options = o_;
  }

  ChaosOptions o_;
  Rng rng_;
  std::string dir_, rack_, network_;
  int inotify_ = -1;
  Clock::time_point t0_;
  std::array<std::unique_ptr<Daemon>, kNodes> nodes_;
  std::array<std::string, kNodes> logs_;
  std::vector<Tail> tails_;
  ChaosResult res_;
  bool broken_ = false;  // a node could not be started again
};

}  // namespace

ChaosResult run_chaos(const ChaosOptions& options) { return Chaos(options).run(); }

nlohmann::json ChaosResult::to_json() const {
  nlohmann::json j;
  j["options"] = {{"seconds", options.seconds},           {"seed", options.seed},
                  {"rate_hz", options.rate_hz},           {"checkpoint_every_min", options.checkpoint_every_min},
                  {"node_gap_s", options.node_gap_s},     {"settle_s", options.settle_s},
                  {"node_share", options.node_share},     {"node_down_s", options.node_down_s}};
  j["wall_s"] = wall_s;
  j["links"] = nlohmann::json::array();
  for (std::size_t k = 0; k < links.size() && k < ledgers.size(); ++k) {
    const auto& l = ledgers[k];
    nlohmann::json w = nlohmann::json::array();
    for (const auto& x : l.windows)
      w.push_back({{"first", x.first}, {"count", x.count}, {"seconds", x.seconds}, {"after_s", x.after_s},
                   {"before_s", x.before_s}, {"cause", x.cause}});
    j["links"].push_back({{"link", links[k].name},         {"src", links[k].src},
                          {"dst", links[k].dst},           {"sent", l.sent},
                          {"delivered", l.delivered},      {"lost", l.lost},
                          {"lost_between_live", l.lost_between_live()},
                          {"duplicated", l.duplicated},    {"replayed", l.replayed},
                          {"reordered", l.reordered},      {"loss_windows", w},
                          {"check_status", check_status[k]}});
  }
  j["faults"] = nlohmann::json::array();
  for (const auto& f : faults)
    j["faults"].push_back({{"kind", kind_name(f.kind)}, {"target", f.target}, {"from_s", f.from_s}, {"to_s", f.to_s}});
  j["node_losses"] = nlohmann::json::array();
  for (const auto& n : losses) {
    nlohmann::json d;
    for (std::size_t p = 0; p < n.peers.size(); ++p) d[n.peers[p]] = n.detect_s[p];
    j["node_losses"].push_back({{"node", n.node}, {"detect_s", d}, {"restore_s", n.restore_s}, {"down_s", n.down_s}});
  }
  j["problems"] = problems;
  return j;
}

}  // namespace cog::testing
