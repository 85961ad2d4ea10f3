#include "devices/renderer.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>
#include <string>

#include "common/check.hpp"
#include "devices/skybox.hpp"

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

void rasterise_on_the_drawing_thread() { setenv("LP_NUM_THREADS", "0", 0); }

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

namespace {

// What a view and a renderer must share: the model's drawable contents.
struct ModelShape {
  int ngeom, nmesh, ntex, nskin;
  bool operator==(const ModelShape& o) const {
    return ngeom == o.ngeom && nmesh == o.nmesh && ntex == o.ntex && nskin == o.nskin;
  }
};
ModelShape shape_of(const mjModel* m) { return {m->ngeom, m->nmesh, m->ntex, m->nskin}; }

// Whether a sphere (centre c, radius r; world frame) lies wholly outside camera cid's
// square frustum (half-angle fovy/2 both ways, t = tan(fovy/2)): beyond one of its four
// side planes, which pass through the camera, or behind the camera.
bool outside_view(const mjData* d, int cid, double t, const float* c, double r) {
  const double* p = d->cam_xpos + 3 * cid;
  const double* R = d->cam_xmat + 9 * cid;  // columns: camera x (right), y (up), z (back)
  const double dx = c[0] - p[0], dy = c[1] - p[1], dz = c[2] - p[2];
  const double x = R[0] * dx + R[3] * dy + R[6] * dz;
  const double y = R[1] * dx + R[4] * dy + R[7] * dz;
  const double z = -(R[2] * dx + R[5] * dy + R[8] * dz);  // along the view
  // A side plane x = t z has unit normal (1, 0, -t) / sqrt(1 + t^2).
  const double reach = r * std::sqrt(1.0 + t * t);
  return z < -r || std::fabs(x) - t * z > reach || std::fabs(y) - t * z > reach;
}

// Keeps the scene's geoms that may show in camera cid (order kept); planes, height fields
// and anything that is not a model geom always stay.
void cut_to_view(const mjModel* m, const mjData* d, int cid, mjvScene& scn) {
  const double t = std::tan(m->cam_fovy[cid] * M_PI / 360.0);
  int kept = 0;
  for (int i = 0; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    bool keep = true;
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < m->ngeom) {
      const int type = m->geom_type[g.objid];
      const double r = m->geom_rbound[g.objid];
      // 1 % and 1 mm of slack for the scene's single-precision positions.
      if (type != mjGEOM_PLANE && type != mjGEOM_HFIELD && r > 0)
        keep = !outside_view(d, cid, t, g.pos, 1.01 * r + 1e-3);
    }
    if (keep) scn.geoms[kept++] = g;
  }
  scn.ngeom = kept;
}

}  // namespace

struct CameraView::Impl {
  ModelShape shape;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
};

CameraView::CameraView(const CogSim& sim) : impl_(new Impl) {
  impl_->shape = shape_of(sim.model.get());
  mjv_defaultScene(&impl_->scene);
  mjv_defaultOption(&impl_->option);
  mjv_defaultCamera(&impl_->camera);
  impl_->camera.type = mjCAMERA_FIXED;
  mjv_makeScene(sim.model.get(), &impl_->scene, 2000);
}

CameraView::~CameraView() {
  mjv_freeScene(&impl_->scene);
  delete impl_;
}

void CameraView::take(const CogSim& sim, std::string_view camera, bool cut) {
  camera_index(camera);  // InputError for names outside the vocabulary
  const int cid = require_id(sim, mjOBJ_CAMERA, camera);
  COG_REQUIRE(shape_of(sim.model.get()) == impl_->shape, "CameraView::take: a sim of another model");
  impl_->camera.fixedcamid = cid;
  mjv_updateScene(sim.model.get(), sim.data.get(), &impl_->option, nullptr, &impl_->camera, mjCAT_ALL, &impl_->scene);
  geoms_before_cut_ = impl_->scene.ngeom;
  if (cut) cut_to_view(sim.model.get(), sim.data.get(), cid, impl_->scene);
}

int CameraView::geoms() const { return impl_->scene.ngeom; }

namespace {

// MuJoCo samples textures with a trilinear mipmap filter. At 128x128 the room's skybox
// (32 texels a side) is magnified nearly everywhere, where the minifying filter is not
// used, but llvmpipe still computes a level of detail per pixel for it: a plain linear
// minifying filter costs about a tenth of a frame less (of 3,638 wide-camera frames of a
// moving head 4 differ, each in one pixel).
void linear_skybox(const mjModel* m, const mjrContext& con) {
  for (int i = 0; i < con.ntexture && i < m->ntex; ++i)
    if (con.textureType[i] == mjTEXTURE_SKYBOX) {
      glBindTexture(GL_TEXTURE_CUBE_MAP, con.texture[i]);
      glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    }
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
}

// Whether the scene holds a transparent geom (alpha below 1; mjvGeom::transparent is
// only MuJoCo's scratch): drawn after the skybox and blended, it leaves a pixel's alpha
// below 1, so the skybox cannot be painted where alpha is 0.
bool any_transparent(const mjvScene& scn) {
  for (int i = 0; i < scn.ngeom; ++i)
    if (scn.geoms[i].rgba[3] < 1) return true;
  return false;
}

}  // namespace

struct Renderer::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  ModelShape shape;
  mjrContext rcontext;
  std::vector<std::uint8_t> buffer;
  std::vector<std::uint8_t> rgba;
  SkyboxTexture skybox;
  bool paint_skybox = true;
  bool rcontext_made = false;

  void make_current() {
    if (eglGetCurrentContext() != context)
      if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        throw RenderError(egl_error("eglMakeCurrent"));
  }
  void destroy() {
    if (context != EGL_NO_CONTEXT) {
      make_current();
      if (rcontext_made) mjr_freeContext(&rcontext);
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

Renderer::Renderer(const CogSim& sim) : impl_(new Impl), view_(sim) {
  const mjModel* m = sim.model.get();
  impl_->shape = shape_of(m);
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
    mjr_defaultContext(&impl_->rcontext);
    mjr_makeContext(m, &impl_->rcontext, mjFONTSCALE_100);
    impl_->rcontext_made = true;
    linear_skybox(m, impl_->rcontext);
    mjr_setBuffer(mjFB_OFFSCREEN, &impl_->rcontext);
    if (impl_->rcontext.currentBuffer != mjFB_OFFSCREEN) throw RenderError("MuJoCo could not select the offscreen buffer");
    impl_->buffer.resize(3 * kImageSize * kImageSize);
    impl_->rgba.resize(4 * kImageSize * kImageSize);
    impl_->skybox = skybox_of(m);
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
  view_.take(sim, camera);
  draw(view_, out);
}

void Renderer::set_paint_skybox(bool on) { impl_->paint_skybox = on; }

void Renderer::draw(CameraView& view, Image& out) {
  COG_REQUIRE(view.impl_->shape == impl_->shape, "Renderer::draw: a view of another model");
  impl_->make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->rcontext);
  const mjrRect viewport = {0, 0, kImageSize, kImageSize};
  mjvScene& scn = view.impl_->scene;
  const bool paint = impl_->paint_skybox && impl_->skybox.width > 0 && scn.flags[mjRND_SKYBOX] && !any_transparent(scn);
  if (paint) scn.flags[mjRND_SKYBOX] = 0;
  // mjr_render writes only the scene's own scratch (the order it draws the geoms in).
  mjr_render(viewport, &scn, &impl_->rcontext);
  out.width = kImageSize;
  out.height = kImageSize;
  out.rgb.resize(3 * kImageSize * kImageSize);
  const std::size_t row = 3 * kImageSize;
  if (paint) {
    scn.flags[mjRND_SKYBOX] = 1;
    // RGBA from MuJoCo's offscreen buffer (still bound for reading): alpha 0 where nothing was drawn.
    glReadPixels(0, 0, kImageSize, kImageSize, GL_RGBA, GL_UNSIGNED_BYTE, impl_->rgba.data());
    paint_skybox(impl_->skybox, mjv_averageCamera(scn.camera, scn.camera + 1), kImageSize, kImageSize,
                 impl_->rgba.data());
    for (int y = 0; y < kImageSize; ++y) {  // OpenGL's rows run bottom to top; flip them
      const std::uint8_t* src = impl_->rgba.data() + 4 * kImageSize * (kImageSize - 1 - y);
      std::uint8_t* dst = out.rgb.data() + y * row;
      for (int x = 0; x < kImageSize; ++x) dst[3 * x] = src[4 * x], dst[3 * x + 1] = src[4 * x + 1], dst[3 * x + 2] = src[4 * x + 2];
    }
    return;
  }
  mjr_readPixels(impl_->buffer.data(), nullptr, viewport, &impl_->rcontext);
  for (int y = 0; y < kImageSize; ++y)  // OpenGL's rows run bottom to top; flip them
    std::memcpy(out.rgb.data() + y * row, impl_->buffer.data() + (kImageSize - 1 - y) * row, row);
}

}  // namespace cog::devices
