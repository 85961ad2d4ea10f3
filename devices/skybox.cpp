#include "devices/skybox.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::devices {
namespace {

void normalise(float* v) {
  const float n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int k = 0; k < 3; ++k) v[k] /= n;
}

void cross(float* out, const float* a, const float* b) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// OpenGL's bilinear cube-map lookup (see skybox_colour) into out[0..2].
inline void look_up(const SkyboxTexture& t, const float d[3], std::uint8_t* out) {
  // OpenGL's face selection and face coordinates (the major axis and its sign).
  const float rx = d[0], ry = d[2], rz = -d[1];
  const float ax = std::fabs(rx), ay = std::fabs(ry), az = std::fabs(rz);
  int face;
  float sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = rx >= 0 ? 0 : 1, sc = rx >= 0 ? -rz : rz, tc = -ry, ma = ax;
  } else if (ay >= az) {
    face = ry >= 0 ? 2 : 3, sc = rx, tc = ry >= 0 ? rz : -rz, ma = ay;
  } else {
    face = rz >= 0 ? 4 : 5, sc = rz >= 0 ? rx : -rx, tc = -ry, ma = az;
  }
  const int w = t.width;
  const float h = 0.5f * w / ma;  // texel coordinates: u, v in [-0.5, w - 0.5]
  const float u = (sc + ma) * h - 0.5f, v = (tc + ma) * h - 0.5f;
  const int iu = static_cast<int>(u + 1.0f) - 1, iv = static_cast<int>(v + 1.0f) - 1;  // floor, for u, v >= -1
  const float a = u - iu, b = v - iv;
  const int i0 = std::max(iu, 0), i1 = std::min(iu + 1, w - 1), j0 = std::max(iv, 0), j1 = std::min(iv + 1, w - 1);
  const std::uint8_t* f = t.rgb.data() + 3 * face * w * w;
  const std::uint8_t *p00 = f + 3 * (j0 * w + i0), *p10 = f + 3 * (j0 * w + i1);
  const std::uint8_t *p01 = f + 3 * (j1 * w + i0), *p11 = f + 3 * (j1 * w + i1);
  const float w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
  for (int c = 0; c < 3; ++c)  // the weights sum to 1: the result stays in 0..255
    out[c] = static_cast<std::uint8_t>(w00 * p00[c] + w10 * p10[c] + w01 * p01[c] + w11 * p11[c] + 0.5f);
}

// The colour by the sine of the elevation, if the texture has one (see SkyboxTexture).
std::vector<std::array<std::uint8_t, 3>> colour_by_sine(const SkyboxTexture& t) {
  constexpr int kAzimuths = 97;
  std::vector<std::array<std::uint8_t, 3>> lut(SkyboxTexture::kSineSteps);
  std::array<std::array<std::uint8_t, 3>, kAzimuths> round{};
  for (int k = 0; k < SkyboxTexture::kSineSteps; ++k) {
    const float s = -1.0f + 2.0f * k / (SkyboxTexture::kSineSteps - 1), c = std::sqrt(std::max(0.0f, 1 - s * s));
    std::array<int, 3> sum{};
    for (int a = 0; a < kAzimuths; ++a) {
      const float az = 2.0f * static_cast<float>(M_PI) * a / kAzimuths;
      const float d[3] = {c * std::cos(az), c * std::sin(az), s};
      look_up(t, d, round[a].data());
      for (int ch = 0; ch < 3; ++ch) sum[ch] += round[a][ch];
    }
    for (int ch = 0; ch < 3; ++ch) lut[k][ch] = static_cast<std::uint8_t>((sum[ch] + kAzimuths / 2) / kAzimuths);
    for (const auto& x : round)
      for (int ch = 0; ch < 3; ++ch)
        if (std::abs(static_cast<int>(x[ch]) - lut[k][ch]) > 2) return {};
  }
  return lut;
}

}  // namespace

SkyboxTexture skybox_of(const mjModel* m) {
  SkyboxTexture t;
  for (int i = 0; i < m->ntex; ++i)
    if (m->tex_type[i] == mjTEXTURE_SKYBOX) {
      const int w = m->tex_width[i];
      if (m->tex_height[i] != 6 * w) return t;  // one face repeated: not handled here
      t.width = w;
      t.rgb.assign(m->tex_rgb + m->tex_adr[i], m->tex_rgb + m->tex_adr[i] + 3 * 6 * w * w);
      t.by_sine = colour_by_sine(t);
      return t;
    }
  return t;
}

std::array<std::uint8_t, 3> skybox_colour(const SkyboxTexture& t, const float d[3]) {
  COG_CHECK(t.width > 0, "skybox_colour: no skybox");
  std::array<std::uint8_t, 3> out{};
  look_up(t, d, out.data());
  return out;
}

void paint_skybox(const SkyboxTexture& t, const mjvGLCamera& cam, int width, int height, std::uint8_t* rgba) {
  COG_CHECK(t.width > 0 && width > 0 && height > 0, "paint_skybox: no skybox or no pixels");
  // The camera's frame as mjr_lookAt makes it, and the frustum as mjr_render sets it.
  float f[3] = {cam.forward[0], cam.forward[1], cam.forward[2]}, s[3], u[3];
  normalise(f);
  cross(s, f, cam.up);
  normalise(s);
  cross(u, s, f);
  normalise(u);
  const float half = 0.5f * static_cast<float>(width) / height * (cam.frustum_top - cam.frustum_bottom);
  const float dx = 2 * half / width, dy = (cam.frustum_top - cam.frustum_bottom) / height;
  const float steps = 0.5f * (SkyboxTexture::kSineSteps - 1);
  for (int j = 0; j < height; ++j) {
    const float y = cam.frustum_bottom + (j + 0.5f) * dy;
    for (int i = 0; i < width; ++i) {
      std::uint8_t* px = rgba + 4 * (j * width + i);
      if (px[3] != 0) continue;  // something was drawn there
      const float x = cam.frustum_center - half + (i + 0.5f) * dx;
      float d[3];
      for (int k = 0; k < 3; ++k) d[k] = f[k] * cam.frustum_near + s[k] * x + u[k] * y;
      if (t.by_sine.empty()) {
        look_up(t, d, px);
      } else {
        const float sine = d[2] / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const auto& c = t.by_sine[static_cast<std::size_t>((sine + 1.0f) * steps + 0.5f)];
        px[0] = c[0], px[1] = c[1], px[2] = c[2];
      }
    }
  }
}

}  // namespace cog::devices
