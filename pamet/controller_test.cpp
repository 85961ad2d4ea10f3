#include "pamet/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

MoverModel model(std::string mover, std::string state, std::vector<double> m) {
  MoverModel x{std::move(mover), std::move(state), m, std::vector<double>(m.size(), 0.0),
               std::vector<bool>(m.size(), false)};
  for (std::size_t k = 0; k < m.size(); ++k)
    if (m[k] != 0) { x.axes[k] = true; x.r2[k] = 0.9; }
  return x;
}

TEST(Controller, GroupsByOverlappingAxes) {
  const std::vector<MoverModel> ms{model("a", "arm", {1, 1, 0, 0, 0}), model("b", "arm", {0, 0, 0, 0, 2}),
                                   model("c", "arm", {0, 1, 1, 0, 0}), model("d", "hand", {1, 0, 0, 0, 0}),
                                   model("e", "arm", {0, 0, 1, 0, 0})};
  const auto g = group_mover_models(ms);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0], (std::vector<std::size_t>{0, 2, 4}));  // a–c share axis 1, c–e axis 2
  EXPECT_EQ(g[1], (std::vector<std::size_t>{1}));
  EXPECT_EQ(g[2], (std::vector<std::size_t>{3}));  // other state
}

TEST(Controller, PicksLargestCosineByHand) {
  const auto c = make_controller({model("m1", "s", {1, 0}), model("m2", "s", {1, 1})});
  EXPECT_EQ(c.axes, (std::vector<bool>{true, true}));
  // V = (0, 2): cos₁ = 0, cos₂ = 2/(2√2) → m2 with A = V·V_m/|V_m|² = 2/2 = 1.
  auto ch = control(c, {0, 2});
  EXPECT_EQ(ch.mover, 1);
  EXPECT_NEAR(ch.activation, 1.0, 1e-12);
  EXPECT_NEAR(ch.cosine, std::sqrt(0.5), 1e-12);
  // V = (3, 0.5): cos₁ = 3/√9.25 = 0.986, cos₂ = 3.5/(√9.25·√2) = 0.814 → m1, A = 3.
  ch = control(c, {3, 0.5});
  EXPECT_EQ(ch.mover, 0);
  EXPECT_NEAR(ch.activation, 3.0, 1e-12);
  // V = (−1, 0): bidirectional → m1 with A = −1.
  ch = control(c, {-1, 0});
  EXPECT_EQ(ch.mover, 0);
  EXPECT_NEAR(ch.activation, -1.0, 1e-12);
  auto one_way = c;
  one_way.bidirectional = false;  // best signed cosine is −1/√2 ≤ 0: nothing sent
  EXPECT_EQ(control(one_way, {-1, 0}).mover, -1);
  EXPECT_EQ(control(c, {0, 0}).mover, -1);
}

TEST(Controller, IgnoresUncontrolledAxes) {
  const auto c = make_controller({model("m1", "s", {2, 0, 0})});
  const auto ch = control(c, {1, 100, -7});
  EXPECT_EQ(ch.mover, 0);
  EXPECT_NEAR(ch.activation, 0.5, 1e-12);  // (1·2)/4
  EXPECT_NEAR(ch.cosine, 1.0, 1e-12);
}

TEST(Controller, BadInputRefused) {
  EXPECT_THROW(make_controller({}), InputError);
  EXPECT_THROW(make_controller({model("a", "s1", {1}), model("b", "s2", {1})}), InputError);
  EXPECT_THROW(make_controller({model("a", "s", {1}), model("b", "s", {1, 0})}), InputError);
  const auto c = make_controller({model("m1", "s", {1, 0})});
  EXPECT_THROW(control(c, {1}), InputError);
  EXPECT_THROW(control(c, {1, NAN}), InputError);
}

}  // namespace
}  // namespace cog::pamet
