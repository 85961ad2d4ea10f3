// perception_bench: frames per second of the whole vision pipeline on one core at
// 128x128, and the cost of each stage. Writes {"frames_per_second": N} to the path given
// by --vision_json=PATH, else to $COG_BINARY_DIR/bench/vision.json, else bench/vision.json.
// frames_per_second is from CPU time (the pipeline is single-threaded; OpenCV threading
// is off), so a busy shared machine does not distort it; wall_frames_per_second is also
// recorded.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/bench_frames.hpp"
#include "perception/vergence.hpp"
#include "perception/vision_pipeline.hpp"

namespace cp = cog::perception;

namespace {

const std::vector<cv::Mat>& frames() { return cp::bench_frames(); }

void BM_Pipeline(benchmark::State& st) { cp::bench_pipeline(st); }
BENCHMARK(BM_Pipeline);

/// Runs `step(frame)` over the sequence on one core, one item per frame.
template <class Step>
void per_frame(benchmark::State& st, Step step) {
  cv::setNumThreads(0);
  const auto& seq = frames();
  std::size_t i = 0;
  for (auto _ : st) step(seq[i++ % seq.size()]);
  st.SetItemsProcessed(st.iterations());
}

void BM_Vividness(benchmark::State& st) {
  cp::VividnessParams p;
  cp::VividnessState s;
  per_frame(st, [&](const cv::Mat& f) { benchmark::DoNotOptimize(cp::vividness_step(p, s, f).size()); });
}
BENCHMARK(BM_Vividness);

// The vividness filter on a rendered-room-like frame: the lower 80 rows a vivid blue floor
// with the red ball on it, by hue sector (the default, 12) and with all hues together (1).
void BM_VividnessBlueFloor(benchmark::State& st) {
  cp::VividnessParams p;
  p.hue_sectors = static_cast<int>(st.range(0));
  cp::VividnessState s;
  cv::Mat f = frames()[5].clone();
  f(cv::Rect(0, 48, 128, 80)).setTo(cv::Scalar(40, 70, 200));
  cv::circle(f, cv::Point(64, 60), 4, cv::Scalar(255, 16, 16), cv::FILLED);
  for (auto _ : st) benchmark::DoNotOptimize(cp::vividness_step(p, s, f).size());
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_VividnessBlueFloor)->Arg(12)->Arg(1);

// The same filter on the 64x128 log-polar image (the thesis' halved frame), plus the warp.
void BM_VividnessOnLogPolar(benchmark::State& st) {
  cp::VividnessParams p;
  p.width = 64;
  p.height = 128;
  cp::LogPolarParams lpp;
  cp::VividnessState s;
  cv::Mat lp;
  per_frame(st, [&](const cv::Mat& f) {
    cp::to_log_polar(lpp, f, {63.5f, 63.5f}, lp);
    benchmark::DoNotOptimize(cp::vividness_step(p, s, lp).size());
  });
}
BENCHMARK(BM_VividnessOnLogPolar);

void BM_LogPolarWarp(benchmark::State& st) {
  cp::LogPolarParams lpp;
  cv::Mat lp;
  per_frame(st, [&](const cv::Mat& f) {
    cp::to_log_polar(lpp, f, {63.5f, 63.5f}, lp);
    benchmark::DoNotOptimize(lp.data);
  });
}
BENCHMARK(BM_LogPolarWarp);

void BM_Skin(benchmark::State& st) {
  cp::SkinParams p;
  cp::SkinState s;
  per_frame(st, [&](const cv::Mat& f) { benchmark::DoNotOptimize(cp::skin_step(p, s, f).size()); });
}
BENCHMARK(BM_Skin);

void BM_Motion(benchmark::State& st) {
  cp::MotionParams p;
  cp::MotionState s;
  per_frame(st, [&](const cv::Mat& f) { benchmark::DoNotOptimize(cp::motion_step(p, s, f).size()); });
}
BENCHMARK(BM_Motion);

void BM_Attention(benchmark::State& st) {
  cv::setNumThreads(0);
  cp::AttentionParams p;
  cp::AttentionState s;
  cp::VividnessParams vp;
  cp::VividnessState vs;
  cp::SkinParams sp;
  cp::SkinState ss;
  cp::FilterRegions in;
  in[0] = cp::vividness_step(vp, vs, frames()[5]);
  in[1] = cp::skin_step(sp, ss, frames()[5]);
  for (auto _ : st) benchmark::DoNotOptimize(cp::attention_step(p, s, in).centre);
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Attention);

void BM_Tracker(benchmark::State& st) {
  cp::TrackerParams p;
  p.max_frames_tracked = 0;
  cp::TrackerState s;
  per_frame(st, [&](const cv::Mat& f) {
    benchmark::DoNotOptimize(cp::tracker_step(p, s, f, {40, 55}, true, {0.f, 0.f}).position);
  });
}
BENCHMARK(BM_Tracker);

void BM_Features(benchmark::State& st) {
  cv::setNumThreads(0);
  const cv::Mat& f = frames()[3];
  cp::VividnessState v;
  cp::compute_chroma(f, v.chroma, v.planes, v.tmp_max, v.tmp_min);
  cp::SkinState s;
  cp::compute_skin_tone(f, s.skin, s);
  const cv::Mat moving = cv::Mat::zeros(f.size(), CV_8U);
  cp::FeatureParams p;
  for (auto _ : st) benchmark::DoNotOptimize(cp::target_features(p, f, v.chroma, s.skin, moving, {30, 52}));
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Features);

void BM_Disparity(benchmark::State& st) {
  cv::setNumThreads(0);
  cp::VergenceParams p;
  const cv::Mat& right = frames()[10];
  const cv::Mat& left = frames()[14];
  for (auto _ : st) benchmark::DoNotOptimize(cp::measure_disparity(p, right, left, {40, 55}).disparity_px);
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Disparity);

// Console output as usual, and remember the pipeline's frames per second.
class Capture : public benchmark::ConsoleReporter {
 public:
  double fps = 0, wall_fps = 0;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && r.benchmark_name() == "BM_Pipeline" && r.iterations > 0 &&
          r.cpu_accumulated_time > 0 && r.real_accumulated_time > 0) {
        // The pipeline is single-threaded, so CPU time is its time on one core; wall time
        // also counts waiting for the core when the machine is shared.
        fps = static_cast<double>(r.iterations) / r.cpu_accumulated_time;
        wall_fps = static_cast<double>(r.iterations) / r.real_accumulated_time;
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string json_path;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--vision_json=", 0) == 0)
      json_path = a.substr(14);
    else
      args.push_back(argv[i]);
  }
  if (json_path.empty()) json_path = cp::bench_json_path("vision.json");
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  Capture reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  if (reporter.fps > 0) {
    cp::write_bench_json(json_path, {{"frames_per_second", reporter.fps},
                                     {"wall_frames_per_second", reporter.wall_fps},
                                     {"frame_size", "128x128"},
                                     {"threads", 1}});
    std::printf("frames_per_second %.0f (cpu time, one core; wall %.0f) written to %s\n", reporter.fps,
                reporter.wall_fps, json_path.c_str());
  }
  return 0;
}
