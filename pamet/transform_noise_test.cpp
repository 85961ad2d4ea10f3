// The fast transform-noise experiment (Figs. 7-21, 7-22) on recordings from the simulated
// Cog: the goals for the best approximator, the keys the checks read, the figures.
#include "pamet/transform_noise.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

std::string out_dir() {
  const char* b = std::getenv("COG_BINARY_DIR");
  return std::string(b ? b : ".") + "/experiments";
}

TEST(TransformNoise, FastRunMeetsTheGoals) {
  const auto j = run_transform_noise(transform_noise_params(true, 1), out_dir());
  SCOPED_TRACE(j.dump());
  for (const char* n : {"memory", "loose", "kinematic"}) {
    const auto& a = j.at("approximators").at(n);
    EXPECT_TRUE(a.at("rms_px").is_number()) << n;
    EXPECT_TRUE(a.at("corr_at_80").is_number()) << n;
    EXPECT_EQ(a.at("curves").at("em").at("rms_px").size(), 2u) << n;
    EXPECT_EQ(a.at("curves").at("plain").at("corr").size(), 2u) << n;
  }
  // The goals, on data the models were not fitted on.
  EXPECT_LE(j.at("best").at("rms_px").get<double>(), 5.0);
  EXPECT_GE(j.at("best").at("corr_at_80").get<double>(), 0.9);
  EXPECT_TRUE(j.at("goals").at("met").get<bool>());
  // The tight model locks on through 80 % junk where plain regression on the same data cannot.
  const auto& k = j.at("approximators").at("kinematic");
  EXPECT_LT(k.at("plain_corr_at_80").get<double>(), k.at("corr_at_80").get<double>() - 0.2);
  EXPECT_NEAR(k.at("curves").at("em").at("share").at(1).get<double>(), 0.2, 0.05);
  EXPECT_GT(k.at("curves").at("em").at("label_accuracy").at(1).get<double>(), 0.9);
  EXPECT_EQ(k.at("curves").at("em").at("good_enough").at(1).get<int>(), j.at("folds_evaluated").get<int>());
  for (const auto& f : j.at("figures")) EXPECT_TRUE(std::filesystem::exists(f.get<std::string>())) << f;
}

TEST(TransformNoise, RefusesJunkSharesWithoutTheMeasuredOnes) {
  auto p = transform_noise_params(true, 1);
  p.junk_shares = {0.0, 0.5};
  EXPECT_THROW(run_transform_noise(p, out_dir()), InputError);
}

TEST(TransformNoise, IsRegistered) {
  ExperimentRegistry reg;
  register_transform_experiments(reg);
  EXPECT_NO_THROW(reg.get("transform-noise"));
}

}  // namespace
}  // namespace cog::pamet
