#include "devices/skybox.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "devices/cog_sim.hpp"

namespace cog::devices {
namespace {

const SkyboxTexture& room() {
  static const SkyboxTexture t = [] {
    auto sim = make_cog_sim(CogSimParams{});
    return skybox_of(sim->model.get());
  }();
  return t;
}

// Texel (i, j) of a face, channel c.
int texel(const SkyboxTexture& t, int face, int i, int j, int c) {
  return t.rgb[3 * (face * t.width * t.width + j * t.width + i) + c];
}

TEST(Skybox, TheRoomHasAGradientSkyboxLightAbove) {
  const auto& t = room();
  ASSERT_EQ(t.width, 32);
  ASSERT_EQ(t.rgb.size(), 3u * 6 * 32 * 32);
  EXPECT_EQ(t.by_sine.size(), static_cast<std::size_t>(SkyboxTexture::kSineSteps));  // elevation alone
  const float up[3] = {0, 0, 1}, down[3] = {0, 0, -1}, ahead[3] = {1, 0, 0};
  EXPECT_GT(skybox_colour(t, up)[0], skybox_colour(t, ahead)[0]);
  EXPECT_GT(skybox_colour(t, ahead)[0], skybox_colour(t, down)[0]);
}

// At a face's centre the lookup is the mean of its four middle texels: world up is the
// cube's +Y face (2), down its -Y face (3), world +x its +X face (0).
TEST(Skybox, AFacesCentreIsTheMeanOfItsMiddleTexels) {
  const auto& t = room();
  const float up[3] = {0, 0, 1}, down[3] = {0, 0, -1}, ahead[3] = {1, 0, 0};
  const std::pair<const float*, int> cases[] = {{up, 2}, {down, 3}, {ahead, 0}};
  for (const auto& [d, face] : cases)
    for (int c = 0; c < 3; ++c) {
      const double mean = 0.25 * (texel(t, face, 15, 15, c) + texel(t, face, 16, 15, c) + texel(t, face, 15, 16, c) +
                                  texel(t, face, 16, 16, c));
      EXPECT_NEAR(skybox_colour(t, d)[c], mean, 0.51) << "face " << face;
    }
  const float longer[3] = {0, 0, 7};  // any length
  EXPECT_EQ(skybox_colour(t, longer), skybox_colour(t, up));
}

TEST(Skybox, PaintsOnlyWhereNothingWasDrawn) {
  const auto& t = room();
  mjvGLCamera cam{};
  cam.forward[0] = 1, cam.up[2] = 1;  // looking along +x, level
  cam.frustum_near = 0.01f, cam.frustum_bottom = -0.01f, cam.frustum_top = 0.01f;
  std::vector<std::uint8_t> rgba(4 * 8 * 8, 0);
  for (int k = 0; k < 4; ++k) rgba[4 * 9 + k] = 200;  // pixel (1, 1) was drawn
  paint_skybox(t, cam, 8, 8, rgba.data());
  EXPECT_EQ(rgba[4 * 9], 200);
  // Pixel (4, 4)'s ray: 0.01 forward (+x), its centre 0.00125 right (-y) and up (+z).
  const float ray[3] = {0.01f, -0.00125f, 0.00125f};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgba[4 * (4 * 8 + 4) + c], skybox_colour(t, ray)[c], 2);
  EXPECT_GT(rgba[4 * (7 * 8 + 4)], rgba[4 * (0 * 8 + 4)]);  // the top row (last) lighter than the bottom
}

}  // namespace
}  // namespace cog::devices
