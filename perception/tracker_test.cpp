#include "perception/tracker.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "perception/test_frames.hpp"

namespace cog::perception {
namespace {

// A 14x14 textured object (fixed random colours) centred at `c` on a flat grey frame.
cv::Mat object_frame(cv::Point c) {
  cv::Mat f = testing::flat_frame({128, 128, 128});
  cog::Rng rng(42);
  for (int dy = -7; dy < 7; ++dy)
    for (int dx = -7; dx < 7; ++dx) {
      const cv::Vec3b v(static_cast<unsigned char>(rng.below(256)), static_cast<unsigned char>(rng.below(256)),
                        static_cast<unsigned char>(rng.below(256)));
      const int x = c.x + dx, y = c.y + dy;
      if (x >= 0 && x < 128 && y >= 0 && y < 128) f.at<cv::Vec3b>(y, x) = v;
    }
  return f;
}

TEST(Tracker, AcquiresFromAttentionAndFollowsAMovingPatch) {
  TrackerParams p;
  TrackerState s;
  cv::Point c(30, 40);
  TrackerOutput o = tracker_step(p, s, object_frame(c), c, true, {0, 0});
  EXPECT_TRUE(o.acquired);
  EXPECT_EQ(o.position, c);
  for (int i = 0; i < 20; ++i) {
    c += cv::Point(3, 2);
    // Attention points elsewhere; a held target ignores it.
    o = tracker_step(p, s, object_frame(c), {100, 100}, true, {0, 0});
    ASSERT_TRUE(o.tracking);
    ASSERT_FALSE(o.lost);
    ASSERT_FALSE(o.acquired);
    ASSERT_EQ(o.position, c) << "frame " << i;
    EXPECT_LT(o.rms_error, 1e-3);  // exact texture: perfect match (float rounding only)
  }
  EXPECT_EQ(s.frames_tracked, 20);
}

TEST(Tracker, ExpectedShiftLetsItFollowFastImageMotion) {
  TrackerParams p;
  cv::Point c(20, 60);
  TrackerState with, without;
  tracker_step(p, with, object_frame(c), c, true, {0, 0});
  tracker_step(p, without, object_frame(c), c, true, {0, 0});
  c += cv::Point(9, 0);  // beyond the +-5 px search
  const cv::Mat f = object_frame(c);
  const TrackerOutput a = tracker_step(p, with, f, c, false, {9.f, 0.f});
  EXPECT_EQ(a.position, c);
  EXPECT_FALSE(a.lost);
  const TrackerOutput b = tracker_step(p, without, f, c, false, {0.f, 0.f});
  EXPECT_NE(b.position, c);  // lost it (or latched onto a wrong spot)
}

TEST(Tracker, LostAfterAJumpAndReacquiredFromAttention) {
  TrackerParams p;
  TrackerState s;
  cv::Point c(30, 30);
  tracker_step(p, s, object_frame(c), c, true, {0, 0});
  const cv::Point jumped(95, 90);
  // No attention yet: lost and idle.
  TrackerOutput o = tracker_step(p, s, object_frame(jumped), {0, 0}, false, {0, 0});
  EXPECT_TRUE(o.lost);
  EXPECT_FALSE(o.tracking);
  EXPECT_GT(o.rms_error, p.max_rms_error);
  // Attention now points at the object: acquired there and then followed.
  o = tracker_step(p, s, object_frame(jumped), jumped, true, {0, 0});
  EXPECT_TRUE(o.acquired);
  EXPECT_EQ(o.position, jumped);
  o = tracker_step(p, s, object_frame(jumped + cv::Point(-2, 2)), {0, 0}, true, {0, 0});
  EXPECT_EQ(o.position, jumped + cv::Point(-2, 2));
  EXPECT_EQ(s.acquisitions, 2);
}

TEST(Tracker, TargetExpiresAfterMaxFramesWhenAttentionOffersAnother) {
  TrackerParams p;
  p.max_frames_tracked = 5;
  TrackerState s;
  const cv::Point c(30, 40);
  const cv::Mat f = object_frame(c);
  tracker_step(p, s, f, c, true, {0, 0});
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(tracker_step(p, s, f, {90, 90}, true, {0, 0}).expired);
  const TrackerOutput o = tracker_step(p, s, f, {90, 90}, true, {0, 0});
  EXPECT_TRUE(o.expired);
  EXPECT_TRUE(o.acquired);
  EXPECT_EQ(o.position, cv::Point(90, 90));
}

TEST(Tracker, PatchIsKeptInsideTheFrame) {
  TrackerParams p;
  EXPECT_EQ(patch_rect(p, {0, 0}), cv::Rect(0, 0, 6, 6));
  EXPECT_EQ(patch_rect(p, {127, 64}), cv::Rect(122, 61, 6, 6));
  EXPECT_EQ(patch_rect(p, {50, 50}), cv::Rect(47, 47, 6, 6));
}

TEST(Tracker, TexturelessPatchIsNotAcquiredAndMatchingOntoOneIsALoss) {
  TrackerParams p;
  p.min_patch_std = 6;
  TrackerState s;
  const cv::Mat grey = testing::flat_frame({128, 128, 128});
  // Hand-computed: a 6x6 patch, left half 100 and right half 140 in every channel: sd 20.
  cv::Mat half(6, 6, CV_8UC3, cv::Scalar(100, 100, 100));
  half(cv::Rect(3, 0, 3, 6)).setTo(cv::Scalar(140, 140, 140));
  EXPECT_NEAR(patch_std(half), 20.0, 1e-9);
  EXPECT_EQ(patch_std(grey(cv::Rect(0, 0, 6, 6))), 0.0);
  TrackerOutput o = tracker_step(p, s, grey, {64, 64}, true, {0, 0});
  EXPECT_TRUE(o.refused);
  EXPECT_FALSE(o.acquired);
  EXPECT_FALSE(s.tracking);
  const cv::Point c(40, 40);
  o = tracker_step(p, s, object_frame(c), c, true, {0, 0});
  ASSERT_TRUE(o.acquired);
  EXPECT_FALSE(o.refused);
  // The object is covered by a patch of plain grey close to its mean: still within
  // max_rms_error? No matter: a match onto a blank patch is a loss whatever its error.
  p.max_rms_error = 200;
  o = tracker_step(p, s, grey, {64, 64}, false, {0, 0});
  EXPECT_TRUE(o.lost);
  EXPECT_FALSE(o.tracking);
  // With the test off the same blank match is kept.
  p.min_patch_std = 0;
  TrackerState t;
  tracker_step(p, t, object_frame(c), c, true, {0, 0});
  o = tracker_step(p, t, grey, {64, 64}, false, {0, 0});
  EXPECT_FALSE(o.lost);
}

TEST(Tracker, RelativeErrorKeepsAHighContrastTargetThatMovesBySubpixels) {
  // A red disc of radius 2.5 on blue, moved by half a pixel right and down (drawn with sub-pixel precision):
  // its edge pixels change by about half the red/blue contrast.
  auto frame = [](double x) {
    cv::Mat f = testing::flat_frame({40, 70, 200});
    cv::circle(f, cv::Point(cvRound(x * 16), cvRound(x * 16)), 40, cv::Scalar(255, 16, 16), cv::FILLED, cv::LINE_AA, 4);
    return f;
  };
  TrackerParams p;
  TrackerState abs_only, rel;
  tracker_step(p, abs_only, frame(50.0), {50, 50}, true, {0, 0});
  const double sd = patch_std(abs_only.patch);
  EXPECT_GT(sd, 40.0);
  p.max_relative_error = 0.8;
  tracker_step(p, rel, frame(50.0), {50, 50}, true, {0, 0});
  p.max_relative_error = 0;
  const TrackerOutput a = tracker_step(p, abs_only, frame(50.5), {50, 50}, false, {0, 0});
  p.max_relative_error = 0.8;
  const TrackerOutput b = tracker_step(p, rel, frame(50.5), {50, 50}, false, {0, 0});
  EXPECT_GT(b.rms_error, 30.0);  // above the absolute limit...
  EXPECT_LT(b.rms_error, 0.8 * sd);  // ...but well inside the patch's own contrast
  EXPECT_TRUE(a.lost);
  EXPECT_FALSE(b.lost);
  // Onto the plain blue floor: an error above the whole contrast, lost either way.
  const TrackerOutput c = tracker_step(p, rel, testing::flat_frame({40, 70, 200}), {50, 50}, false, {0, 0});
  EXPECT_TRUE(c.lost);
}

TEST(Tracker, BadInputIsRefusedAndStateKept) {
  {
    TrackerParams bad;
    bad.min_patch_std = -1;
    EXPECT_THROW(validate(bad), InputError);
    bad.min_patch_std = 0;
    bad.max_relative_error = NAN;
    EXPECT_THROW(validate(bad), InputError);
  }
  TrackerParams p;
  TrackerState s;
  const cv::Point c(30, 40);
  tracker_step(p, s, object_frame(c), c, true, {0, 0});
  EXPECT_THROW(tracker_step(p, s, cv::Mat(), c, true, {0, 0}), InputError);
  EXPECT_THROW(tracker_step(p, s, object_frame(c), c, true, {NAN, 0}), InputError);
  EXPECT_THROW(tracker_step(p, s, object_frame(c), {128, 3}, true, {0, 0}), InputError);
  p.patch_size = 1;
  EXPECT_THROW(tracker_step(p, s, object_frame(c), c, true, {0, 0}), InputError);
  EXPECT_TRUE(s.tracking);
  EXPECT_EQ(s.position, c);
  EXPECT_EQ(s.frames_tracked, 0);
}

}  // namespace
}  // namespace cog::perception
