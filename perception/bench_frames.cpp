#include "perception/bench_frames.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "common/rng.hpp"
#include "perception/vision_pipeline.hpp"

namespace cog::perception {

const std::vector<cv::Mat>& bench_frames() {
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

void bench_pipeline(benchmark::State& st) {
  cv::setNumThreads(0);  // one core: OpenCV runs in the calling thread
  const VisionParams p = make_vision_params();
  VisionState s;
  HeadPose still;
  still.fill(0.0);
  const auto& seq = bench_frames();
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(vision_step(p, s, seq[i++ % seq.size()], still).tracker.position);
  st.SetItemsProcessed(st.iterations());
}

std::string bench_json_path(const std::string& file) {
  const char* bin = std::getenv("COG_BINARY_DIR");
  return std::string(bin ? bin : ".") + "/bench/" + file;
}

void write_bench_json(const std::string& path, const nlohmann::json& j) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << j.dump(2) << "\n";
}

}  // namespace cog::perception
