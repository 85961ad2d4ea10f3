// The fast reach experiment on the simulated Cog: the arm-to-gaze transform learned
// without labels through 50 % junk, then 20 reaches to the ball scored against the
// simulation's ground truth, beside the labelled baseline.
#include "pamet/reach.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "common/check.hpp"
#include "pamet/transform_noise.hpp"

namespace cog::pamet {
namespace {

std::string out_dir() {
  const char* b = std::getenv("COG_BINARY_DIR");
  return std::string(b ? b : ".") + "/experiments";
}

TEST(Reach, FastRunReachesTheBallWithoutLabels) {
  const auto j = run_reach(reach_params(true, 1), out_dir());
  SCOPED_TRACE(j.dump());
  EXPECT_EQ(j.at("converged_seeds").get<int>(), 1);
  EXPECT_TRUE(j.at("model").at("good_enough").get<bool>());
  EXPECT_NEAR(j.at("model").at("share").get<double>(), 1 - j.at("junk_realised").get<double>(), 0.1);
  EXPECT_GE(j.at("reach_success").get<double>(), 0.9);
  EXPECT_GT(j.at("reach_time_s").get<double>(), 0.0);
  EXPECT_LE(j.at("reach_time_s").get<double>(), 4.0);
  EXPECT_EQ(j.at("showings").get<int>(), 20);
  EXPECT_EQ(j.at("miss_cm").size(), 20u);
  EXPECT_TRUE(j.at("baseline").at("reach_success").is_number());
  EXPECT_TRUE(j.at("goals").at("met").get<bool>());
  for (const auto& f : j.at("figures")) EXPECT_TRUE(std::filesystem::exists(f.get<std::string>())) << f;
}

TEST(Reach, BadParamsAreRefused) {
  auto p = reach_params(true, 1);
  p.junk_share = 0.99;
  EXPECT_THROW(run_reach(p, out_dir()), InputError);
  p = reach_params(true, 1);
  p.recording.eye_point = false;  // pixels of one eye do not place the hand in depth
  EXPECT_THROW(run_reach(p, out_dir()), InputError);
  p = reach_params(true, 1);
  p.seeds.clear();
  EXPECT_THROW(run_reach(p, out_dir()), InputError);
  p = reach_params(true, 1);
  p.showings = 0;
  EXPECT_THROW(validate(p), InputError);
}

TEST(Reach, IsRegistered) {
  ExperimentRegistry reg;
  register_transform_experiments(reg);
  EXPECT_NO_THROW(reg.get("reach"));
}

}  // namespace
}  // namespace cog::pamet
