#pragma once
// Offscreen rendering of CogSim's eye cameras at 128x128 through EGL on Mesa's
// surfaceless platform (no display, no GPU needed; llvmpipe does the work).
// Threading: an OpenGL context is bound to one thread. Make one Renderer per thread
// that renders, and use it only on the thread that built it (it re-binds its own
// context on each call, so several renderers may share one thread). The CogSim it
// reads must not be stepped during a render call. A CameraView needs no context: take
// it on the sim's thread, draw it on the renderer's (render_thread.hpp does both).
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "devices/cog_sim.hpp"
#include "devices/image.hpp"

namespace cog::devices {

/// Thrown when EGL or OpenGL cannot be set up (the message carries the EGL error).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Camera frame rate of the simulated framegrabbers (frames per robot-second).
inline constexpr double kFramesPerSecond = 30.0;

/// Has Mesa's llvmpipe rasterise on the thread that draws rather than on a pool of
/// threads of its own (LP_NUM_THREADS=0), unless the environment already sets
/// LP_NUM_THREADS. It sets an environment variable: call it at the start of main, before
/// any other thread or Renderer exists. A 128x128 frame gains nothing from llvmpipe's
/// pool, and without it the world's RenderThread keeps all of the drawing on one core
/// and leaves the other to the physics.
void rasterise_on_the_drawing_thread();

/// Number of the camera frame due at robot time t (s) at fps frames per robot-second:
/// floor(t * fps) (with 1e-9 slack for summed timesteps). The caller renders each camera
/// when this number changes. t must be >= 0 and fps > 0 (else cog::InputError).
long frame_index(double t, double fps = kFramesPerSecond);

/// Pinhole projection of a world point into a camera of the sim at its current pose.
struct PixelProjection {
  double x = 0;        ///< column (pixels from the left; pixel i's centre is at i)
  double y = 0;        ///< row (pixels from the top; pixel j's centre is at j)
  double depth = 0;    ///< distance along the camera's viewing axis (m); <= 0 behind
  bool in_view = false;  ///< in front of the camera and inside the image
};

/// Project a world point (m) into a named camera (one of kCameras), for an image of
/// kImageSize square, using the camera's fovy (square pixels). Unknown cameras throw.
PixelProjection project_point(const CogSim& sim, std::string_view camera, const std::array<double, 3>& world);

/// One camera's view of a sim at one moment: MuJoCo's abstract scene (mjvScene), what a
/// Renderer draws. Taking a view needs no OpenGL, so the thread that steps the physics can
/// take it and a renderer on another thread draw it while the physics runs on.
class CameraView {
 public:
  /// An empty view for sim's model (room for 2000 geoms).
  explicit CameraView(const CogSim& sim);
  ~CameraView();
  CameraView(const CameraView&) = delete;
  CameraView& operator=(const CameraView&) = delete;

  /// Takes camera's view (one of kCameras, else cog::InputError) of the sim as it is now,
  /// leaving out (cut) the geoms that lie wholly outside the camera's field of view (a
  /// bounding sphere beyond one of the frustum's four sides or behind the camera): they
  /// cannot colour a pixel, and llvmpipe would transform and clip all their triangles.
  void take(const CogSim& sim, std::string_view camera, bool cut = true);
  /// Geoms in the view (after the cut) and geoms MuJoCo's scene held before it.
  int geoms() const;
  int geoms_before_cut() const { return geoms_before_cut_; }

 private:
  friend class Renderer;
  struct Impl;
  Impl* impl_;
  int geoms_before_cut_ = 0;
};

/// An offscreen renderer for one CogSim model (see the threading note above).
class Renderer {
 public:
  /// Build the EGL context (desktop OpenGL, surfaceless) and MuJoCo's render context for
  /// sim's model, whose offscreen buffer must be 128x128. Throws RenderError on failure.
  explicit Renderer(const CogSim& sim);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Render camera (one of kCameras) at the sim's current state: 128x128 RGB, top row
  /// first. Unknown camera names throw cog::InputError.
  Image render(const CogSim& sim, std::string_view camera);
  /// As render(), writing into `out` (reusing its storage).
  void render_into(const CogSim& sim, std::string_view camera, Image& out);
  /// Draws a view taken from a sim of this renderer's model (else cog::InputError) into
  /// `out`: 128x128 RGB, top row first. Uses only the view (and its scratch), never the sim.
  void draw(CameraView& view, Image& out);

  /// Whether the skybox is painted by the CPU along each background pixel's ray (on by
  /// default; skybox.hpp) or drawn by MuJoCo (off: its cube-map lookup costs llvmpipe half
  /// a frame). Frames with a transparent geom in view always get MuJoCo's.
  void set_paint_skybox(bool on);

  /// The OpenGL renderer string (e.g. "llvmpipe (LLVM ...)").
  const std::string& gl_renderer() const { return gl_renderer_; }

 private:
  struct Impl;
  Impl* impl_;
  std::string gl_renderer_;
  CameraView view_;  // render_into's
};

}  // namespace cog::devices
