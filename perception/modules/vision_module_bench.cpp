// perception_modules_bench: frames per second of the eye/vision module through the actors
// (a deterministic actors::Runtime: a source module emits 128x128 cog.msg.Image frames at
// 30 Hz of virtual time, eye/vision runs vision_step on each and emits its ports), against
// vision_step called directly on the same frames in the same run. Writes
// {"frames_per_second", "pipeline_frames_per_second", "module_over_pipeline"} to
// $COG_BINARY_DIR/bench/vision_module.json (else bench/vision_module.json). CPU time, one core.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "common/rng.hpp"
#include "messages/payloads.pb.h"
#include "perception/modules/perception_kinds.hpp"
#include "perception/vision_pipeline.hpp"

namespace cp = cog::perception;
namespace ca = cog::actors;

namespace {

// The perception_bench sequence: textured background, a red ball and a skin-toned "hand".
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

// Emits the sequence as cog.msg.Image, one frame per tick.
class FrameSource : public ca::Body {
 public:
  void on_tick(ca::BodyContext& ctx) override {
    const cv::Mat& f = frames()[i_++ % frames().size()];
    cog::msg::Image im;
    im.set_t(ctx.now());
    im.set_camera("right_wide");
    im.set_width(128);
    im.set_height(128);
    im.set_channels(3);
    im.set_data(f.data, f.total() * 3);
    ctx.emit("STATE.frame", ca::make_payload(std::move(im)));
  }

 private:
  std::size_t i_ = 0;
};

ca::KindRegistry& registry() {
  static ca::KindRegistry reg = [] {
    ca::KindRegistry r;
    ca::register_generic_kinds(r);
    cp::register_perception_kinds(r);
    r.add(ca::ModuleKind{"bench/frames", "the benchmark's frame sequence at 30 Hz",
                         [](const cog::msg::ModuleSpec&) {
                           ca::ModuleDecl d;
                           d.ports.push_back(ca::outport("STATE.frame", ca::type_of("cog.msg.Image")));
                           d.rate_hz = 30;
                           return d;
                         },
                         [](const cog::msg::ModuleSpec&) { return std::make_unique<FrameSource>(); }});
    return r;
  }();
  return reg;
}

void BM_Pipeline(benchmark::State& st) {
  cv::setNumThreads(0);
  const cp::VisionParams p = cp::make_vision_params();
  cp::VisionState s;
  cp::HeadPose q;
  q.fill(0.0);
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(cp::vision_step(p, s, frames()[i++ % frames().size()], q).tracker.position);
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Pipeline);

void BM_VisionModule(benchmark::State& st) {
  cv::setNumThreads(0);
  ca::RuntimeOptions o;
  o.node_name = "bench";
  o.deterministic = true;
  ca::Runtime rt(o, registry());
  auto ok = [&](const cog::msg::ControlReply& r) {
    if (!r.ok()) st.SkipWithError(r.error().c_str());
  };
  ok(rt.spawn("bench/frames", "frames"));
  ok(rt.spawn("eye/vision", "eye/vision"));
  ok(rt.spawn("signal", "head", {{"shape", "constant"}, {"amp", "0"}, {"dim", "7"}, {"rate", "30"}}));
  ok(rt.connect("frames:STATE.frame", "eye/vision:STATE.right_wide"));
  ok(rt.connect("head:STATE.out", "eye/vision:STATE.head"));
  auto processed = [&]() -> long {  // frames eye/vision has processed, from its status line
    const auto ls = rt.ls();
    for (const auto& m : ls.modules())
      if (m.spec().name() == "eye/vision") return std::stol(m.status().substr(m.status().find("frames=") + 7));
    return 0;
  };
  const long before = processed();
  for (auto _ : st) rt.advance(1.0 / 30, 1.0 / 30);  // one frame period of virtual time
  // (Timing has stopped once the loop ends.) The status line is refreshed every 30 frames.
  rt.advance(1.0, 1.0 / 30);
  const long done = processed() - before - 30;
  // Items are frames the module actually processed (about one per iteration).
  st.SetItemsProcessed(done);
  st.counters["frames_per_iteration"] = static_cast<double>(done) / static_cast<double>(st.iterations());
}
BENCHMARK(BM_VisionModule);

class Capture : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> fps;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0 && r.cpu_accumulated_time > 0)
        fps[r.benchmark_name()] = static_cast<double>(r.iterations) / r.cpu_accumulated_time *
                                  (r.counters.count("frames_per_iteration") ? r.counters.at("frames_per_iteration").value : 1.0);
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Capture reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const double module = reporter.fps["BM_VisionModule"], pipeline = reporter.fps["BM_Pipeline"];
  if (module > 0) {
    const char* bin = std::getenv("COG_BINARY_DIR");
    const std::filesystem::path path = std::string(bin ? bin : ".") + "/bench/vision_module.json";
    std::filesystem::create_directories(path.parent_path());
    nlohmann::json j = {{"frames_per_second", module}, {"frame_size", "128x128"}, {"threads", 1}};
    if (pipeline > 0) {
      j["pipeline_frames_per_second"] = pipeline;
      j["module_over_pipeline"] = module / pipeline;
    }
    std::ofstream(path) << j.dump(2) << "\n";
    std::printf("eye/vision module: %.0f frames/s (cpu, one core), pipeline alone %.0f; written to %s\n", module,
                pipeline, path.string().c_str());
  }
  return 0;
}
