// The demo's parallel runner end to end with real `cog` children, on cheap stand-in
// experiments (the kinematic body's fast variants, a few seconds each): the lane count
// changes nothing in the results, and a failing child fails only its own stage.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/demo_runner.hpp"

namespace cog::apps {
namespace {

namespace fs = std::filesystem;

// The built `cog` (ctest sets COG_BINARY_DIR).
std::string cog_binary() {
  const char* dir = std::getenv("COG_BINARY_DIR");
  return std::string(dir ? dir : "build") + "/bin/cog";
}

// An empty scratch directory of this test.
std::string scratch(const std::string& name) {
  const char* b = std::getenv("COG_BINARY_DIR");
  const fs::path p = fs::path(b ? b : fs::temp_directory_path().string()) / "scratch" / ("demo_runner_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The summary's row of a stage: the line that starts with its key ("" when none does).
std::string row(const std::string& summary, const std::string& key) {
  std::istringstream lines(summary);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("  " + key + " ", 0) == 0) return line;
  return "";
}

// `cog experiment NAME` fast on the stand-in, its figures and checkpoints under `dir`.
ChildStage stand_in(const std::string& name, double expected_s, const std::string& dir) {
  return {name, "stand-in " + name,
          {"experiment", name, "--json", "--progress", "--seed", "1", "--fast", "--out", dir + "/out", "--db", dir + "/db"},
          expected_s};
}

std::vector<ChildStage> cheap_stages(const std::string& dir) {
  return {stand_in("pointing", 1, dir), stand_in("movers", 4, dir), stand_in("postures", 1, dir)};
}

// A stage that ran but missed a learning criterion fails the demo as a crash does.
TEST(DemoRunner, AMissedCriterionIsAFailure) {
  EXPECT_TRUE(criteria_met(nlohmann::json::parse(R"({"criteria": {"hit_rate >= 0.95": true, "false_rate <= 0.05": true}})")));
  EXPECT_TRUE(criteria_met(nlohmann::json::parse(R"({"precision": 1})")));
  EXPECT_FALSE(criteria_met(nlohmann::json::parse(R"({"criteria": {"correct_rate >= 0.9": true, "wrong_rate <= 0.05": false}})")));
  EXPECT_FALSE(criteria_met(nlohmann::json::parse(R"({"criteria": {"x": null}})")));
}

TEST(DemoRunner, FileStemsOfStageKeys) {
  EXPECT_EQ(stage_file_stem("movers (Cog, fast)"), "movers-cog-fast");
  EXPECT_EQ(stage_file_stem("visual-triggers"), "visual-triggers");
  EXPECT_EQ(stage_file_stem("Pointing (Cog)"), "pointing-cog");
}

TEST(DemoRunner, TwoLanesGiveTheResultsOfOneBitForBit) {
  std::vector<std::string> texts[2];
  nlohmann::json results[2];
  for (int lanes : {1, 2}) {
    const auto dir = scratch("lanes");  // the same paths in both runs, so reports and checkpoints compare too
    const auto stages = cheap_stages(dir);
    std::ostringstream progress;
    const auto outcomes = run_child_stages(cog_binary(), stages, lanes, dir + "/demo", progress);
    ASSERT_EQ(outcomes.size(), 3u);
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      ASSERT_TRUE(outcomes[i].ok) << stages[i].key << ": " << outcomes[i].json.dump() << "\n" << progress.str();
      EXPECT_EQ(outcomes[i].json.value("body", ""), "kinematic");
      EXPECT_GT(outcomes[i].cpu_s, 0);
      texts[lanes - 1].push_back(read_file(dir + "/demo/" + stages[i].key + ".json"));
      results[lanes - 1][stages[i].key] = outcomes[i].json;
    }
    // Longest first: movers starts before pointing although the table lists it second.
    const auto log = progress.str();
    EXPECT_LT(log.find("[demo] start movers"), log.find("[demo] start pointing")) << log;
    EXPECT_NE(log.find("[demo] postures done in"), std::string::npos) << log;
    // The child's own progress lines went to its log, not to the demo's output.
    EXPECT_NE(read_file(dir + "/demo/movers.log").find("[movers] robot time"), std::string::npos);
    EXPECT_EQ(log.find("robot time 0 s"), std::string::npos) << log;
  }
  EXPECT_EQ(texts[0], texts[1]);
  EXPECT_EQ(results[0], results[1]);
  EXPECT_TRUE(results[0]["movers"].contains("precision"));
}

TEST(DemoRunner, AFailingChildFailsOnlyItsStage) {
  const auto dir = scratch("failing");
  std::vector<ChildStage> stages{stand_in("pointing", 1, dir)};
  stages.push_back({"no such", "an unknown experiment", {"experiment", "no-such-experiment", "--json"}, 9});
  stages.push_back({"not json", "prints the list, not JSON", {"experiment", "--list"}, 9});
  std::ostringstream out;
  EXPECT_EQ(run_demo(cog_binary(), stages, 2, dir + "/demo", false, out), 1);
  const auto text = out.str();
  const auto summary = text.substr(text.find("chapter-7 curriculum summary"));
  EXPECT_NE(row(summary, "no such").find("FAILED: exit status 1; log " + dir + "/demo/no-such.log"), std::string::npos)
      << summary;
  EXPECT_NE(row(summary, "not json").find("FAILED: exit status 0 but its output is not a JSON object"), std::string::npos)
      << summary;
  EXPECT_NE(read_file(dir + "/demo/no-such.log").find("no-such-experiment"), std::string::npos);
  EXPECT_NE(row(summary, "pointing").find(" kinematic "), std::string::npos) << summary;
  EXPECT_EQ(row(summary, "pointing").find("FAILED"), std::string::npos) << summary;
  // Table order in the summary, whatever the finishing order (the failures end first).
  EXPECT_LT(summary.find("  pointing "), summary.find("  no such "));
  EXPECT_LT(summary.find("  no such "), summary.find("  not json "));
}

TEST(DemoRunner, ABadJobsCountIsAnErrorBeforeAnyStageStarts) {
  const auto dir = scratch("jobs");
  std::vector<ChildStage> demos;
  for (const char* jobs : {"0", "-1", "two"})
    demos.push_back({std::string("jobs ") + jobs, "cog demo --jobs " + std::string(jobs),
                     {"demo", "--jobs", jobs, "--out", dir + "/out", "--db", dir + "/db"}, 1});
  std::ostringstream progress;
  const auto outcomes = run_child_stages(cog_binary(), demos, 2, dir + "/demo", progress);
  const char* says[] = {"--jobs must be at least 1, got 0", "--jobs must be at least 1, got -1",
                        "--jobs expects an integer, got 'two'"};
  for (std::size_t i = 0; i < demos.size(); ++i) {
    EXPECT_FALSE(outcomes[i].ok);
    EXPECT_EQ(outcomes[i].json.value("failed", ""), "exit status 1");
    const auto stem = dir + "/demo/" + stage_file_stem(demos[i].key);
    EXPECT_NE(read_file(stem + ".log").find(says[i]), std::string::npos) << read_file(stem + ".log");
    EXPECT_EQ(read_file(stem + ".json"), "");  // nothing started: not even the demo's first line
  }
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

}  // namespace
}  // namespace cog::apps
