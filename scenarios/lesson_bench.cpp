// lesson_bench: how fast a visual lesson lives on the simulated Cog — the whole loop of
// scenarios/visual-triggers.textproto on body "cog" (MuJoCo physics, meso's muscles, the
// wide cameras rendered at 30 fps, eye/vision, head/control, the movers, emo/happy, the
// proto-modules and what they spawn, the trainer showing the red ball and the green
// tube) — against the physics alone in the same process (the body's MuJoCo model stepped
// at 1 ms under a postural PD, nothing else).
//
// The lesson is the file's test phase (both toys shown in turn, cameras open throughout)
// run through run_scenario twice, for kShort and kLong robot-seconds; the loop's rates
// are the differences, (kLong − kShort) / (wall or CPU time of the long run − the short
// one's), so booting (MuJoCo, the GL context, llvmpipe compiling its shaders, spawning
// the network) is left out. CPU time is the whole process's (the render thread's too).
// Counters: lesson_robot_s_per_wall_s, lesson_robot_s_per_cpu_s, physics_robot_s_per_wall_s,
// physics_robot_s_per_cpu_s, lesson_cpu_over_physics_cpu, and the CPU split between the
// main thread and the others (main_thread_cpu_ms_per_robot_s, other_threads_...); also
// written to $COG_BINARY_DIR/bench/lesson.json, with the machine's load average at the time
// and two_core_bound_robot_s_per_wall_s = 1000 / the busier side's ms (what two idle
// cores would allow).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "common/cpu_time.hpp"
#include "devices/bench_support.hpp"
#include "devices/renderer.hpp"
#include "perception/bench_frames.hpp"
#include "scenarios/runner.hpp"

namespace {
using namespace cog;

constexpr double kShort = 15.0, kLong = 75.0;  // robot-seconds of the test phase

struct Timed {
  double robot_s = 0, wall_s = 0, cpu_s = 0;
  double main_cpu_s = 0;  // of it, the thread that steps the physics and runs the modules
};

// visual-triggers on Cog (fast), cut to its test phase lasting `seconds`.
scenario::Scenario lesson(double seconds) {
  scenario::Scenario s = pamet::load_scenario(pamet::scenarios_dir() + "/visual-triggers.textproto");
  scenario::Phase test;
  for (const auto& p : s.phases())
    if (p.name() == "test") test = p;
  test.set_duration_s(seconds);
  test.set_fast_duration_s(seconds);
  s.clear_phases();
  *s.add_phases() = test;
  s.clear_measurements();
  return s;
}

Timed run_lesson(double seconds) {
  pamet::ScenarioOptions o;
  o.seed = 1;
  o.fast = true;
  o.body = "cog";
  const auto s = lesson(seconds);
  const double cpu0 = process_cpu_s(), main0 = thread_cpu_s();
  const auto wall0 = std::chrono::steady_clock::now();
  const auto j = pamet::run_scenario(s, o);
  Timed t;
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  t.cpu_s = process_cpu_s() - cpu0;
  t.main_cpu_s = thread_cpu_s() - main0;
  t.robot_s = j.at("robot_time_s").get<double>();
  return t;
}

double load_average() {
  double l[1] = {-1};
  return getloadavg(l, 1) == 1 ? l[0] : -1;
}

nlohmann::json g_results = nlohmann::json::object();

void BM_PhysicsOnly(benchmark::State& state) {
  devices::SimRate r;
  for (auto _ : state) {
    auto sim = devices::make_cog_sim({});
    auto trainer = devices::make_trainer(*sim);
    devices::move_table(trainer, *sim, 0.95);  // where the scenarios' table stands
    r = devices::physics_only(*sim, trainer, 20.0);
  }
  state.counters["physics_robot_s_per_wall_s"] = r.per_wall_s;
  state.counters["physics_robot_s_per_cpu_s"] = r.per_cpu_s;
  g_results["physics_robot_s_per_wall_s"] = r.per_wall_s;
  g_results["physics_robot_s_per_cpu_s"] = r.per_cpu_s;
}
BENCHMARK(BM_PhysicsOnly)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

void BM_VisualLessonOnCog(benchmark::State& state) {
  Timed a, b;
  const double load0 = load_average();
  for (auto _ : state) {
    a = run_lesson(kShort);
    b = run_lesson(kLong);
  }
  const double per_wall = (b.robot_s - a.robot_s) / (b.wall_s - a.wall_s);
  const double per_cpu = (b.robot_s - a.robot_s) / (b.cpu_s - a.cpu_s);
  state.counters["lesson_robot_s_per_wall_s"] = per_wall;
  state.counters["lesson_robot_s_per_cpu_s"] = per_cpu;
  g_results["lesson_robot_s_per_wall_s"] = per_wall;
  g_results["lesson_robot_s_per_cpu_s"] = per_cpu;
  // Where the CPU went, per robot-second: the main thread (physics, the modules) and the
  // others (the world's render thread, eye/vision's pipeline). With a core each and
  // nothing else running, the loop can go no faster than the busier one allows.
  const double robot = b.robot_s - a.robot_s;
  const double main_ms = 1e3 * (b.main_cpu_s - a.main_cpu_s) / robot;
  const double others_ms = 1e3 * ((b.cpu_s - b.main_cpu_s) - (a.cpu_s - a.main_cpu_s)) / robot;
  state.counters["main_thread_cpu_ms_per_robot_s"] = main_ms;
  state.counters["other_threads_cpu_ms_per_robot_s"] = others_ms;
  g_results["main_thread_cpu_ms_per_robot_s"] = main_ms;
  g_results["other_threads_cpu_ms_per_robot_s"] = others_ms;
  g_results["two_core_bound_robot_s_per_wall_s"] = 1e3 / std::max(main_ms, others_ms);
  g_results["lesson_whole_run_robot_s_per_cpu_s"] = b.robot_s / b.cpu_s;  // boot included
  g_results["lesson_whole_run_robot_s_per_wall_s"] = b.robot_s / b.wall_s;
  g_results["lesson_robot_s"] = {a.robot_s, b.robot_s};
  g_results["load_average"] = {load0, load_average()};
  if (g_results.contains("physics_robot_s_per_cpu_s")) {
    const double ratio = g_results["physics_robot_s_per_cpu_s"].get<double>() / per_cpu;
    state.counters["lesson_cpu_over_physics_cpu"] = ratio;
    g_results["lesson_cpu_over_physics_cpu"] = ratio;  // CPU per robot-s, lesson / physics
  }
}
BENCHMARK(BM_VisualLessonOnCog)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(0);  // as the cog command runs (apps/cog_main.cpp)
  devices::rasterise_on_the_drawing_thread();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_results.contains("lesson_robot_s_per_cpu_s")) {
    const auto path = perception::bench_json_path("lesson.json");
    perception::write_bench_json(path, g_results);
    std::printf("%s written to %s\n", g_results.dump().c_str(), path.c_str());
  }
  return 0;
}
