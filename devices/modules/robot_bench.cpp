// robot_bench: the whole simulated body through its modules in deterministic mode —
// robot-seconds per wall-second with and without the cameras — and one motor/msprings
// step of the module's muscle set (two meso aggregates, tonic torso).
#include <benchmark/benchmark.h>

#include "actors/runtime.hpp"
#include "devices/modules/devices_kinds.hpp"
#include "devices/modules/robot.hpp"
#include "meso/cog_body.hpp"
#include "meso/body_muscles.hpp"
#include "meso/modules/meso_kinds.hpp"

namespace {
using namespace cog;

const actors::KindRegistry& kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    devices::register_devices_kinds(r);
    meso::register_meso_kinds(r);
    return r;
  }();
  return reg;
}

// One iteration = 1 robot-second of the booted body (world, glue, msprings, jlimits).
void BM_BodyRobotSecond(benchmark::State& state) {
  actors::RuntimeOptions o;
  o.deterministic = true;
  actors::Runtime rt(o, kinds());
  devices::RobotOptions ro;
  ro.render = state.range(0) != 0;
  devices::boot_body(rt, ro);
  rt.advance(0.1);
  for (auto _ : state) rt.advance(1.0);
  state.counters["robot_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BodyRobotSecond)->Arg(0)->Arg(1)->ArgName("render")->Unit(benchmark::kMillisecond)->UseRealTime()
    ->MinTime(2.0);

void BM_MspringsModuleStep(benchmark::State& state) {
  const auto p = meso::body_muscles_params(state.range(0) != 0, 100, 25, true);
  Eigen::VectorXd th = Eigen::VectorXd::Zero(meso::kCogJoints), thd = th;
  th[3] = 0.4;
  auto s = meso::body_muscles_init(p, th);
  double t = 0;
  for (auto _ : state) {
    t += 0.002;
    benchmark::DoNotOptimize(meso::body_muscles_step(p, s, th, thd, t, 0.002));
  }
}
BENCHMARK(BM_MspringsModuleStep)->Arg(0)->Arg(1)->ArgName("complex");

}  // namespace

BENCHMARK_MAIN();
