// A life through real `cog` processes (cog life, apps/life_cmd.cpp): each lesson and each
// retention test is a new `cog scenario run` restoring the checkpoint the previous one
// left and ended by SIGKILL after its own (cog life fails unless every one of them was
// still waiting for the cut). Same seed, same life, bit for bit.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/process.hpp"

namespace cog::testing {
namespace {

namespace fs = std::filesystem;

std::string source(const std::string& rel) { return source_path(rel); }

fs::path scratch(const std::string& name) {
  const char* b = std::getenv("COG_BINARY_DIR");
  auto d = fs::path(b ? b : fs::temp_directory_path().string()) / "scratch" / (name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

nlohmann::json life(const fs::path& out, long seed) {
  auto r = run_cog({"life", source("tests/lessons/hand.life.textproto"), "--seed", std::to_string(seed), "--fast", "--json",
                    "--out", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_TRUE(j.is_object()) << r.out;
  return j;
}

// What must be equal run to run: everything but where the files went.
nlohmann::json results(const nlohmann::json& life) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& l : life["lessons"])
    out.push_back({l["skill"], l["robot_time_s"], l["retention_end_s"], l["rewards"], l["learned"], l["lesson"], l["retention"]});
  return out;
}

TEST(LifeProcess, KeepsWhatItLearnedAcrossPowerCyclesAndRepeatsBitForBit) {
  const auto dir = scratch("life");
  const auto a = life(dir / "a", 2);
  ASSERT_EQ(a["lessons"].size(), 2u);
  EXPECT_TRUE(a["pass"].get<bool>()) << a.dump(1);
  const auto& first = a["lessons"][0];
  const auto& second = a["lessons"][1];
  // Robot time goes on across the cuts; the second lesson learned nothing new (no movers
  // re-discovered, the same actor and trigger), and still points on a tap.
  EXPECT_GT(first["retention_end_s"].get<double>(), first["robot_time_s"].get<double>());
  EXPECT_GT(second["robot_time_s"].get<double>(), first["retention_end_s"].get<double>() + 600);
  EXPECT_EQ(second["learned"]["mover_models"], first["learned"]["mover_models"]);
  EXPECT_EQ(second["learned"]["actors"], first["learned"]["actors"]);
  EXPECT_GE(second["learned"]["triggers"].get<int>(), 1);
  EXPECT_GE(second["lesson"]["measurements"]["hit_rate"].get<double>(), 0.95);
  ASSERT_EQ(second["retention"].size(), 2u);  // pointing and point-again, both retested
  for (const auto& row : second["retention"]) EXPECT_TRUE(row["pass"].get<bool>()) << row.dump();
  // One checkpoint per process: two lessons, two retention tests.
  const auto ls = run_cog({"checkpoint", "ls", "--db", (dir / "a" / "db").string()});
  EXPECT_EQ(std::count(ls.out.begin(), ls.out.end(), '\n'), 4) << ls.out;

  const auto b = life(dir / "b", 2);
  EXPECT_EQ(results(a).dump(), results(b).dump());
}

TEST(LifeProcess, APowerCutNeedsACheckpointAndRefusesABadLife) {
  auto r = run_cog({"scenario", "run", source("scenarios/pointing.textproto"), "--power-cut", "--json"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--power-cut"), std::string::npos) << r.err;
  const auto dir = scratch("life_bad");
  const auto bad = (dir / "bad.life.textproto").string();
  std::ofstream(bad) << "name: \"bad\"\nlessons { scenario: \"" << source("scenarios/pointing.textproto")
                     << "\" test_from: \"nap\" }\n";
  r = run_cog({"life", bad, "--out", (dir / "out").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("test_from 'nap'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cog::testing
