// Restart latency of a one_for_one supervisor on CAF's real threaded scheduler: from the
// moment a child is told to crash to the restarted child answering a ping. For comparison
// with Erlang/OTP (about 224 us on this machine). Baselines in the same run:
//   - ping round trip to a live actor (the floor of "answers a ping"),
//   - spawn a fresh actor and ping it (what a restart cannot avoid),
//   - crash an unsupervised, monitored actor and receive its down message (detection).
// BM_restart_cpu_test_scheduler measures the supervisor's own work per restart (down
// message, decision, intensity record, spawn, monitor) with no thread wake-ups, on the
// deterministic test coordinator.
// A crash here is an exit with caf::sec::runtime_error (abnormal); a thrown exception
// takes the same path in the supervisor but makes CAF print a line each time.
#include <climits>

#include <benchmark/benchmark.h>
#include <caf/all.hpp>

#include "supervision/supervisor.hpp"

namespace {

using namespace cog::supervision;

using crash_atom = caf::atom_constant<caf::atom("crash")>;
using started_atom = caf::atom_constant<caf::atom("started")>;

caf::behavior bench_worker(caf::event_based_actor* self) {
  return {
    [](caf::ping_atom) { return caf::pong_atom::value; },
    [self](crash_atom) { self->quit(caf::sec::runtime_error); },
  };
}

caf::actor_system_config& bench_config() {
  static caf::actor_system_config cfg = [] {
    caf::actor_system_config c;
    c.set("scheduler.max-threads", 2);
    c.set("logger.verbosity", caf::atom("quiet"));
    return c;
  }();
  return cfg;
}

void ping(caf::scoped_actor& self, const caf::actor& who) {
  self->request(who, caf::infinite, caf::ping_atom::value)
      .receive([](caf::pong_atom) {}, [](caf::error& e) { throw std::runtime_error("ping failed"); });
}

void BM_one_for_one_restart(benchmark::State& state) {
  caf::actor_system sys{bench_config()};
  caf::scoped_actor self{sys};
  caf::actor observer = caf::actor_cast<caf::actor>(self);
  SupervisorFlags flags;
  flags.name = "bench";
  flags.strategy = Strategy::one_for_one;
  flags.max_restarts = INT_MAX;
  flags.period_s = 1.0;
  auto spec = worker("w", [observer](caf::local_actor* parent) {
    auto child = parent->spawn(bench_worker);
    caf::anon_send(observer, started_atom::value, child);
    return child;
  });
  auto sup = spawn_supervisor(sys, flags, {spec});
  caf::actor child;
  self->receive([&](started_atom, caf::actor& c) { child = c; });
  ping(self, child);
  for (auto _ : state) {
    caf::anon_send(child, crash_atom::value);
    self->receive([&](started_atom, caf::actor& c) { child = c; });
    ping(self, child);
  }
  state.SetItemsProcessed(state.iterations());
  self->send_exit(sup, caf::exit_reason::user_shutdown);
  self->wait_for(sup);
}
BENCHMARK(BM_one_for_one_restart)->UseRealTime();

void BM_baseline_ping(benchmark::State& state) {
  caf::actor_system sys{bench_config()};
  caf::scoped_actor self{sys};
  auto w = sys.spawn(bench_worker);
  for (auto _ : state) ping(self, w);
  self->send_exit(w, caf::exit_reason::kill);
}
BENCHMARK(BM_baseline_ping)->UseRealTime();

void BM_baseline_spawn_and_ping(benchmark::State& state) {
  caf::actor_system sys{bench_config()};
  caf::scoped_actor self{sys};
  for (auto _ : state) {
    auto w = sys.spawn(bench_worker);
    ping(self, w);
    caf::anon_send_exit(w, caf::exit_reason::kill);
  }
}
BENCHMARK(BM_baseline_spawn_and_ping)->UseRealTime();

void BM_baseline_crash_detection(benchmark::State& state) {
  caf::actor_system sys{bench_config()};
  caf::scoped_actor self{sys};
  for (auto _ : state) {
    state.PauseTiming();
    auto w = sys.spawn(bench_worker);
    self->monitor(w);
    state.ResumeTiming();
    caf::anon_send(w, crash_atom::value);
    self->receive([](caf::down_msg&) {});
  }
}
BENCHMARK(BM_baseline_crash_detection)->UseRealTime();

void BM_restart_cpu_test_scheduler(benchmark::State& state) {
  caf::actor_system_config cfg;
  cfg.set("scheduler.policy", caf::atom("testing"));
  caf::actor_system sys{cfg};
  auto& sched = dynamic_cast<caf::scheduler::test_coordinator&>(sys.scheduler());
  SupervisorFlags flags;
  flags.name = "bench";
  flags.max_restarts = INT_MAX;
  flags.period_s = 1.0;
  auto current = std::make_shared<caf::actor>();
  auto spec = worker("w", [current](caf::local_actor* parent) {
    *current = parent->spawn(bench_worker);
    return *current;
  });
  auto sup = spawn_supervisor(sys, flags, {spec});
  sched.run();
  for (auto _ : state) {
    auto old = *current;
    caf::anon_send(old, crash_atom::value);
    sched.run();
    if (*current == old) state.SkipWithError("child was not restarted");
  }
  caf::anon_send_exit(sup, caf::exit_reason::user_shutdown);
  *current = nullptr;
  sched.run();
}
BENCHMARK(BM_restart_cpu_test_scheduler);

}  // namespace

BENCHMARK_MAIN();
