#include "pamet/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

TEST(Stats, MeanAndVarianceByHand) {
  EXPECT_DOUBLE_EQ(mean({1, 2, 3, 6}), 3.0);
  EXPECT_DOUBLE_EQ(variance({1, 2, 3, 6}), 3.5);  // (4 + 1 + 0 + 9) / 4
}

TEST(Stats, MomentsRefuseBadInput) {
  EXPECT_THROW(mean({}), InputError);
  EXPECT_THROW(mean({1.0, NAN}), InputError);
  EXPECT_THROW(variance({INFINITY}), InputError);
}

TEST(Stats, CorrelationByHand) {
  // a = (1, 2, 3), b = (2, 4, 7): centred (−1, 0, 1) and (−7/3, −1/3, 8/3);
  // Σab = 5, Σa² = 2, Σb² = 114/9 → r = 5/√(228/9) = 15/√228.
  EXPECT_NEAR(correlation({1, 2, 3}, {2, 4, 7}), 15 / std::sqrt(228.0), 1e-12);
  EXPECT_NEAR(correlation({1, 2, 3}, {3, 2, 1}), -1.0, 1e-12);
  EXPECT_EQ(correlation({1, 2, 3}, {5, 5, 5}), 0.0);
  EXPECT_THROW(correlation({1, 2}, {1, 2, 3}), InputError);
  EXPECT_THROW(correlation({1}, {1}), InputError);
  EXPECT_THROW(correlation({1, NAN}, {1, 2}), InputError);
}

TEST(Stats, GaussianLogPdfByHand) {
  const DiagGaussian g1{{0.0}, {1.0}};
  EXPECT_NEAR(log_pdf(g1, {0.0}), -0.9189385332046727, 1e-12);  // −½ln(2π)
  const DiagGaussian g2{{1.0, 2.0}, {4.0, 0.25}};
  // −½(2 ln 2π + ln 4 + ln ¼ + (3−1)²/4 + 0)
  EXPECT_NEAR(log_pdf(g2, {3.0, 2.0}), -2.3378770664093453, 1e-12);
  EXPECT_NEAR(pdf(g2, {3.0, 2.0}), std::exp(-2.3378770664093453), 1e-12);
  EXPECT_THROW(log_pdf(g2, {1.0}), InputError);
  EXPECT_THROW(log_pdf(g2, {1.0, NAN}), InputError);
  EXPECT_THROW(validate(DiagGaussian{{0.0}, {0.0}}, "g"), InputError);
  EXPECT_THROW(validate(DiagGaussian{{0.0}, {1.0, 2.0}}, "g"), InputError);
}

TEST(Stats, FitGaussianWithFloor) {
  const auto g = fit_gaussian({{1, 10}, {3, 10}}, 1e-3);
  EXPECT_DOUBLE_EQ(g.mean[0], 2.0);
  EXPECT_DOUBLE_EQ(g.mean[1], 10.0);
  EXPECT_DOUBLE_EQ(g.var[0], 1.0);
  EXPECT_DOUBLE_EQ(g.var[1], 1e-3);
  EXPECT_THROW(fit_gaussian({}, 1e-3), InputError);
  EXPECT_THROW(fit_gaussian({{1, 2}, {3}}, 1e-3), InputError);
  EXPECT_THROW(fit_gaussian({{1, NAN}}, 1e-3), InputError);
  EXPECT_THROW(fit_gaussian({{1}}, 0.0), InputError);
}

TEST(Stats, EmpiricalCdf) {
  EXPECT_DOUBLE_EQ(empirical_cdf({3, 1, 2}, 2.0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(empirical_cdf({3, 1, 2}, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(empirical_cdf({3, 1, 2}, 5.0), 1.0);
  EXPECT_THROW(empirical_cdf({}, 1.0), InputError);
}

TEST(Stats, CdfAreaByHand) {
  // T = {0, 1}, F = {0.5, 1} on [0, 1]: |½ − 0| over [0, ½), 0 over [½, 1) → 0.25.
  EXPECT_DOUBLE_EQ(cdf_area({0, 1}, {0.5, 1}), 0.25);
  EXPECT_DOUBLE_EQ(cdf_area({1, 0}, {1, 0.5}), 0.25);  // order does not matter
  EXPECT_DOUBLE_EQ(cdf_area({0, 0, 0}, {1, 1}), 1.0);  // disjoint
  EXPECT_DOUBLE_EQ(cdf_area({0.2, 0.4, 0.9}, {0.9, 0.4, 0.2}), 0.0);
  EXPECT_DOUBLE_EQ(cdf_area({5, 5}, {5}), 0.0);  // empty range
  // Normalisation: scaling the data does not change the area.
  EXPECT_DOUBLE_EQ(cdf_area({0, 10}, {5, 10}), 0.25);
  EXPECT_DOUBLE_EQ(ks_statistic({0, 1}, {0.5, 1}), 0.5);
  EXPECT_THROW(cdf_area({}, {1}), InputError);
  EXPECT_THROW(cdf_area({1}, {NAN}), InputError);
}

TEST(Stats, AxisRelevanceUsesThreshold) {
  const auto r = axis_relevance({{0, 3}, {1, 4}}, {{0.5, 3}, {1, 4}}, 0.1);
  ASSERT_EQ(r.area.size(), 2u);
  EXPECT_DOUBLE_EQ(r.area[0], 0.25);
  EXPECT_DOUBLE_EQ(r.area[1], 0.0);
  EXPECT_TRUE(r.relevant[0]);
  EXPECT_FALSE(r.relevant[1]);
  EXPECT_TRUE(r.any());
  EXPECT_FALSE(axis_relevance({{0, 3}, {1, 4}}, {{0.5, 3}, {1, 4}}, 0.3).any());
  EXPECT_THROW(axis_relevance({}, {{1}}, 0.1), InputError);
  EXPECT_THROW(axis_relevance({{1, 2}}, {{1}}, 0.1), InputError);
}

TEST(Stats, LowPassAndDifference) {
  EXPECT_EQ(low_pass_valid({1, 2, 3, 4, 5}, 1), (std::vector<double>{2, 3, 4}));
  EXPECT_TRUE(low_pass_valid({1, 2}, 1).empty());
  EXPECT_EQ(low_pass_same({1, 2, 3, 4, 5}, 1), (std::vector<double>{1.5, 2, 3, 4, 4.5}));
  EXPECT_EQ(difference({0, 1, 3}, 0.5), (std::vector<double>{2, 4}));
  EXPECT_THROW(difference({0, 1}, 0.0), InputError);
  EXPECT_THROW(low_pass_valid({0, NAN, 1}, 1), InputError);
}

}  // namespace
}  // namespace cog::pamet
