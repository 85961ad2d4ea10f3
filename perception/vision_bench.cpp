// perception_bench: frames per second of the whole vision pipeline on one core at
// 128x128, and the cost of each stage. Writes {"frames_per_second": N} to the path given
// by --vision_json=PATH, else to $COG_BINARY_DIR/bench/vision.json, else bench/vision.json.
// frames_per_second is from CPU time (the pipeline is single-threaded; OpenCV threading
// is off), so a busy shared machine does not distort it; wall_frames_per_second is also
// recorded.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "common/rng.hpp"
#include "perception/vergence.hpp"
#include "perception/vision_pipeline.hpp"

namespace cp = cog::perception;

namespace {

// A fixed, seeded sequence: a textured background, a moving red ball, a skin-toned
// "hand" moving the other way. 64 frames, replayed in a loop.
const std::vector<cv::Mat>& frames() {
  static const std::vector<cv::Mat> seq = [] {
    cog::Rng rng(2003);
    cv::Mat background(128, 128, CV_8UC3);
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x) {
        const auto v = static_cast<unsigned char>(90 + rng.below(40));
        background.at<cv::Vec3b>(y, x) = cv::Vec3b(v, v, static_cast<unsigned char>(v + 10));
      }
    std::vector<cv::Mat> out;
    for (int i = 0; i < 64; ++i) {
      cv::Mat f = background.clone();
      const int t = i < 32 ? i : 63 - i;
      cv::circle(f, cv::Point(20 + 2 * t, 50 + t / 2), 10, cv::Scalar(220, 25, 20), cv::FILLED);
      cv::rectangle(f, cv::Rect(100 - t, 80, 14, 20), cv::Scalar(200, 150, 120), cv::FILLED);
      out.push_back(f);
    }
    return out;
  }();
  return seq;
}

cp::HeadPose still() {
  cp::HeadPose q;
  q.fill(0.0);
  return q;
}

void BM_Pipeline(benchmark::State& st) {
  cv::setNumThreads(0);  // one core: OpenCV runs in the calling thread
  const cp::VisionParams p = cp::make_vision_params();
  cp::VisionState s;
  const auto& seq = frames();
  std::size_t i = 0;
  for (auto _ : st) {
    cp::VisionOutput o = cp::vision_step(p, s, seq[i++ % seq.size()], still());
    benchmark::DoNotOptimize(o.tracker.position);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Pipeline);

void BM_Vividness(benchmark::State& st) {
  cv::setNumThreads(0);
  cp::VividnessParams p;
  cp::VividnessState s;
  const auto& seq = frames();
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(cp::vividness_step(p, s, seq[i++ % seq.size()]).size());
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Vividness);

// The same filter on the 64x128 log-polar image (the thesis' halved frame), plus the warp.
void BM_VividnessOnLogPolar(benchmark::State& st) {
  cv::setNumThreads(0);
  cp::VividnessParams p;
  p.width = 64;
  p.height = 128;
  cp::LogPolarParams lpp;
  cp::VividnessState s;
  cv::Mat lp;
  const auto& seq = frames();
  std::size_t i = 0;
  for (auto _ : st) {
    cp::to_log_polar(lpp, seq[i++ % seq.size()], {63.5f, 63.5f}, lp);
    benchmark::DoNotOptimize(cp::vividness_step(p, s, lp).size());
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_VividnessOnLogPolar);

void BM_LogPolarWarp(benchmark::State& st) {
  cv::setNumThreads(0);
  cp::LogPolarParams lpp;
  cv::Mat lp;
  const auto& seq = frames();
  std::size_t i = 0;
  for (auto _ : st) {
    cp::to_log_polar(lpp, seq[i++ % seq.size()], {63.5f, 63.5f}, lp);
    benchmark::DoNotOptimize(lp.data);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_LogPolarWarp);

void BM_Skin(benchmark::State& st) {
  cv::setNumThreads(0);
  cp::SkinParams p;
  cp::SkinState s;
  const auto& seq = frames();
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(cp::skin_step(p, s, seq[i++ % seq.size()]).size());
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Skin);

void BM_Motion(benchmark::State& st) {
  cv::setNumThreads(0);
  cp::MotionParams p;
  cp::MotionState s;
  const auto& seq = frames();
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(cp::motion_step(p, s, seq[i++ % seq.size()]).size());
  st.SetItemsProcessed(st.iterations());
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
  cv::setNumThreads(0);
  cp::TrackerParams p;
  p.max_frames_tracked = 0;
  cp::TrackerState s;
  const auto& seq = frames();
  std::size_t i = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(cp::tracker_step(p, s, seq[i++ % seq.size()], {40, 55}, true, {0.f, 0.f}).position);
  st.SetItemsProcessed(st.iterations());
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
  if (json_path.empty()) {
    const char* bin = std::getenv("COG_BINARY_DIR");
    json_path = std::string(bin ? bin : ".") + "/bench/vision.json";
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  Capture reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  if (reporter.fps > 0) {
    std::filesystem::path path(json_path);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    const nlohmann::json j = {{"frames_per_second", reporter.fps},
                              {"wall_frames_per_second", reporter.wall_fps},
                              {"frame_size", "128x128"},
                              {"threads", 1}};
    std::ofstream(path) << j.dump(2) << "\n";
    std::printf("frames_per_second %.0f (cpu time, one core; wall %.0f) written to %s\n", reporter.fps,
                reporter.wall_fps, path.string().c_str());
  }
  return 0;
}
