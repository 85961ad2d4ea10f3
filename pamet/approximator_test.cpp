#include "pamet/approximator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

SampleSet cosine(int n) {
  SampleSet s;
  for (int i = 0; i < n; ++i) {
    const double th = -1.5 + 3.0 * i / (n - 1);
    add_sample(s, {th}, {2 * std::cos(th), std::sin(th)});
  }
  return s;
}

KinematicApprox unit_circle() {
  // One joint about z, a unit link along x, seen as a point: (cos θ, sin θ, 0).
  KinematicParams p;
  p.axes = {{0, 0, 1}};
  p.output = KinematicOutput::kPoint;
  return make_kinematic_approx(p);
}

TEST(Approximator, OneInterfaceOverThree) {
  const auto s = cosine(61);
  const std::vector<double> w(s.size(), 1.0);
  MemoryParams mp;
  mp.sigma = 0.05;
  std::vector<Approximator> all{make_memory_approx(mp), make_loose_approx(LooseParams{}), unit_circle()};
  EXPECT_EQ(kind_name(all[0]), "memory");
  EXPECT_EQ(kind_name(all[1]), "loose");
  EXPECT_EQ(kind_name(all[2]), "kinematic");
  for (auto& a : all) {
    EXPECT_FALSE(is_fitted(a));
    EXPECT_THROW(predict(a, {0.0}), InputError) << kind_name(a);
  }
  for (std::size_t k = 0; k < 2; ++k) {
    fit(all[k], s, w);
    EXPECT_EQ(input_dim(all[k]), 1u);
    EXPECT_EQ(output_dim(all[k]), 2u);
    const auto y = predict(all[k], {0.4});
    EXPECT_NEAR(y[0], 2 * std::cos(0.4), 0.01) << kind_name(all[k]);
    EXPECT_NEAR(y[1], std::sin(0.4), 0.01) << kind_name(all[k]);
    const auto j = jacobian(all[k], {0.4});
    EXPECT_NEAR(j[0], -2 * std::sin(0.4), 0.05) << kind_name(all[k]);
    EXPECT_NEAR(j[1], std::cos(0.4), 0.05) << kind_name(all[k]);
  }
  // The kinematic chain: a circle's points.
  SampleSet c;
  for (int i = 0; i < 40; ++i) add_sample(c, {0.1 * i}, {std::cos(0.1 * i), std::sin(0.1 * i), 0.0});
  fit(all[2], c, std::vector<double>(c.size(), 1.0));
  EXPECT_EQ(output_dim(all[2]), 3u);
  EXPECT_NEAR(predict(all[2], {2.0})[0], std::cos(2.0), 1e-6);
  EXPECT_NEAR(jacobian(all[2], {2.0})[1], std::cos(2.0), 1e-6);
}

TEST(Approximator, PredictAllLeavesEachOutForTheMemoryModel) {
  SampleSet s;
  add_sample(s, {0.0}, {0.0});
  add_sample(s, {1.0}, {10.0});
  add_sample(s, {2.0}, {20.0});
  MemoryParams mp;
  mp.sigma = 1;
  Approximator m = make_memory_approx(mp);
  fit(m, s, {1, 1, 1});
  EXPECT_NEAR(predict_all(m, s)[1], 10.0, 1e-12);  // left out: its neighbours' mean
  SampleSet other = s;
  other.y[1] = 11;  // not the fitted set: plain predictions, which include the sample
  EXPECT_NEAR(predict_all(m, other)[1], predict(m, {1.0})[0], 1e-12);
  Approximator l = make_loose_approx(LooseParams{});
  fit(l, s, {1, 1, 1});
  EXPECT_NEAR(predict_all(l, s)[2], predict(l, {2.0})[0], 1e-12);
  EXPECT_THROW(predict_all(l, SampleSet{}), InputError);
}

}  // namespace
}  // namespace cog::pamet
