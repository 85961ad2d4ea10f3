#include "devices/renderer.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "devices/trainer.hpp"

namespace cog::devices {
namespace {

struct Axes {
  std::array<double, 3> pos, right, up, forward;
};

Axes camera_axes(const CogSim& sim, const char* camera) {
  const int cid = require_id(sim, mjOBJ_CAMERA, camera);
  const double* c = sim.data->cam_xpos + 3 * cid;
  const double* R = sim.data->cam_xmat + 9 * cid;
  return {{c[0], c[1], c[2]}, {R[0], R[3], R[6]}, {R[1], R[4], R[7]}, {-R[2], -R[5], -R[8]}};
}

std::array<double, 3> in_camera(const Axes& a, double fwd, double right, double up) {
  std::array<double, 3> p;
  for (int k = 0; k < 3; ++k) p[k] = a.pos[k] + fwd * a.forward[k] + right * a.right[k] + up * a.up[k];
  return p;
}

void place_ball(CogSim& sim, const std::array<double, 3>& p) {
  const int jid = require_id(sim, mjOBJ_JOINT, "red_ball");
  double* q = sim.data->qpos + sim.model->jnt_qposadr[jid];
  q[0] = p[0], q[1] = p[1], q[2] = p[2], q[3] = 1, q[4] = q[5] = q[6] = 0;
  mj_forward(sim.model.get(), sim.data.get());
}

bool is_red(const std::uint8_t* px) { return px[0] > 2 * px[1] + 30 && px[0] > 2 * px[2] + 30; }

// Centroid (column, row) and count of red pixels.
std::array<double, 3> red_centroid(const Image& im) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (is_red(im.at(x, y))) sx += x, sy += y, n += 1;
  return {n > 0 ? sx / n : -1, n > 0 ? sy / n : -1, n};
}

class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim_ = make_cog_sim(CogSimParams{}).release();
    renderer_ = new Renderer(*sim_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete sim_;
  }
  static CogSim* sim_;
  static Renderer* renderer_;
};
CogSim* RendererTest::sim_ = nullptr;
Renderer* RendererTest::renderer_ = nullptr;

}  // namespace

TEST(FrameIndex, ThirtyFramesPerRobotSecond) {
  EXPECT_EQ(frame_index(0.0), 0);
  EXPECT_EQ(frame_index(0.0333), 0);
  EXPECT_EQ(frame_index(0.0334), 1);  // 1/30 = 0.03333 s
  EXPECT_EQ(frame_index(1.0), 30);
  double t = 0;
  for (int i = 0; i < 1000; ++i) t += 0.001;  // summed 1 ms steps land just under 1.0
  EXPECT_EQ(frame_index(t), 30);
  EXPECT_EQ(frame_index(1.0, 50.0), 50);
  EXPECT_THROW(frame_index(-1.0), InputError);
  EXPECT_THROW(frame_index(1.0, 0.0), InputError);
  EXPECT_THROW(frame_index(std::nan("")), InputError);
}

TEST(Rasterise, OnTheDrawingThreadUnlessTheEnvironmentSaysOtherwise) {
  const char* was = std::getenv("LP_NUM_THREADS");
  const std::string saved = was ? was : "";
  setenv("LP_NUM_THREADS", "3", 1);
  rasterise_on_the_drawing_thread();
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "3");
  unsetenv("LP_NUM_THREADS");
  rasterise_on_the_drawing_thread();
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");
  if (was) setenv("LP_NUM_THREADS", saved.c_str(), 1);
  else unsetenv("LP_NUM_THREADS");
}

TEST_F(RendererTest, ProjectionByHand) {
  const Axes a = camera_axes(*sim_, "right_wide");
  // On the axis: the image centre.
  PixelProjection p = project_point(*sim_, "right_wide", in_camera(a, 1.0, 0.0, 0.0));
  EXPECT_TRUE(p.in_view);
  EXPECT_NEAR(p.x, 63.5, 1e-9);
  EXPECT_NEAR(p.y, 63.5, 1e-9);
  EXPECT_NEAR(p.depth, 1.0, 1e-9);
  // fovy 120: f = 64 / tan(60 deg) = 36.9504; 0.2 right, 0.1 up at 1 m.
  p = project_point(*sim_, "right_wide", in_camera(a, 1.0, 0.2, 0.1));
  EXPECT_NEAR(p.x, 63.5 + 36.950417 * 0.2, 1e-5);
  EXPECT_NEAR(p.y, 63.5 - 36.950417 * 0.1, 1e-5);
  // Narrow, fovy 15: f = 64 / tan(7.5 deg) = 486.13; 0.2 right at 1 m is out of view.
  const Axes n = camera_axes(*sim_, "right_narrow");
  p = project_point(*sim_, "right_narrow", in_camera(n, 1.0, 0.05, 0.0));
  EXPECT_NEAR(p.x, 63.5 + 486.1303 * 0.05, 1e-3);
  EXPECT_FALSE(project_point(*sim_, "right_narrow", in_camera(n, 1.0, 0.2, 0.0)).in_view);
  EXPECT_FALSE(project_point(*sim_, "right_narrow", in_camera(n, -1.0, 0.0, 0.0)).in_view);
  EXPECT_THROW(project_point(*sim_, "third_eye", {0, 0, 0}), InputError);
}

TEST_F(RendererTest, FrameIs128SquareAndShowsTheBlueFloor) {
  std::cout << "GL renderer: " << renderer_->gl_renderer() << "\n";
  for (auto cam : kCameras) {
    const Image im = renderer_->render(*sim_, cam);
    ASSERT_EQ(im.width, 128);
    ASSERT_EQ(im.height, 128);
    ASSERT_EQ(im.rgb.size(), 128u * 128u * 3u);
  }
  const Image im = renderer_->render(*sim_, "left_wide");
  int blue = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const auto* px = im.at(x, y);
      if (px[2] > px[0] + 40 && px[2] > px[1] + 20) ++blue;
    }
  EXPECT_GT(blue, 300);
}

TEST_F(RendererTest, RedBallAppearsWhereItIsProjected) {
  const Axes a = camera_axes(*sim_, "right_wide");
  for (auto off : {std::array<double, 2>{0.2, -0.1}, std::array<double, 2>{-0.25, 0.15}}) {
    const auto where = in_camera(a, 0.4, off[0], off[1]);
    place_ball(*sim_, where);
    const PixelProjection p = project_point(*sim_, "right_wide", where);
    ASSERT_TRUE(p.in_view);
    const auto c = red_centroid(renderer_->render(*sim_, "right_wide"));
    EXPECT_GT(c[2], 20) << "too few red pixels";
    EXPECT_NEAR(c[0], p.x, 1.5);
    EXPECT_NEAR(c[1], p.y, 1.5);
    // The image is not mirrored: a ball to the camera's right is in the right half.
    EXPECT_EQ(c[0] > 63.5, off[0] > 0);
    EXPECT_EQ(c[1] < 63.5, off[1] > 0);
  }
  // In the narrow camera a ball near the axis is large (15 deg vs 120 deg field).
  const Axes n = camera_axes(*sim_, "right_narrow");
  const auto where = in_camera(n, 1.2, 0.03, -0.02);
  place_ball(*sim_, where);
  const PixelProjection p = project_point(*sim_, "right_narrow", where);
  const auto c = red_centroid(renderer_->render(*sim_, "right_narrow"));
  EXPECT_GT(c[2], 300);
  EXPECT_NEAR(c[0], p.x, 1.5);
  EXPECT_NEAR(c[1], p.y, 1.5);
}

TEST(RendererWithTrainer, PresentedBallIsSeenWhereThePersonHoldsIt) {
  auto sim = make_cog_sim(CogSimParams{});
  Renderer renderer(*sim);
  Trainer tr = make_trainer(*sim);
  // Ball 0.5 m away, 0.3 rad to the left, 0.15 rad down from the head.
  present_object(tr, *sim, "red_ball", 0.0, 0.3, -0.15, 0.5, 0.5, 1.0);
  for (int i = 0; i < 900; ++i) {
    for (const char* j : {"hip_a", "hip_b", "yoke"})
      set_torque(*sim, j, -800.0 * joint_angle(*sim, j) - 80.0 * joint_velocity(*sim, j));
    trainer_step(tr, *sim, 1);
  }
  const double* ball = sim->data->xpos + 3 * require_id(*sim, mjOBJ_BODY, "red_ball");
  for (const char* cam : {"left_wide", "right_wide"}) {
    const PixelProjection p = project_point(*sim, cam, {ball[0], ball[1], ball[2]});
    ASSERT_TRUE(p.in_view) << cam;
    EXPECT_LT(p.x, 63.5) << cam;  // to the robot's left is the image's left
    EXPECT_GT(p.y, 63.5) << cam;  // below the eyes is the image's lower half
    const auto c = red_centroid(renderer.render(*sim, cam));
    EXPECT_GT(c[2], 10) << cam;
    EXPECT_NEAR(c[0], p.x, 1.5) << cam;
    EXPECT_NEAR(c[1], p.y, 1.5) << cam;
  }
}

// The skin-tone test of DESIGN.md (R', G', B' in 0-255).
bool is_skin(const std::uint8_t* px) {
  const double r = px[0], g = px[1], b = px[2];
  return 1.05 * g < r && r < 2.0 * g && 0.9 * b < r && r < 2.0 * b && 20 < r && r < 250;
}

TEST(RendererWithTrainer, OnlyThePersonIsSkinToned) {
  auto sim = make_cog_sim(CogSimParams{});
  Renderer renderer(*sim);
  Trainer tr = make_trainer(*sim);
  walk_person(tr, {{0.0, 1.6, -0.3}});
  trainer_step(tr, *sim, 1);
  const double* head = sim->data->geom_xpos + 3 * require_id(*sim, mjOBJ_GEOM, "person_head");
  const PixelProjection p = project_point(*sim, "right_wide", {head[0], head[1], head[2]});
  ASSERT_TRUE(p.in_view);
  const Image im = renderer.render(*sim, "right_wide");
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x)
      if (std::fabs(x - p.x) <= 8 && std::fabs(y - p.y) <= 8 && is_skin(im.at(x, y))) sx += x, sy += y, n += 1;
  EXPECT_GT(n, 10);
  EXPECT_NEAR(sx / n, p.x, 2.0);
  EXPECT_NEAR(sy / n, p.y, 2.0);
  // With the person gone behind the robot, nothing in view is skin-toned.
  walk_person(tr, {{0.0, -2.5, 0.0}});
  trainer_step(tr, *sim, 1);
  int skin = 0;
  for (auto cam : kCameras) {
    const Image e = renderer.render(*sim, cam);
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x) skin += is_skin(e.at(x, y));
  }
  EXPECT_EQ(skin, 0);
}

TEST_F(RendererTest, RenderingIsRepeatable) {
  const Image a = renderer_->render(*sim_, "left_narrow");
  const Image b = renderer_->render(*sim_, "left_narrow");
  EXPECT_EQ(a.rgb, b.rgb);
  Renderer second(*sim_);
  EXPECT_EQ(second.render(*sim_, "left_narrow").rgb, a.rgb);
  EXPECT_EQ(renderer_->render(*sim_, "left_narrow").rgb, a.rgb);  // first one still works
}

// Leaving out the geoms outside a camera's field of view changes no pixel: every camera,
// with the arm raised into view, a toy presented and the person walking by.
TEST(CameraView, CuttingToTheFieldOfViewDrawsTheSamePixels) {
  auto sim = make_cog_sim(CogSimParams{});
  Renderer renderer(*sim);
  Trainer tr = make_trainer(*sim);
  walk_person(tr, {{0.0, 1.6, -0.3}, {2.0, 0.5, 0.8}});
  present_object(tr, *sim, "green_tube", 0.2, -0.2, 0.1, 0.3, 0.4, 1.0);
  CameraView cut(*sim), whole(*sim);
  Image a, b;
  int fewer = 0;
  for (int k = 0; k < 4; ++k) {
    set_joint_angle(*sim, "r_sh_a", -0.6 * k / 3.0);
    for (int i = 0; i < 400; ++i) {
      for (const char* j : {"hip_a", "hip_b", "yoke"})
        set_torque(*sim, j, -800.0 * joint_angle(*sim, j) - 80.0 * joint_velocity(*sim, j));
      trainer_step(tr, *sim, 1);
    }
    for (auto cam : kCameras) {
      cut.take(*sim, cam);
      whole.take(*sim, cam, false);
      renderer.draw(cut, a);
      renderer.draw(whole, b);
      EXPECT_EQ(a.rgb, b.rgb) << cam << " at " << sim_time(*sim) << " s";
      EXPECT_EQ(whole.geoms(), whole.geoms_before_cut());
      EXPECT_LE(cut.geoms(), whole.geoms());
      fewer += cut.geoms() < whole.geoms();
    }
  }
  EXPECT_GT(fewer, 0) << "no camera ever left a geom out";
  EXPECT_THROW(cut.take(*sim, "left_medium"), InputError);
}

// The skybox painted along each background pixel's ray is MuJoCo's own within 2 (in the
// few bytes where they differ at all), for every camera as the head looks about.
TEST(Renderer, ThePaintedSkyboxIsMuJoCosWithinTwo) {
  auto sim = make_cog_sim(CogSimParams{});
  Renderer painted(*sim), mujoco(*sim);
  mujoco.set_paint_skybox(false);
  CameraView view(*sim);
  Image a, b;
  long bytes = 0, differ = 0;
  for (int k = 0; k < 6; ++k) {
    set_joint_angle(*sim, "neck_tilt", -0.4 + 0.2 * k);
    set_joint_angle(*sim, "neck_pan", -0.5 + 0.2 * k);
    for (auto cam : kCameras) {
      view.take(*sim, cam);
      painted.draw(view, a);
      mujoco.draw(view, b);
      ASSERT_EQ(a.rgb.size(), b.rgb.size());
      for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        const int d = std::abs(static_cast<int>(a.rgb[i]) - static_cast<int>(b.rgb[i]));
        EXPECT_LE(d, 2) << cam << " byte " << i;
        differ += d > 0;
      }
      bytes += a.rgb.size();
    }
  }
  EXPECT_LT(differ, bytes / 5) << differ << " of " << bytes << " bytes differ";
}

TEST_F(RendererTest, UnknownCameraRefused) {
  EXPECT_THROW(renderer_->render(*sim_, "left_medium"), InputError);
  EXPECT_THROW(renderer_->render(*sim_, ""), InputError);
}

}  // namespace cog::devices
