#include "pamet/figures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

TriggerModel one_d() {
  TriggerModel m;
  m.stimulus = "s";
  m.actor = "_PCA/0x1";
  m.axes = {false, true};
  m.area = {0.0, 0.5};
  m.stimulus_g = {{1.0}, {0.25}};
  m.background_g = {{0.0}, {1.0}};
  m.p_t = 0.5;
  return m;
}

TEST(Figures, TriggerBoundariesByHand) {
  // log ratio = ln 2 − 2(s − 1)² + s²/2 = 0  ⇔  1.5s² − 4s + (2 − ln 2) = 0.
  const double c = 2 - std::log(2.0), disc = std::sqrt(16 - 6 * c);
  const auto b = trigger_boundaries(one_d(), 1, -3, 5);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_NEAR(b[0], (4 - disc) / 3, 1e-9);
  EXPECT_NEAR(b[1], (4 + disc) / 3, 1e-9);
  EXPECT_THROW(trigger_boundaries(one_d(), 0, -3, 5), InputError);  // axis not claimed
  EXPECT_THROW(trigger_boundaries(one_d(), 1, 5, -3), InputError);
  // A stimulus broader than its background (σ_T 0.2, σ_F 0.1, means 0.7 and 0.4): raw, two
  // boundaries (the tail below the background fires too); bounded, one at s = 0.55
  // (trigger_model_test's BoundedCriterionClosesTheFiringRegion).
  auto broad = one_d();
  broad.stimulus_g = {{0.7}, {0.04}};
  broad.background_g = {{0.4}, {0.01}};
  EXPECT_EQ(trigger_boundaries(broad, 1, -3, 5).size(), 2u);
  const auto one = trigger_boundaries(broad, 1, -3, 5, true);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0], 0.55, 1e-9);
}

TEST(Figures, ChartsRender) {
  const auto svg = trigger_figure(one_d(), 1, -3, 5, "outer finger").render();
  EXPECT_NE(svg.find("P(T|s)"), std::string::npos);
  EXPECT_NE(svg.find("boundary"), std::string::npos);
  const auto cdf = cdf_figure("thumb", {0, 1}, {0.5, 1}).render();
  EXPECT_NE(cdf.find("area 0.25"), std::string::npos);
  EXPECT_THROW(cdf_figure("x", {}, {1}), InputError);

  MoverModellerParams p;
  p.dt = 1;
  p.smooth_half = 0;
  p.drop_tail = 0;
  const MoverEpisode e{{{0, 0}, {1, 1}, {3, 0}, {6, 1}}, {1, 1, 2, 3}};
  const MoverModel m{"E+", "STATE.arm", {1.0, 0.0}, {1.0, 0.095}, {true, false}};
  const auto fit = mover_fit_figure(p, {e}, m, {0, 1}, {"elbow", "thumb"}).render();
  EXPECT_NE(fit.find("elbow fit, R²=1"), std::string::npos);
  EXPECT_NE(fit.find("thumb fit, R²=0.095"), std::string::npos);

  ActionModel a;
  a.state = "STATE.hand";
  a.axes = {true, true};
  a.area = {0.3, 0.3};
  a.rewarded = {{0.1, -0.4}, {0.01, 0.04}};
  a.unrewarded = {{0, 0}, {1, 1}};
  EXPECT_NE(action_models_figure({a}, 0, 1, "paddle", "thumb").render().find("<ellipse"), std::string::npos);
  a.axes = {true, false};
  a.area = {0.3, 0.0};
  a.rewarded = {{0.1}, {0.01}};
  a.unrewarded = {{0}, {1}};
  EXPECT_THROW(action_models_figure({a}, 0, 1, "paddle", "thumb"), InputError);
}

}  // namespace
}  // namespace cog::pamet
