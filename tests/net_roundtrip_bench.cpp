// Node-to-node round trip over loopback, two processes: this process pings, a child
// process (this binary with --far-end) echoes. In the same run: raw CAF 0.17 (two actor
// systems, the middleman, ping-pong between two plain actors) and cog (port → port on
// another rack node and back), each with CAF's defaults and with cog's low-latency
// tuning (actors/cluster.hpp NetOptions::low_latency), and with TLS; and, where roscpp
// is installed, ROS 1 (tests/net_roundtrip_ros1.cpp). Figures and the investigation:
// docs/cluster.md, "Round trip".
//
// $COG_NET_SET="key=value;key=value" adds CAF settings to both ends (for exploring).
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "actors/atoms.hpp"
#include "actors/cluster.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/payload_inspect.hpp"
#include "actors/runtime.hpp"
#include "messages/payloads.pb.h"
#include "tests/net_rounds.hpp"

namespace cog::netbench {

// This run's scratch directory (the far end inherits it through $COG_NET_SCRATCH).
std::filesystem::path scratch() {
  namespace fs = std::filesystem;
  static const fs::path d = [] {
    if (const char* s = std::getenv("COG_NET_SCRATCH")) return fs::path(s);
    const char* b = std::getenv("COG_BINARY_DIR");
    fs::path p = fs::path(b ? b : fs::temp_directory_path().string()) / "scratch" / ("net_bench_" + std::to_string(getpid()));
    fs::create_directories(p);
    setenv("COG_NET_SCRATCH", p.c_str(), 1);
    return p;
  }();
  return d;
}

}  // namespace cog::netbench

namespace cog::actors {
namespace {

namespace fs = std::filesystem;
using netbench::kRounds;
using netbench::report;
using netbench::Rounds;
using netbench::scratch;

Payload sample_payload() {
  msg::Vector v;
  for (int i = 0; i < 6; ++i) v.add_v(i);
  return make_payload(std::move(v));
}

// Sends one message per input until the round count is reached.
class PingBody : public Body {
 public:
  void start(BodyContext& ctx) override { rounds_ = ctx.services().get<Rounds>("bench.rounds"); }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (rounds_->hit()) ctx.emit(ctx.port("STATE.out"), ctx.take(port));
  }
  std::shared_ptr<Rounds> rounds_;
};
class EchoBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override { ctx.emit(ctx.port("STATE.out"), ctx.take(port)); }
};

// Counts its loop ticks (the surviving node's loop rate).
class TickBody : public Body {
 public:
  void start(BodyContext& ctx) override { ticks_ = ctx.services().get<std::atomic<long>>("bench.ticks"); }
  void on_tick(BodyContext&) override { ticks_->fetch_add(1, std::memory_order_relaxed); }
  std::shared_ptr<std::atomic<long>> ticks_;
};

KindRegistry net_kinds() {
  KindRegistry r;
  r.add({"net/ticker", "",
         [](const msg::ModuleSpec& s) {
           ModuleDecl d;
           d.rate_hz = param_double(s, "rate", 1000);
           return d;
         },
         [](const msg::ModuleSpec&) { return std::make_unique<TickBody>(); }});
  auto decl = [](const msg::ModuleSpec&) {
    ModuleDecl d;
    d.ports = {inport("STATE.in", vector_type(0)), outport("STATE.out", vector_type(6))};
    return d;
  };
  r.add({"net/ping", "", decl, [](const msg::ModuleSpec&) { return std::make_unique<PingBody>(); }});
  r.add({"net/echo", "", decl, [](const msg::ModuleSpec&) { return std::make_unique<EchoBody>(); }});
  return r;
}

// ------------------------------------------------------------ set-up ----

struct Case {
  bool tcp = false;    // the floor: a blocking TCP echo of 64 bytes, no CAF
  bool cog = false;    // cog ports (else raw CAF actors)
  bool tuned = false;  // NetOptions::low_latency
  bool tls = false;
};

// The rack of a case: node a (this process) and b (the child), ports apart per case.
std::string rack_file(int base) {
  const auto f = (scratch() / ("rack_" + std::to_string(base) + ".textproto")).string();
  std::ofstream(f) << "name: \"bench\"\nnodes { name: \"a\" host: \"127.0.0.1\" port: " << base
                   << " }\nnodes { name: \"b\" host: \"127.0.0.1\" port: " << base + 1
                   << " }\nplacements { prefix: \"ping\" node: \"a\" }\nplacements { prefix: \"echo\" node: \"b\" }\n";
  return f;
}

// Certificates for nodes a and b, made once by `cog cluster init`.
std::string certs_dir() {
  static const std::string dir = [] {
    const auto d = (scratch() / "certs").string();
    if (fs::exists(fs::path(d) / "ca.pem")) return d;  // the far end: made by the parent
    const char* b = std::getenv("COG_BINARY_DIR");
    if (!b) throw std::runtime_error("COG_BINARY_DIR is not set (run through scripts/bench.sh)");
    const auto cmd = std::string(b) + "/bin/cog cluster init " + d + " --rack " + rack_file(1) + " >/dev/null";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("cog cluster init failed");
    return d;
  }();
  return dir;
}

// $COG_NET_SET "key=value;key=value" as CAF settings.
std::map<std::string, std::string> env_settings() {
  std::map<std::string, std::string> m;
  const char* env = std::getenv("COG_NET_SET");
  std::string s = env ? env : "";
  while (!s.empty()) {
    const auto semi = s.find(';');
    const auto kv = s.substr(0, semi);
    s = semi == std::string::npos ? "" : s.substr(semi + 1);
    const auto eq = kv.find('=');
    if (eq != std::string::npos) m[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  return m;
}

NetOptions net_of(const Case& c, const std::string& who) {
  NetOptions n;
  n.low_latency = c.tuned;
  n.caf_settings = env_settings();
  if (c.tls) n.tls = load_tls(certs_dir(), who);
  return n;
}

RuntimeOptions runtime_opts(const Case& c, const std::string& name, const std::string& rack) {
  RuntimeOptions o;
  o.node_name = name;
  o.network = true;
  o.net = net_of(c, name);
  o.threads = 2;
  o.node.own_locator = true;
  o.node.rack = std::make_shared<const msg::Rack>(load_rack(rack));
  return o;
}

caf::behavior raw_echo(caf::event_based_actor*) {
  return {[](data_atom, std::uint32_t, std::uint64_t, const Payload& p) {
    return caf::make_message(data_atom::value, std::uint32_t{0}, std::uint64_t{0}, p);
  }};
}

bool read_full(int fd, char* buf, std::size_t n) {
  for (std::size_t got = 0; got < n;) {
    const ssize_t k = read(fd, buf + got, n - got);
    if (k <= 0) return false;
    got += static_cast<std::size_t>(k);
  }
  return true;
}

// The far end: prints "ready PORT" and serves until its parent closes stdin.
int far_end(const Case& c, int base) {
  std::unique_ptr<caf::actor_system_config> cfg;
  std::unique_ptr<caf::actor_system> sys;
  std::unique_ptr<Runtime> rt;
  static const auto kinds = net_kinds();
  int port = 0;
  if (c.tcp) {
    const int ls = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    socklen_t len = sizeof a;
    if (bind(ls, reinterpret_cast<sockaddr*>(&a), sizeof a) || listen(ls, 1) ||
        getsockname(ls, reinterpret_cast<sockaddr*>(&a), &len))
      return 2;
    std::cout << "ready " << ntohs(a.sin_port) << std::endl;
    const int fd = accept(ls, nullptr, nullptr);
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    char buf[64];
    while (read_full(fd, buf, sizeof buf) && write(fd, buf, sizeof buf) == sizeof buf) {
    }
    std::_Exit(0);
  }
  if (c.cog) {
    rt = std::make_unique<Runtime>(runtime_opts(c, "b", rack_file(base)), kinds);
    auto p = publish_node(rt->system(), rt->node(), "127.0.0.1", static_cast<std::uint16_t>(base + 1));
    if (!p) return 2;
    port = *p;
    if (!rt->spawn("net/echo", "echo").ok()) return 3;
  } else {
    cfg = std::make_unique<caf::actor_system_config>();
    add_cog_types(*cfg);
    cfg->set("scheduler.max-threads", 2);
    configure_network(*cfg, net_of(c, "b"));
    cfg->set("logger.verbosity", caf::atom("quiet"));
    sys = std::make_unique<caf::actor_system>(*cfg);
    auto p = publish_node(*sys, sys->spawn(raw_echo), "127.0.0.1", 0);
    if (!p) return 2;
    port = *p;
  }
  std::cout << "ready " << port << std::endl;
  freopen("/dev/null", "w", stdout);  // the parent reads only the ready line
  char ch;
  while (read(0, &ch, 1) > 0) {
  }
  std::fflush(nullptr);
  std::_Exit(0);
}

// A far-end child process; killed (stdin closed, then SIGKILL) on destruction.
struct Child {
  pid_t pid = -1;
  int to_child = -1;
  int port = 0;
  Child(const Case& c, int base) {
    scratch();  // made (and exported) before the fork
    if (c.tls) certs_dir();
    int in[2], out[2];
    if (pipe(in) || pipe(out)) throw std::runtime_error("pipe");
    pid = fork();
    if (pid == 0) {
      dup2(in[0], 0);
      dup2(out[1], 1);
      close(in[1]);
      close(out[0]);
      const auto self = fs::read_symlink("/proc/self/exe").string();
      const std::string spec = std::string(c.tcp ? "tcp" : c.cog ? "cog" : "caf") + (c.tuned ? ",tuned" : "") + (c.tls ? ",tls" : "");
      const auto b = std::to_string(base);
      execl(self.c_str(), self.c_str(), "--far-end", spec.c_str(), b.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    to_child = in[1];
    std::string line;
    char ch;
    while (read(out[0], &ch, 1) == 1 && ch != '\n') line += ch;
    close(out[0]);
    if (line.rfind("ready ", 0) != 0) throw std::runtime_error("far end did not start: '" + line + "'");
    port = std::atoi(line.c_str() + 6);
  }
  /// SIGKILLs the far end now (a node that dies without a goodbye).
  void kill_now() {
    if (pid <= 0) return;
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    pid = -1;
  }
  ~Child() {
    close(to_child);
    kill_now();
  }
};

int next_base() {
  static int base = 24000 + (getpid() % 400) * 20;  // below the ephemeral range (32768+)
  return base += 2;
}

// ------------------------------------------------------------- benches ----

void tcp_floor(benchmark::State& state) {
  Case c;
  c.tcp = true;
  Child far(c, 0);
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(far.port));
  inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a)) return state.SkipWithError("connect");
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  char buf[64] = {};
  Rounds rounds;
  for (auto _ : state) {
    rounds.arm(kRounds);
    for (int i = 0; i < kRounds; ++i) {
      rounds.hit();
      if (write(fd, buf, sizeof buf) != sizeof buf || !read_full(fd, buf, sizeof buf))
        return state.SkipWithError("echo");
    }
  }
  close(fd);
  report(state, &rounds);
}

void raw_caf(benchmark::State& state, Case c) {
  Child far(c, next_base());
  caf::actor_system_config cfg;
  add_cog_types(cfg);
  cfg.set("scheduler.max-threads", 2);
  configure_network(cfg, net_of(c, "a"));
  cfg.set("logger.verbosity", caf::atom("quiet"));
  auto* sys = new caf::actor_system{cfg};  // leaked: CAF 0.17's teardown can stall after network use
  auto echo = reach_node(*sys, "127.0.0.1", static_cast<std::uint16_t>(far.port));
  if (!echo) {
    state.SkipWithError(("cannot reach the far end: " + sys->render(echo.error())).c_str());
    return;
  }
  auto rounds = std::make_shared<Rounds>();
  auto e = *echo;
  auto ping = sys->spawn([=](caf::event_based_actor* self) -> caf::behavior {
    return {[=](tick_atom) { self->send(e, data_atom::value, std::uint32_t{0}, std::uint64_t{0}, sample_payload()); },
            [=](data_atom, std::uint32_t, std::uint64_t, const Payload& p) {
              if (rounds->hit()) self->send(e, data_atom::value, std::uint32_t{0}, std::uint64_t{0}, p);
            }};
  });
  for (auto _ : state) {
    rounds->arm(kRounds);
    caf::anon_send(ping, tick_atom::value);
    rounds->wait();
  }
  report(state, rounds.get());
}


void cog_ports(benchmark::State& state, Case c) {
  const int base = next_base();
  Child far(c, base);
  static const auto kinds = net_kinds();
  auto opts = runtime_opts(c, "a", rack_file(base));
  auto& rt = *new Runtime(opts, kinds);  // leaked, as in actors/runtime_bench.cpp
  if (!publish_node(rt.system(), rt.node(), "127.0.0.1", static_cast<std::uint16_t>(base))) {
    state.SkipWithError("cannot publish node a");
    return;
  }
  auto rounds = std::make_shared<Rounds>();
  rt.services().put("bench.rounds", rounds);
  {
    caf::scoped_actor self{rt.system()};
    self->request(rt.node(), std::chrono::seconds(30), peer_atom::value, query_atom::value)
        .receive([](const std::string&) {}, [&](caf::error& e) { state.SkipWithError("node b never connected"); });
  }
  if (!rt.spawn("net/ping", "ping").ok()) return state.SkipWithError("spawn ping");
  for (const auto& [src, dst] : {std::pair{"ping:STATE.out", "echo:STATE.in"}, {"echo:STATE.out", "ping:STATE.in"}}) {
    const auto r = rt.connect(src, dst);
    if (!r.ok()) return state.SkipWithError(("connect: " + r.error()).c_str());
  }
  const auto ping = rt.shell_of("ping");
  for (auto _ : state) {
    rounds->arm(kRounds);
    caf::anon_send(ping, data_atom::value, std::uint32_t{0}, std::uint64_t{1}, sample_payload());
    rounds->wait();
  }
  report(state, rounds.get());
}

// The loop rate of node a's 1 kHz module while node b, which it exchanges port traffic
// with, runs and in the second after b is SIGKILLed (lost-node detection, routes to a
// dead peer), and in the second after that. One iteration: 1 s with b, 2 s after.
void BM_NetSurvivorLoopRate(benchmark::State& state) {
  Case c{false, true, true, false};
  const int base = next_base();
  Child far(c, base);
  static const auto kinds = net_kinds();
  auto& rt = *new Runtime(runtime_opts(c, "a", rack_file(base)), kinds);  // leaked, as in cog_ports
  if (!publish_node(rt.system(), rt.node(), "127.0.0.1", static_cast<std::uint16_t>(base)))
    return state.SkipWithError("cannot publish node a");
  auto rounds = std::make_shared<Rounds>();
  auto ticks = std::make_shared<std::atomic<long>>(0);
  rt.services().put("bench.rounds", rounds);
  rt.services().put("bench.ticks", ticks);
  {
    caf::scoped_actor self{rt.system()};
    bool up = false;
    self->request(rt.node(), std::chrono::seconds(30), peer_atom::value, query_atom::value)
        .receive([&](const std::string&) { up = true; }, [&](caf::error&) {});
    if (!up) return state.SkipWithError("node b never connected");
  }
  if (!rt.spawn("net/ping", "ping").ok() || !rt.spawn("net/ticker", "ticker").ok())
    return state.SkipWithError("spawn");
  for (const auto& [src, dst] : {std::pair{"ping:STATE.out", "echo:STATE.in"}, {"echo:STATE.out", "ping:STATE.in"}}) {
    const auto r = rt.connect(src, dst);
    if (!r.ok()) return state.SkipWithError(("connect: " + r.error()).c_str());
  }
  rounds->arm(1L << 40);  // ping-pong with b for as long as b lives
  caf::anon_send(rt.shell_of("ping"), data_atom::value, std::uint32_t{0}, std::uint64_t{1}, sample_payload());
  using clk = std::chrono::steady_clock;
  auto window = [&](std::chrono::milliseconds d) {  // ticks per second over d
    const long t0 = ticks->load();
    const auto w0 = clk::now();
    std::this_thread::sleep_for(d);
    return static_cast<double>(ticks->load() - t0) / std::chrono::duration<double>(clk::now() - w0).count();
  };
  double alive = 0, killed = 0, after = 0;
  long trips = 0;
  for (auto _ : state) {
    alive = window(std::chrono::milliseconds(1000));
    {
      std::lock_guard<std::mutex> g(rounds->m);
      trips = rounds->count;
    }
    far.kill_now();
    killed = window(std::chrono::milliseconds(1000));
    after = window(std::chrono::milliseconds(1000));
  }
  state.counters["loop_hz_peer_alive"] = alive;
  state.counters["loop_hz_peer_killed"] = killed;
  state.counters["loop_hz_next_second"] = after;
  state.counters["round_trips_before_kill"] = static_cast<double>(trips);
}

void BM_NetTcpFloor(benchmark::State& s) { tcp_floor(s); }
#ifdef COG_ROS1_BASELINE
void BM_NetRos1(benchmark::State& s) { netbench::BM_NetRos1(s); }
#endif
void BM_NetRawCafDefault(benchmark::State& s) { raw_caf(s, {false, false, false, false}); }
void BM_NetRawCafTuned(benchmark::State& s) { raw_caf(s, {false, false, true, false}); }
void BM_NetRawCafTunedTls(benchmark::State& s) { raw_caf(s, {false, false, true, true}); }
void BM_NetCogDefault(benchmark::State& s) { cog_ports(s, {false, true, false, false}); }
void BM_NetCogTuned(benchmark::State& s) { cog_ports(s, {false, true, true, false}); }
void BM_NetCogTunedTls(benchmark::State& s) { cog_ports(s, {false, true, true, true}); }
// Raw CAF and cog side by side per configuration: each case leaks its actor system
// (see raw_caf), so a case runs beside the idle leftovers of the cases before it.
BENCHMARK(BM_NetTcpFloor)->Unit(benchmark::kMillisecond)->UseRealTime();
#ifdef COG_ROS1_BASELINE  // roscpp found at configure time
BENCHMARK(BM_NetRos1)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif
BENCHMARK(BM_NetRawCafDefault)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NetCogDefault)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NetRawCafTuned)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NetCogTuned)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NetRawCafTunedTls)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NetCogTunedTls)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NetSurvivorLoopRate)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

Case parse_case(const std::string& spec) {
  Case c;
  c.tcp = spec.rfind("tcp", 0) == 0;
  c.cog = spec.rfind("cog", 0) == 0;
  c.tuned = spec.find("tuned") != std::string::npos;
  c.tls = spec.find("tls") != std::string::npos;
  return c;
}

}  // namespace
}  // namespace cog::actors

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--far-end")
    return cog::actors::far_end(cog::actors::parse_case(argv[2]), std::atoi(argv[3]));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(0);  // the leaked actor systems are not torn down
}
