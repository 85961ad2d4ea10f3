#include "perception/vision_pipeline.hpp"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "perception/test_frames.hpp"

namespace cog::perception {
namespace {
using testing::disc_frame;

HeadPose still() {
  HeadPose q;
  q.fill(0.0);
  return q;
}

double dist(cv::Point a, cv::Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(VisionPipeline, RedDiscIsAttendedTrackedAndDescribed) {
  const VisionParams p = make_vision_params();
  VisionState s;
  const cv::Mat f = disc_frame({40, 90}, 10, {220, 20, 20});
  VisionOutput o;
  for (int i = 0; i < 3; ++i) o = vision_step(p, s, f, still());
  ASSERT_EQ(o.regions[0].size(), 1u);
  EXPECT_TRUE(o.regions[1].empty());  // not skin
  EXPECT_TRUE(o.regions[2].empty());  // nothing moves
  EXPECT_EQ(o.attention.centre, cv::Point(40, 90));
  ASSERT_TRUE(o.target_valid);
  EXPECT_EQ(o.tracker.position, cv::Point(40, 90));
  EXPECT_GT(o.features[0], 0.75);  // mostly red window
  EXPECT_LT(o.features[1], 0.25);
  EXPECT_GT(o.features[3], 0.6);
  EXPECT_EQ(o.features[5], 0.0);
  // Shoulder-frame gaze of the target: left of centre and below (head still).
  EXPECT_NEAR(o.target_gaze.pan, std::atan(23.5 / focal_x(p.camera)), 1e-9);
  const double fx = focal_x(p.camera), fy = focal_y(p.camera);
  EXPECT_NEAR(o.target_gaze.tilt, std::atan2(-26.5 / fy, std::hypot(1.0, 23.5 / fx)), 1e-9);
  ASSERT_EQ(o.region_gaze[0].size(), 1u);
  EXPECT_GT(o.region_gaze[0][0].centre.pan, 0);
}

TEST(VisionPipeline, RegionGazeSizeMatchesHandValues) {
  CameraModel cam;
  const double f = focal_x(cam);
  Region r;  // a box centred in the image, 20 px wide and 10 px high
  r.box = cv::Rect(54, 59, 20, 10);
  r.centre = {63.5f, 63.5f};
  r.strength = 7;
  HeadPose q = still();
  q[0] = 0.2;  // neck pan shifts the centre, not the size
  GazeRegion g = region_to_gaze(cam, q, r);
  EXPECT_NEAR(g.centre.pan, 0.2, 1e-9);
  EXPECT_NEAR(g.width_rad, 2 * std::atan(10.0 / f), 1e-9);
  EXPECT_NEAR(g.height_rad, 2 * std::atan(5.0 / focal_y(cam)), 1e-9);
  EXPECT_EQ(g.strength, 7);
  r.shape = Region::Shape::kDisc;
  r.radius = 4;
  g = region_to_gaze(cam, still(), r);
  EXPECT_NEAR(g.width_rad, 2 * std::atan(4.0 / f), 1e-9);
}

TEST(VisionPipeline, FollowsAMovingDiscAndReacquiresAfterAJump) {
  VisionParams p = make_vision_params();
  VisionState s;
  cv::Point c(30, 40);
  for (int i = 0; i < 15; ++i) {
    c += cv::Point(2, 1);
    const VisionOutput o = vision_step(p, s, disc_frame(c, 10, {220, 20, 20}), still());
    ASSERT_TRUE(o.target_valid);
    EXPECT_LE(dist(o.tracker.position, c), 10.0) << "frame " << i;
  }
  const cv::Point jumped(100, 100);
  VisionOutput o = vision_step(p, s, disc_frame(jumped, 10, {220, 20, 20}), still());
  EXPECT_TRUE(o.tracker.lost);  // the red patch is gone from where it was
  EXPECT_TRUE(o.tracker.acquired);
  // Motion at the old place holds attention there briefly; the blank patch taken there
  // loses its saliency and the tracker switches to the disc within half a second.
  int frames = 0;
  while (dist(o.tracker.position, jumped) > 10.0 && frames < 30) {
    o = vision_step(p, s, disc_frame(jumped, 10, {220, 20, 20}), still());
    ++frames;
  }
  EXPECT_LT(frames, 20);
  for (int i = 0; i < 10; ++i) {  // and stays there
    o = vision_step(p, s, disc_frame(jumped, 10, {220, 20, 20}), still());
    EXPECT_LE(dist(o.tracker.position, jumped), 10.0);
  }
}

TEST(VisionPipeline, WithMotionLesionedAJumpIsReacquiredAtOnce) {
  VisionParams p = make_vision_params();
  p.attention.decay = 0.3;
  p.attention.initial_weights[static_cast<std::size_t>(Filter::kMotion)] = 0.0;
  VisionState s;
  for (int i = 0; i < 5; ++i) vision_step(p, s, disc_frame({30, 40}, 10, {220, 20, 20}), still());
  const VisionOutput o = vision_step(p, s, disc_frame({100, 100}, 10, {220, 20, 20}), still());
  EXPECT_TRUE(o.tracker.lost);
  EXPECT_TRUE(o.tracker.acquired);
  EXPECT_EQ(o.tracker.position, cv::Point(100, 100));
  EXPECT_EQ(o.attention.centre, cv::Point(100, 100));
}

// A textured object fixed in the world while the right eye pans: the image moves by more
// than the tracker's search range each frame, and the anticipated shift keeps it on target.
TEST(VisionPipeline, AnticipatesImageMotionFromHeadMotion) {
  const VisionParams p = make_vision_params();
  cog::Rng rng(5);
  cv::Mat texture(12, 12, CV_8UC3);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x)
      texture.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<unsigned char>(150 + rng.below(106)), 30,
                                               static_cast<unsigned char>(30 + rng.below(20)));  // reds of random brightness
  auto frame_at = [&](cv::Point c) {
    cv::Mat f = testing::flat_frame({128, 128, 128});
    texture.copyTo(f(cv::Rect(c.x - 6, c.y - 6, 12, 12)));
    return f;
  };
  VisionState s;
  HeadPose q = still();
  cv::Point c(30, 64);
  VisionOutput o;
  for (int i = 0; i < 3; ++i) o = vision_step(p, s, frame_at(c), q);
  ASSERT_TRUE(o.target_valid);
  const cv::Point start = o.tracker.position;
  for (int i = 0; i < 5; ++i) {
    HeadPose next = q;
    next[static_cast<std::size_t>(HeadJoint::kEyeRightPan)] += 0.2;  // turn left: scene moves right ~7.5 px
    const cv::Point2f shift = expected_pixel_shift(p.camera, q, next, Eye::kRight, c);
    c += cv::Point(cvRound(shift.x), cvRound(shift.y));
    q = next;
    o = vision_step(p, s, frame_at(c), q);
    EXPECT_GT(o.expected_shift.x, 6.0);
    ASSERT_TRUE(o.target_valid);
    EXPECT_FALSE(o.tracker.lost) << "frame " << i;
    EXPECT_LE(dist(o.tracker.position - start, c - cv::Point(30, 64)), 1.0) << "frame " << i;
  }
}

// Thesis §4.2.4: motion is ignored while the head moves, and a new target is taken only
// after the head has been still for acquire_still_frames frames.
TEST(VisionPipeline, MotionIsGatedAndAcquisitionWaitsWhileTheHeadMoves) {
  VisionParams p = make_vision_params();
  p.attention.initial_weights = {0.0, 0.0, 2.0};  // motion only
  VisionState s;
  HeadPose q = still();
  cv::Point c(40, 64);
  VisionOutput o = vision_step(p, s, disc_frame(c, 8, {200, 200, 200}), q);
  EXPECT_TRUE(o.head_still);
  // The head turns by 0.05 rad a frame (about 2 px at the centre): the moving disc's
  // motion regions are dropped and nothing is acquired.
  for (int i = 0; i < 4; ++i) {
    q[static_cast<std::size_t>(HeadJoint::kEyeRightPan)] += 0.05;
    c.x += 3;
    o = vision_step(p, s, disc_frame(c, 8, {200, 200, 200}), q);
    EXPECT_FALSE(o.head_still);
    EXPECT_TRUE(o.motion_gated);
    EXPECT_TRUE(o.regions[static_cast<std::size_t>(Filter::kMotion)].empty());
    EXPECT_FALSE(o.may_acquire);
    EXPECT_FALSE(o.target_valid);
  }
  // The head stops; the disc keeps moving. Motion counts again at once, but the target is
  // acquired only on the third still frame.
  for (int i = 1; i <= p.acquire_still_frames; ++i) {
    c.x += 3;
    o = vision_step(p, s, disc_frame(c, 8, {200, 200, 200}), q);
    EXPECT_TRUE(o.head_still);
    EXPECT_FALSE(o.motion_gated);
    EXPECT_FALSE(o.regions[static_cast<std::size_t>(Filter::kMotion)].empty());
    EXPECT_EQ(o.may_acquire, i == p.acquire_still_frames) << "still frame " << i;
    EXPECT_EQ(o.target_valid, i == p.acquire_still_frames) << "still frame " << i;
  }
  // Without the gate the same head motion leaves the motion regions in.
  p.gate_motion = false;
  q[static_cast<std::size_t>(HeadJoint::kEyeRightPan)] += 0.05;
  o = vision_step(p, s, disc_frame(c + cv::Point(3, 0), 8, {200, 200, 200}), q);
  EXPECT_FALSE(o.motion_gated);
}

TEST(VisionPipeline, TargetSaliencyIsTheMapMaximumOverThePatch) {
  VisionParams p = make_vision_params();
  VisionState s;
  for (int i = 0; i < 3; ++i) vision_step(p, s, disc_frame({40, 90}, 10, {220, 20, 20}), still());
  ASSERT_TRUE(s.tracker.tracking);
  s.attention.map.setTo(0);
  const cv::Rect r = patch_rect(p.tracker, s.tracker.position);
  s.attention.map.at<float>(r.y + r.height - 1, r.x) = 0.7f;  // a corner of the patch
  s.attention.map.at<float>(r.y + r.height, r.x) = 5.0f;      // just outside it
  EXPECT_FLOAT_EQ(target_saliency(p, s), 0.7f);
  tracker_release(s.tracker);
  EXPECT_THROW(target_saliency(p, s), InputError);
}

TEST(VisionPipeline, LeftFrameGivesDisparityVergenceAndDistance) {
  const VisionParams p = make_vision_params();
  VisionState s;
  HeadPose q = still();
  // Eyes converged symmetrically on a point 1 m ahead (baseline 0.1 m); the target sits
  // at the centre of the right image and 6 px right of the left image's centre.
  const double a = std::atan(0.05);
  q[static_cast<std::size_t>(HeadJoint::kEyeRightPan)] = a;
  q[static_cast<std::size_t>(HeadJoint::kEyeLeftPan)] = -a;
  const cv::Mat right = disc_frame({64, 64}, 8, {30, 200, 40});
  cv::Mat right_tex = right.clone();
  cv::rectangle(right_tex, cv::Rect(60, 60, 4, 8), cv::Scalar(250, 250, 0), cv::FILLED);  // some texture
  cv::Mat left = testing::flat_frame({128, 128, 128});
  right_tex(cv::Rect(40, 40, 48, 48)).copyTo(left(cv::Rect(46, 40, 48, 48)));
  VisionOutput o;
  for (int i = 0; i < 2; ++i) o = vision_step(p, s, right_tex, q, left);
  ASSERT_TRUE(o.target_valid);
  ASSERT_TRUE(o.disparity.valid);
  EXPECT_EQ(o.disparity.disparity_px, 6);
  EXPECT_LT(o.left_eye_vergence_velocity, 0.0);  // turn the left eye right, toward the target
  // Lines of sight: right = a + pan(target px), left = -a + pan(target px + 6).
  const cv::Point2d rp(o.tracker.position.x, o.tracker.position.y);
  const double want = target_distance(0.1, -a + pixel_to_camera_angles(p.camera, rp + cv::Point2d(6, 0)).pan,
                                      a + pixel_to_camera_angles(p.camera, rp).pan);
  EXPECT_NEAR(o.target_distance_m, want, 1e-12);
  // The target lies further right for the left eye than its fixation point: it is nearer than 1 m.
  EXPECT_LT(o.target_distance_m, 1.0);
  EXPECT_GT(o.target_distance_m, 0.1);
  EXPECT_THROW(vision_step(p, s, right_tex, q, cv::Mat(64, 64, CV_8UC3)), InputError);
}

TEST(VisionPipeline, LesionedVividnessIgnoresTheDiscAndCameraMotionIsSuppressed) {
  const VisionParams p = make_vision_params();
  VisionState s;
  set_weight(p.attention, s.attention, Filter::kVividness, 0.0);
  const cv::Mat f = disc_frame({40, 90}, 10, {220, 20, 20});
  VisionOutput o = vision_step(p, s, f, still());
  EXPECT_EQ(o.regions[0].size(), 1u);  // the filter still reports it
  EXPECT_FALSE(o.attention.valid);     // but attention ignores it
  EXPECT_FALSE(o.target_valid);
  o = vision_step(p, s, testing::noise_frame(4), still());  // everything changes at once
  EXPECT_TRUE(o.motion_suppressed);
  EXPECT_TRUE(o.regions[2].empty());
}

struct Trace {
  std::vector<cv::Point> positions, centres;
  std::vector<double> numbers;
  cv::Mat map;
};

Trace run_sequence() {
  VisionParams p = make_vision_params();
  p.log_polar_fovea = true;
  VisionState s;
  Trace t;
  for (int i = 0; i < 30; ++i) {
    cv::Mat f = testing::noise_frame(11, 100, 140);
    cv::circle(f, cv::Point(20 + 3 * i, 60 + (i % 5)), 9, cv::Scalar(210, 40, 30), cv::FILLED);
    cv::rectangle(f, cv::Rect(90, 10 + i, 14, 18), cv::Scalar(200, 150, 120), cv::FILLED);
    HeadPose q = still();
    q[0] = 0.01 * i;
    const VisionOutput o = vision_step(p, s, f, q);
    t.positions.push_back(o.tracker.position);
    t.centres.push_back(o.attention.centre);
    for (const auto& list : o.regions)
      for (const Region& r : list) {
        t.numbers.push_back(r.centre.x);
        t.numbers.push_back(r.centre.y);
        t.numbers.push_back(r.strength);
        t.numbers.push_back(r.radius);
      }
    for (double v : o.features) t.numbers.push_back(v);
    t.numbers.push_back(o.target_gaze.pan);
    t.numbers.push_back(o.target_gaze.tilt);
    if (!o.fovea.empty()) t.numbers.push_back(cv::sum(o.fovea)[0]);
  }
  t.map = s.attention.map.clone();
  return t;
}

TEST(VisionPipeline, SameFramesGiveTheSameOutputsBitForBit) {
  const Trace a = run_sequence(), b = run_sequence();
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.centres, b.centres);
  ASSERT_EQ(a.numbers.size(), b.numbers.size());
  EXPECT_EQ(std::memcmp(a.numbers.data(), b.numbers.data(), a.numbers.size() * sizeof(double)), 0);
  ASSERT_EQ(a.map.total(), b.map.total());
  EXPECT_EQ(std::memcmp(a.map.data, b.map.data, a.map.total() * a.map.elemSize()), 0);
  EXPECT_GT(a.numbers.size(), 100u);  // the sequence did produce regions and features
}

TEST(VisionPipeline, BadInputIsRefusedBeforeAnyStateChanges) {
  VisionParams p = make_vision_params();
  VisionState s;
  const cv::Mat f = disc_frame({40, 90}, 10, {220, 20, 20});
  vision_step(p, s, f, still());
  const cv::Mat map = s.attention.map.clone();
  HeadPose bad = still();
  bad[2] = NAN;
  EXPECT_THROW(vision_step(p, s, disc_frame({80, 30}, 10, {20, 220, 20}), bad), InputError);
  EXPECT_THROW(vision_step(p, s, cv::Mat(128, 128, CV_8UC1), still()), InputError);
  p.skin.width = 64;  // stages disagree on the frame size
  EXPECT_THROW(vision_step(p, s, f, still()), InputError);
  p = make_vision_params();
  p.tracker.max_rms_error = -1;  // a late stage's bad parameter must not let early stages run
  EXPECT_THROW(vision_step(p, s, disc_frame({80, 30}, 10, {20, 220, 20}), still()), InputError);
  p = make_vision_params();
  p.still_shift_px = -1;
  EXPECT_THROW(vision_step(p, s, f, still()), InputError);
  p = make_vision_params();
  p.acquire_still_frames = -1;
  EXPECT_THROW(vision_step(p, s, f, still()), InputError);
  EXPECT_EQ(s.frames, 1);
  EXPECT_EQ(cv::norm(map, s.attention.map, cv::NORM_INF), 0.0);
  EXPECT_EQ(s.vividness.regions.size(), 1u);
  EXPECT_NEAR(s.vividness.regions[0].centre.x, 40.0, 0.01);
}

}  // namespace
}  // namespace cog::perception
