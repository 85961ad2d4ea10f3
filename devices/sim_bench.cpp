// Speed of the simulated Cog: robot-seconds simulated per wall-clock second (the
// "x_realtime" counter), for physics alone, physics with the trainer, and physics with
// all four eye cameras rendered at 30 frames per robot-second through EGL/llvmpipe.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "common/cpu_time.hpp"
#include "devices/bench_support.hpp"
#include "devices/cog_sim.hpp"
#include "devices/renderer.hpp"
#include "devices/trainer.hpp"

namespace {

using namespace cog::devices;
using cog::process_cpu_s;  // llvmpipe rasterises on threads of its own

// One robot-second per iteration: torques every 1 ms step (the boards' command rate here).
void hold_robot_seconds(benchmark::State& state, CogSim& sim) {
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      hold_posture(sim);
      step(sim, 1);
    }
    benchmark::DoNotOptimize(sim.data->qpos[0]);
  }
  state.counters["x_realtime"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Physics(benchmark::State& state) {
  auto sim = make_cog_sim(CogSimParams{});
  hold_robot_seconds(state, *sim);
}
BENCHMARK(BM_Physics)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline for BM_Physics: the model as it was before cog.xml asked for the sparse
// Jacobian and condim 3 on the box toys (dense Jacobian, all toys condim 6).
void BM_PhysicsDenseBaseline(benchmark::State& state) {
  auto sim = make_cog_sim(CogSimParams{});
  sim->model->opt.jacobian = mjJAC_DENSE;
  for (const char* box : {"yellow_block", "purple_cube"}) sim->model->geom_condim[require_id(*sim, mjOBJ_GEOM, box)] = 6;
  hold_robot_seconds(state, *sim);
}
BENCHMARK(BM_PhysicsDenseBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();

// One robot-second with the trainer squeezing the hand and walking the person about.
void BM_PhysicsWithTrainer(benchmark::State& state) {
  auto sim = make_cog_sim(CogSimParams{});
  Trainer tr = make_trainer(*sim);
  walk_person(tr, {{0.0, 2.0, 1.0}, {1e6, 2.0, -1.0}});
  for (auto _ : state) {
    squeeze(tr, *sim, "finger_inner", sim_time(*sim), 2.0, 0.5);
    for (int i = 0; i < 1000; ++i) {
      hold_posture(*sim);
      trainer_step(tr, *sim, 1);
    }
  }
  state.counters["x_realtime"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PhysicsWithTrainer)->Unit(benchmark::kMillisecond)->UseRealTime();

// One robot-second with 4 cameras x 30 frames (120 renders of 128x128).
void BM_PhysicsAndFourCameras(benchmark::State& state) {
  auto sim = make_cog_sim(CogSimParams{});
  Renderer renderer(*sim);
  Image frame;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      hold_posture(*sim);
      step(*sim, 1);
      // A frame is due every 1/30 s of robot time: steps 33, 66, 100, ... of each second.
      if ((i + 1) * 30 / 1000 != i * 30 / 1000)
        for (auto cam : kCameras) {
          renderer.render_into(*sim, cam, frame);
          benchmark::DoNotOptimize(frame.rgb.data());
        }
    }
  }
  state.counters["x_realtime"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(renderer.gl_renderer());
}
BENCHMARK(BM_PhysicsAndFourCameras)->Unit(benchmark::kMillisecond)->UseRealTime();

void render_frames(benchmark::State& state, CogSim& sim) {
  Renderer renderer(sim);
  Image frame;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    renderer.render_into(sim, "right_wide", frame);
    benchmark::DoNotOptimize(frame.rgb.data());
  }
  state.counters["frames_per_s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["process_cpu_ms_per_frame"] =
      1e3 * (process_cpu_s() - cpu0) / static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
}

// One 128x128 frame.
void BM_RenderOneFrame(benchmark::State& state) {
  auto sim = make_cog_sim(CogSimParams{});
  render_frames(state, *sim);
}
BENCHMARK(BM_RenderOneFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline for BM_RenderOneFrame: MuJoCo's default tessellation (28 slices, 16 stacks)
// instead of cog.xml's 12 / 6.
void BM_RenderOneFrameFineMeshBaseline(benchmark::State& state) {
  auto sim = make_cog_sim(CogSimParams{});
  sim->model->vis.quality.numslices = 28;
  sim->model->vis.quality.numstacks = 16;
  render_frames(state, *sim);
}
BENCHMARK(BM_RenderOneFrameFineMeshBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
