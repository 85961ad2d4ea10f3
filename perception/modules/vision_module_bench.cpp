// perception_modules_bench: frames per second of the eye/vision module through the actors
// (a deterministic actors::Runtime: a source module emits 128x128 cog.msg.Image frames at
// 30 Hz of virtual time, eye/vision runs vision_step on each and emits its ports), against
// vision_step called directly on the same frames in the same run. Writes
// {"frames_per_second", "pipeline_frames_per_second", "module_over_pipeline"} to
// $COG_BINARY_DIR/bench/vision_module.json (else bench/vision_module.json). CPU time, one core.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "messages/payloads.pb.h"
#include "perception/modules/perception_kinds.hpp"
#include "perception/bench_frames.hpp"
#include "perception/vision_pipeline.hpp"

namespace cp = cog::perception;
namespace ca = cog::actors;

namespace {

const std::vector<cv::Mat>& frames() { return cp::bench_frames(); }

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

void BM_Pipeline(benchmark::State& st) { cp::bench_pipeline(st); }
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
    const std::string path = cp::bench_json_path("vision_module.json");
    nlohmann::json j = {{"frames_per_second", module}, {"frame_size", "128x128"}, {"threads", 1}};
    if (pipeline > 0) {
      j["pipeline_frames_per_second"] = pipeline;
      j["module_over_pipeline"] = module / pipeline;
    }
    cp::write_bench_json(path, j);
    std::printf("eye/vision module: %.0f frames/s (cpu, one core), pipeline alone %.0f; written to %s\n", module,
                pipeline, path.c_str());
  }
  return 0;
}
