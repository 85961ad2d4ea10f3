#pragma once
// What the two vision benchmarks (perception_bench, perception_modules_bench) share: the
// fixed frame sequence they replay, the bare-pipeline baseline, and where their JSON goes.
// Benchmark-only code (library cog_perception_bench_support), not part of the robot.
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

namespace cog::perception {

/// 64 fixed 128x128 RGB frames (seeded): a textured grey background, a red ball (radius
/// 10 px) moving right and down and back, a skin-toned 14x20 "hand" moving the other way.
const std::vector<cv::Mat>& bench_frames();

/// Benchmark body: vision_step with default parameters on bench_frames() in a loop, the
/// head still, OpenCV on the calling thread (one core). One item per frame.
void bench_pipeline(benchmark::State& st);

/// Path of a benchmark's JSON output: $COG_BINARY_DIR/bench/<file>, else ./bench/<file>.
std::string bench_json_path(const std::string& file);

/// Writes `j` (indented) to `path`, creating its folder.
void write_bench_json(const std::string& path, const nlohmann::json& j);

}  // namespace cog::perception
