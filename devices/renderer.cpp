#include "devices/renderer.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>
#include <string>

#include "common/check.hpp"

namespace cog::devices {
namespace {

std::string egl_error(const char* what) {
  std::ostringstream os;
  os << what << " failed (EGL error 0x" << std::hex << eglGetError() << ")";
  return os.str();
}

// The surfaceless EGL display is shared by all renderers of the process; it is
// terminated when the last one goes.
std::mutex g_display_mutex;
int g_display_users = 0;
EGLDisplay g_display = EGL_NO_DISPLAY;

EGLDisplay acquire_display() {
  std::lock_guard<std::mutex> lock(g_display_mutex);
  if (g_display_users == 0) {
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) throw RenderError("EGL has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
    EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) throw RenderError(egl_error("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) throw RenderError(egl_error("eglInitialize"));
    const char* ext = eglQueryString(d, EGL_EXTENSIONS);
    if (!ext || !std::strstr(ext, "EGL_KHR_surfaceless_context")) {
      eglTerminate(d);
      throw RenderError("EGL display lacks EGL_KHR_surfaceless_context");
    }
    g_display = d;
  }
  ++g_display_users;
  return g_display;
}

void release_display() {
  std::lock_guard<std::mutex> lock(g_display_mutex);
  if (--g_display_users == 0) {
    eglTerminate(g_display);
    g_display = EGL_NO_DISPLAY;
  }
}

}  // namespace

long frame_index(double t, double fps) {
  COG_REQUIRE(std::isfinite(t) && t >= 0, "frame_index: time must be >= 0 s, got " << t);
  COG_REQUIRE(std::isfinite(fps) && fps > 0, "frame_index: fps must be > 0, got " << fps);
  return static_cast<long>(std::floor(t * fps + 1e-9));
}

PixelProjection project_point(const CogSim& sim, std::string_view camera, const std::array<double, 3>& p) {
  camera_index(camera);  // validates the name against the vocabulary
  const int cid = require_id(sim, mjOBJ_CAMERA, camera);
  const mjModel* m = sim.model.get();
  const double* c = sim.data->cam_xpos + 3 * cid;
  const double* R = sim.data->cam_xmat + 9 * cid;  // columns: camera x (right), y (up), z (back)
  const double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  const double vx = R[0] * d[0] + R[3] * d[1] + R[6] * d[2];
  const double vy = R[1] * d[0] + R[4] * d[1] + R[7] * d[2];
  const double vz = R[2] * d[0] + R[5] * d[1] + R[8] * d[2];
  PixelProjection out;
  out.depth = -vz;
  const double half = kImageSize / 2.0;
  const double f = half / std::tan(m->cam_fovy[cid] * M_PI / 360.0);
  if (out.depth > 0) {
    out.x = half - 0.5 + f * vx / out.depth;
    out.y = half - 0.5 - f * vy / out.depth;
    out.in_view = out.x >= -0.5 && out.x < kImageSize - 0.5 && out.y >= -0.5 && out.y < kImageSize - 0.5;
  }
  return out;
}

struct Renderer::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext rcontext;
  std::vector<std::uint8_t> buffer;
  bool scene_made = false, rcontext_made = false;

  void make_current() {
    if (eglGetCurrentContext() != context)
      if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        throw RenderError(egl_error("eglMakeCurrent"));
  }
  void destroy() {
    if (context != EGL_NO_CONTEXT) {
      make_current();
      if (rcontext_made) mjr_freeContext(&rcontext);
      if (scene_made) mjv_freeScene(&scene);
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, context);
      context = EGL_NO_CONTEXT;
    }
    if (display != EGL_NO_DISPLAY) {
      release_display();
      display = EGL_NO_DISPLAY;
    }
  }
};

Renderer::Renderer(const CogSim& sim) : impl_(new Impl) {
  const mjModel* m = sim.model.get();
  try {
    COG_REQUIRE(m->vis.global.offwidth == kImageSize && m->vis.global.offheight == kImageSize,
                "model's offscreen buffer must be " << kImageSize << "x" << kImageSize << ", is "
                                                  << m->vis.global.offwidth << "x" << m->vis.global.offheight);
    impl_->display = acquire_display();
    const EGLint config_attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                     EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER,
                                     // Surfaceless Mesa offers no window configs; we never
                                     // create a pbuffer, drawing goes to MuJoCo's FBO.
                                     EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(impl_->display, config_attribs, &config, 1, &n) || n < 1)
      throw RenderError(egl_error("eglChooseConfig (RGBA8, depth 24, stencil 8, desktop GL)"));
    if (!eglBindAPI(EGL_OPENGL_API)) throw RenderError(egl_error("eglBindAPI(EGL_OPENGL_API)"));
    impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, nullptr);
    if (impl_->context == EGL_NO_CONTEXT) throw RenderError(egl_error("eglCreateContext"));
    impl_->make_current();
    const auto* glr = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    gl_renderer_ = glr ? glr : "unknown";
    mjv_defaultScene(&impl_->scene);
    mjv_defaultOption(&impl_->option);
    mjv_defaultCamera(&impl_->camera);
    mjr_defaultContext(&impl_->rcontext);
    mjv_makeScene(m, &impl_->scene, 2000);
    impl_->scene_made = true;
    mjr_makeContext(m, &impl_->rcontext, mjFONTSCALE_100);
    impl_->rcontext_made = true;
    mjr_setBuffer(mjFB_OFFSCREEN, &impl_->rcontext);
    if (impl_->rcontext.currentBuffer != mjFB_OFFSCREEN) throw RenderError("MuJoCo could not select the offscreen buffer");
    impl_->camera.type = mjCAMERA_FIXED;
    impl_->buffer.resize(3 * kImageSize * kImageSize);
  } catch (...) {
    impl_->destroy();
    delete impl_;
    throw;
  }
}

Renderer::~Renderer() {
  impl_->destroy();
  delete impl_;
}

Image Renderer::render(const CogSim& sim, std::string_view camera) {
  Image out;
  render_into(sim, camera, out);
  return out;
}

void Renderer::render_into(const CogSim& sim, std::string_view camera, Image& out) {
  camera_index(camera);  // InputError for names outside the vocabulary
  const int cid = require_id(sim, mjOBJ_CAMERA, camera);
  impl_->make_current();
  impl_->camera.fixedcamid = cid;
  mjv_updateScene(sim.model.get(), sim.data.get(), &impl_->option, nullptr, &impl_->camera, mjCAT_ALL, &impl_->scene);
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->rcontext);
  const mjrRect viewport = {0, 0, kImageSize, kImageSize};
  mjr_render(viewport, &impl_->scene, &impl_->rcontext);
  mjr_readPixels(impl_->buffer.data(), nullptr, viewport, &impl_->rcontext);
  // OpenGL's rows run bottom to top; flip them.
  out.width = kImageSize;
  out.height = kImageSize;
  out.rgb.resize(impl_->buffer.size());
  const std::size_t row = 3 * kImageSize;
  for (int y = 0; y < kImageSize; ++y)
    std::memcpy(out.rgb.data() + y * row, impl_->buffer.data() + (kImageSize - 1 - y) * row, row);
}

}  // namespace cog::devices
