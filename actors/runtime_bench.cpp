// Benchmarks of the module runtime against raw CAF in the same run (real threaded
// scheduler): port-to-port throughput and round-trip latency through shells and
// arbitrators, and spawn time and memory per idle module.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <unistd.h>

#include "actors/atoms.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/payload_inspect.hpp"
#include "actors/runtime.hpp"
#include "messages/payloads.pb.h"

namespace cog::actors {
namespace {

constexpr int kBurst = 20000;

/// Completion latch shared with bench bodies through the node's services.
struct Latch {
  std::mutex m;
  std::condition_variable cv;
  long count = 0;
  long target = 0;
  void hit() {
    std::lock_guard<std::mutex> g(m);
    if (++count >= target) cv.notify_all();
  }
  void arm(long n) {
    std::lock_guard<std::mutex> g(m);
    count = 0;
    target = n;
  }
  /// Waits for the target; false after 60 s without it (a lost message: the benchmark
  /// reports an error instead of hanging `make bench`).
  bool wait() {
    std::unique_lock<std::mutex> g(m);
    return cv.wait_for(g, std::chrono::seconds(60), [&] { return count >= target; });
  }
};

Payload sample_payload() {
  msg::Vector v;
  v.set_t(0);
  for (int i = 0; i < 6; ++i) v.add_v(i);
  return make_payload(std::move(v));
}

// Emits a burst of kBurst messages whenever its CTL.go inport hears anything.
class BurstBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override {
    const auto out = ctx.port("STATE.out");
    const Payload p = sample_payload();
    for (int i = 0; i < kBurst; ++i) ctx.emit(out, p);
  }
};
// Counts deliveries into the latch.
class SinkBody : public Body {
 public:
  void start(BodyContext& ctx) override { latch_ = ctx.services().get<Latch>("bench.latch"); }
  void on_input(BodyContext&, std::size_t) override { latch_->hit(); }
  std::shared_ptr<Latch> latch_;
};
// Echoes every input back on its outport (for round trips).
class EchoBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override { ctx.emit(ctx.port("STATE.out"), ctx.take(port)); }
};
// Sends one message per CTL.go, and one more each time its echo comes back, rounds times.
class PingBody : public Body {
 public:
  void start(BodyContext& ctx) override { latch_ = ctx.services().get<Latch>("bench.latch"); }
  void on_input(BodyContext& ctx, std::size_t port) override {
    latch_->hit();
    ctx.emit(ctx.port("STATE.out"), sample_payload());
  }
  std::shared_ptr<Latch> latch_;
};

// Hits the latch when it starts: a restart is done when the new body is up.
class StartBody : public Body {
 public:
  void start(BodyContext& ctx) override { ctx.services().get<Latch>("bench.latch")->hit(); }
};

KindRegistry bench_kinds() {
  KindRegistry r;
  register_generic_kinds(r);
  auto vec_in = [](const std::string& name, const std::string& arb = "") { return inport(name, vector_type(0), arb); };
  r.add({"bench/burst", "", [=](const msg::ModuleSpec&) {
           ModuleDecl d;
           d.ports = {vec_in("CTL.go"), outport("STATE.out", vector_type(6))};
           return d;
         },
         [](const msg::ModuleSpec&) { return std::make_unique<BurstBody>(); }});
  r.add({"bench/sink", "", [=](const msg::ModuleSpec& s) {
           ModuleDecl d;
           d.ports = {vec_in("STATE.in", param_string(s, "arb", ""))};
           return d;
         },
         [](const msg::ModuleSpec&) { return std::make_unique<SinkBody>(); }});
  r.add({"bench/echo", "", [=](const msg::ModuleSpec&) {
           ModuleDecl d;
           d.ports = {vec_in("STATE.in"), outport("STATE.out", vector_type(6))};
           return d;
         },
         [](const msg::ModuleSpec&) { return std::make_unique<EchoBody>(); }});
  r.add({"bench/start", "", [](const msg::ModuleSpec&) { return ModuleDecl{}; },
         [](const msg::ModuleSpec&) { return std::make_unique<StartBody>(); }});
  r.add({"bench/ping", "", [=](const msg::ModuleSpec&) {
           ModuleDecl d;
           d.ports = {vec_in("STATE.in"), outport("STATE.out", vector_type(6))};
           return d;
         },
         [](const msg::ModuleSpec&) { return std::make_unique<PingBody>(); }});
  return r;
}

RuntimeOptions real_opts() {
  RuntimeOptions o;
  o.node_name = "bench";
  o.threads = 2;
  return o;
}

// Sends one Vector to a module's inport from outside (a "go" signal; the shell from
// Runtime::shell_of).
void poke(const caf::actor& shell, std::uint32_t port_index) {
  caf::anon_send(shell, data_atom::value, port_index, std::uint64_t{1}, sample_payload());
}

// ------------------------------------------------------------ throughput ----

void BM_RawCafThroughput(benchmark::State& state) {
  caf::actor_system_config cfg;
  add_cog_types(cfg);
  cfg.set("scheduler.max-threads", 2);
  caf::actor_system sys{cfg};
  auto latch = std::make_shared<Latch>();
  auto sink = sys.spawn([latch](caf::event_based_actor*) -> caf::behavior {
    return {[latch](data_atom, std::uint32_t, std::uint64_t, const Payload&) { latch->hit(); }};
  });
  auto source = sys.spawn([sink](caf::event_based_actor* self) -> caf::behavior {
    return {[=](tick_atom) {
      const Payload p = sample_payload();
      for (int i = 0; i < kBurst; ++i) self->send(sink, data_atom::value, std::uint32_t{0}, std::uint64_t{0}, p);
    }};
  });
  for (auto _ : state) {
    latch->arm(kBurst);
    caf::anon_send(source, tick_atom::value);
    if (!latch->wait()) return state.SkipWithError("the latch never filled: messages were lost");
  }
  state.SetItemsProcessed(state.iterations() * kBurst);
  caf::anon_send_exit(source, caf::exit_reason::user_shutdown);
  caf::anon_send_exit(sink, caf::exit_reason::user_shutdown);
}
BENCHMARK(BM_RawCafThroughput)->Unit(benchmark::kMillisecond)->UseRealTime();

void port_throughput(benchmark::State& state, const std::string& arb, RuntimeOptions opts = real_opts()) {
  // Real-mode Runtime teardown can stall in CAF's actor_system destructor (an open
  // issue noted in docs/benchmarks.md); the benchmark leaks its runtimes and the
  // process ends with _Exit.
  static auto* kinds = new KindRegistry(bench_kinds());
  auto& rt = *new Runtime(opts, *kinds);
  auto latch = std::make_shared<Latch>();
  rt.services().put("bench.latch", latch);
  rt.spawn("bench/burst", "src");
  rt.spawn("bench/sink", "dst", {{"arb", arb}});
  rt.connect("src:STATE.out", "dst:STATE.in");
  const auto src = rt.shell_of("src");
  for (auto _ : state) {
    latch->arm(kBurst);
    poke(src, 0);
    if (!latch->wait()) return state.SkipWithError("the latch never filled: messages were lost");
  }
  state.SetItemsProcessed(state.iterations() * kBurst);
}
void BM_PortThroughput(benchmark::State& state) { port_throughput(state, ""); }
void BM_PortThroughputGrab(benchmark::State& state) { port_throughput(state, "grab"); }
void BM_PortThroughputFilter(benchmark::State& state) { port_throughput(state, "filter"); }
BENCHMARK(BM_PortThroughput)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PortThroughputGrab)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PortThroughputFilter)->Unit(benchmark::kMillisecond)->UseRealTime();
// The same on a node's network configuration: cog node's low-latency tuning (sharing
// scheduler, no BASP workers; actors/cluster.hpp) against CAF's defaults above.
void BM_PortThroughputNodeTuned(benchmark::State& state) {
  auto o = real_opts();
  o.network = true;
  o.net.low_latency = true;
  port_throughput(state, "", o);
}
BENCHMARK(BM_PortThroughputNodeTuned)->Unit(benchmark::kMillisecond)->UseRealTime();

// --------------------------------------------------------------- latency ----

constexpr int kRounds = 2000;

void BM_RawCafRoundTrip(benchmark::State& state) {
  caf::actor_system_config cfg;
  add_cog_types(cfg);
  cfg.set("scheduler.max-threads", 2);
  caf::actor_system sys{cfg};
  auto latch = std::make_shared<Latch>();
  auto echo = sys.spawn([](caf::event_based_actor* self) -> caf::behavior {
    return {[=](data_atom, std::uint32_t, std::uint64_t, const Payload& p) {
      return caf::make_message(data_atom::value, std::uint32_t{0}, std::uint64_t{0}, p);
    }};
  });
  auto ping = sys.spawn([=](caf::event_based_actor* self) -> caf::behavior {
    return {[=](tick_atom) { self->send(echo, data_atom::value, std::uint32_t{0}, std::uint64_t{0}, sample_payload()); },
            [=](data_atom, std::uint32_t, std::uint64_t, const Payload& p) {
              latch->hit();
              self->send(echo, data_atom::value, std::uint32_t{0}, std::uint64_t{0}, p);
            }};
  });
  for (auto _ : state) {
    latch->arm(kRounds);
    caf::anon_send(ping, tick_atom::value);
    if (!latch->wait()) return state.SkipWithError("the latch never filled: messages were lost");
  }
  state.SetItemsProcessed(state.iterations() * kRounds);
  state.counters["us_per_round_trip"] =
      benchmark::Counter(state.iterations() * kRounds, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  caf::anon_send_exit(ping, caf::exit_reason::kill);
  caf::anon_send_exit(echo, caf::exit_reason::kill);
}
BENCHMARK(BM_RawCafRoundTrip)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PortRoundTrip(benchmark::State& state) {
  static auto* kinds = new KindRegistry(bench_kinds());
  auto& rt = *new Runtime(real_opts(), *kinds);  // leaked: see port_throughput
  auto latch = std::make_shared<Latch>();
  rt.services().put("bench.latch", latch);
  rt.spawn("bench/ping", "ping");
  rt.spawn("bench/echo", "echo");
  rt.connect("ping:STATE.out", "echo:STATE.in");
  rt.connect("echo:STATE.out", "ping:STATE.in");
  const auto ping = rt.shell_of("ping");
  for (auto _ : state) {
    latch->arm(kRounds);
    poke(ping, 0);
    if (!latch->wait()) return state.SkipWithError("the latch never filled: messages were lost");
    rt.control([] {
      msg::ControlRequest r;
      r.set_op(msg::ControlRequest::SUSPEND);
      r.set_module("echo");
      return r;
    }());
    rt.control([] {
      msg::ControlRequest r;
      r.set_op(msg::ControlRequest::RESUME);
      r.set_module("echo");
      return r;
    }());
  }
  state.SetItemsProcessed(state.iterations() * kRounds);
  state.counters["us_per_round_trip"] =
      benchmark::Counter(state.iterations() * kRounds, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PortRoundTrip)->Unit(benchmark::kMillisecond)->UseRealTime();

// ------------------------------------------------------- body restart ----

// `cog sok kill` of a body, threaded: the kill request goes node → shell, the shell
// respawns the body (inside itself) and the new body's start() releases the latch.
// Erlang/OTP's one-for-one restart on this machine: ~224 µs (docs/benchmarks.md). Each
// module is restarted 15 times (inside the restart intensity, 20 in 10 s), then a fresh
// one is spawned outside the timing.
void BM_BodyRestartThreaded(benchmark::State& state) {
  static auto* kinds = new KindRegistry(bench_kinds());
  auto& rt = *new Runtime(real_opts(), *kinds);  // leaked: see port_throughput
  auto latch = std::make_shared<Latch>();
  rt.services().put("bench.latch", latch);
  msg::ControlRequest kill;
  kill.set_op(msg::ControlRequest::KILL);
  int left = 0, made = 0;
  for (auto _ : state) {
    if (left == 0) {
      state.PauseTiming();
      kill.set_module("r" + std::to_string(made++));
      latch->arm(1);
      rt.spawn("bench/start", kill.module());
      if (!latch->wait()) return state.SkipWithError("the body never started");
      left = 15;
      state.ResumeTiming();
    }
    latch->arm(1);
    const auto r = rt.control(kill);
    if (!r.ok()) return state.SkipWithError(r.error().c_str());
    if (!latch->wait()) return state.SkipWithError("the body never came back");
    --left;
  }
}
BENCHMARK(BM_BodyRestartThreaded)->Unit(benchmark::kMicrosecond)->UseRealTime();

// ------------------------------------------------------ spawn and memory ----

long rss_bytes() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, rss = 0;
  f >> pages >> rss;
  return rss * sysconf(_SC_PAGESIZE);
}

void BM_SpawnIdleModules(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto kinds = bench_kinds();
  double bytes_per_module = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto rt = std::make_unique<Runtime>(real_opts(), kinds);
    rt->ls();
    const long before = rss_bytes();
    state.ResumeTiming();
    for (int i = 0; i < n; ++i) rt->spawn("accumulator", "idle/" + std::to_string(i));
    rt->ls();  // every shell has answered: all bodies exist
    state.PauseTiming();
    bytes_per_module = static_cast<double>(rss_bytes() - before) / n;
    rt.release();  // leaked: see port_throughput
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["bytes_per_idle_module"] = bytes_per_module;
}
BENCHMARK(BM_SpawnIdleModules)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace
}  // namespace cog::actors

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(0);  // the leaked runtimes are not torn down
}
