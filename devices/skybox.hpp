#pragma once
// The room's skybox painted by the CPU. MuJoCo draws the skybox as a cylinder around the
// camera, textured by OpenGL's cube-map lookup along each pixel's ray; on llvmpipe that
// lookup was half the cost of a 128x128 frame (3.9 M instructions a frame with it, 1.9 M
// without). Painting the pixels nothing else covered with the same lookup on the model's
// own texture, through a table by elevation, costs a third of that. No OpenGL here.
#include <array>
#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

namespace cog::devices {

/// A model's skybox: MuJoCo's cube texture, six width x width RGB faces in OpenGL's
/// order (+X, -X, +Y, -Y, +Z, -Z), rows as uploaded (first row at t = 0).
struct SkyboxTexture {
  int width = 0;  ///< 0: the model has no skybox
  std::vector<std::uint8_t> rgb;
  /// When the texture's colour depends on a ray's elevation alone (MuJoCo's builtin
  /// gradient), its colour by the sine of the elevation, -1..1 in kSineSteps equal steps:
  /// the mean of the lookups all round, from which none differs by more than 2 per
  /// channel (checked when it is made; the faces' seams make the difference); else empty.
  std::vector<std::array<std::uint8_t, 3>> by_sine;
  static constexpr int kSineSteps = 2048;
};

/// The model's first skybox texture (the one MuJoCo draws), or width 0 when it has none
/// (or one whose faces are not square).
SkyboxTexture skybox_of(const mjModel* m);

/// The skybox's colour along world direction d (not zero; any length): OpenGL's
/// bilinear cube-map lookup, clamped at the faces' edges, at cube coordinates
/// (d.x, d.z, -d.y), the texture coordinates MuJoCo generates for its skybox.
std::array<std::uint8_t, 3> skybox_colour(const SkyboxTexture& t, const float d[3]);

/// Paints the skybox seen by camera `cam` (MuJoCo's mono camera of the scene drawn) into
/// the pixels of a width x height RGBA image where nothing was drawn (alpha 0: MuJoCo
/// clears to 0 0 0 0, and opaque geoms leave alpha 1); rows bottom to top, as OpenGL
/// reads them. Uses t.by_sine when there is one (a third of the exact lookup's cost; the
/// colour then differs from MuJoCo's by 1 in a tenth of the sky's bytes). Needs t.width > 0.
void paint_skybox(const SkyboxTexture& t, const mjvGLCamera& cam, int width, int height, std::uint8_t* rgba);

}  // namespace cog::devices
