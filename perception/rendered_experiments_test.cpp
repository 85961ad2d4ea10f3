// The rendered perception experiments' fast variants, on the real MuJoCo scene (CogSim +
// Trainer + Renderer at 30 frames per robot second): the key criteria of each.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "perception/features.hpp"
#include "perception/rendered_experiments.hpp"

namespace cog::perception {
namespace {

ExperimentContext fast_ctx() {
  ExperimentContext c;
  c.fast = true;
  const char* b = std::getenv("COG_BINARY_DIR");
  c.out_dir = std::string(b ? b : ".") + "/experiments";
  return c;
}

TEST(RenderedExperiments, AttentionLandsOnThePersonAndOnTheHand) {
  const auto j = attention_experiment(fast_ctx());
  EXPECT_GT(j.at("fraction_on_person").get<double>(), 0.5) << j.dump();
  EXPECT_GT(j.at("fraction_on_hand").get<double>(), 0.5) << j.dump();
  // A frame of every filter and of the attention map, for each scene.
  for (const char* scene : {"person", "arm"}) {
    const auto& files = j.at(scene).at("figures");
    EXPECT_EQ(files.size(), 7u);
    for (const auto& f : files) EXPECT_TRUE(std::filesystem::exists(f.get<std::string>())) << f;
  }
}

// A fast run is 87 frames, three seconds of one carry: one seed's time on target swings
// by ±0.2 with any change to the rendered pixels, so the criterion is on three seeds' mean.
TEST(RenderedExperiments, TrackingHoldsTheToyMostOfTheTime) {
  double on_target = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    ExperimentContext c = fast_ctx();
    c.seed = seed;
    const auto j = tracking_experiment(c);
    EXPECT_GT(j.at("frames").get<long>(), 50) << j.dump();
    EXPECT_LT(j.at("rms_error_deg").get<double>(), 30.0) << j.dump();
    // time_on_target counts the ball's own image only; with the carrying hand it can only grow.
    EXPECT_GE(j.at("time_on_ball_or_hand").get<double>(), j.at("time_on_target").get<double>());
    EXPECT_TRUE(std::filesystem::exists(j.at("trace").get<std::string>()));
    on_target += j.at("time_on_target").get<double>() / 3;
  }
  EXPECT_GT(on_target, 0.5);
}

TEST(RenderedExperiments, TrackingIsDeterministic) {
  ExperimentContext c = fast_ctx();
  c.seed = 2;
  const auto a = tracking_experiment(c), b = tracking_experiment(c);
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(RenderedExperiments, FeaturesSeparateTheRedBallAndTheGreenTubeInRedAndGreen) {
  const auto j = features_experiment(fast_ctx());
  const auto red = j.at("red_ball").get<std::vector<double>>();
  const auto green = j.at("green_tube").get<std::vector<double>>();
  const auto bg = j.at("background").get<std::vector<double>>();
  ASSERT_EQ(red.size(), kFeatureCount);
  ASSERT_EQ(green.size(), kFeatureCount);
  ASSERT_EQ(bg.size(), kFeatureCount);
  EXPECT_GT(red[0] - green[0], 0.4) << j.dump();  // R
  EXPECT_GT(green[1] - red[1], 0.4) << j.dump();  // G
  EXPECT_GT(red[0], red[1] + 0.4);
  EXPECT_GT(green[1], green[0] + 0.3);
  // Both toys are vivid, the grey background is not.
  EXPECT_GT(red[3], 0.3);
  EXPECT_GT(green[3], 0.3);
  EXPECT_LT(bg[3], 0.1);
}

TEST(RenderedExperiments, LesioningVividnessSendsTheGazeUp) {
  const auto j = lesion_color_experiment(fast_ctx());
  EXPECT_GT(j.at("mean_tilt_deg_lesioned").get<double>(), j.at("mean_tilt_deg_intact").get<double>() + 10.0)
      << j.dump();
}

TEST(RenderedExperiments, AreRegistered) {
  ExperimentRegistry reg;
  register_perception_experiments(reg);
  for (const char* n : {"attention", "tracking", "features", "lesion-color"}) EXPECT_NO_THROW(reg.get(n)) << n;
}

}  // namespace
}  // namespace cog::perception
