#include "perception/experiments.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "perception/touch.hpp"

namespace cog::perception {
namespace {

TEST(Experiments, AngleBetweenHandValues) {
  EXPECT_NEAR(angle_between({0.1, 0}, {0.4, 0}), 0.3, 1e-12);
  EXPECT_NEAR(angle_between({0, 0.2}, {0, -0.1}), 0.3, 1e-12);
  EXPECT_NEAR(angle_between({0, 0}, {M_PI / 2, 0}), M_PI / 2, 1e-12);
  EXPECT_NEAR(angle_between({1.0, M_PI / 2}, {-2.0, M_PI / 2}), 0.0, 1e-12);  // both straight up
}

TEST(Experiments, ScoreOfAHandMadeTrace) {
  // Target fixed at pan 0; gaze errors 0.2, 0.05, 0.0, 0.1 rad at t = 0, 1, 2, 4 s.
  std::vector<GazeSample> tr = {{0, {0, 0}, {0.2, 0}}, {1, {0, 0}, {0.05, 0}}, {2, {0, 0}, {0, 0}},
                                {4, {0, 0}, {0.1, 0}}};
  const GazeScore s = score_gaze_trace(tr, 0.06);
  EXPECT_NEAR(s.rms_error_rad, std::sqrt((0.04 + 0.0025 + 0 + 0.01) / 4), 1e-12);
  EXPECT_NEAR(s.max_error_rad, 0.2, 1e-12);
  EXPECT_NEAR(s.time_on_target_s, 1.0 + 2.0, 1e-12);  // samples at t=1 and t=2 are on target
  EXPECT_NEAR(s.fraction_on_target, 0.75, 1e-12);
  EXPECT_EQ(s.first_on_target_s, 1.0);
  EXPECT_EQ(score_gaze_trace(tr, 0.01).first_on_target_s, 2.0);
}

TEST(Experiments, PixelErrorAndHoldTimes) {
  EXPECT_NEAR(rms_pixel_error({{0, 0}, {3, 4}}, {{0, 0}, {0, 0}}), std::sqrt(25.0 / 2), 1e-6);
  // Acquisitions at frames 2 and 5 of 9: holds of 3 and 4 frames.
  EXPECT_DOUBLE_EQ(mean_hold_frames({false, false, true, false, false, true, false, false, false}), 3.5);
  EXPECT_EQ(mean_hold_frames({false, false}), 0.0);
}

TEST(Experiments, DecayTimeConstantRecoversTouchHabituation) {
  std::vector<double> t, v;
  for (int i = 0; i < 20; ++i) {
    t.push_back(0.1 * i);
    v.push_back(3.0 * std::exp(-0.1 * i / 0.7));
  }
  EXPECT_NEAR(decay_time_constant(t, v), 0.7, 1e-9);
  // The touch filter habituates with the thesis' one-second time constant.
  TouchParams p;
  TouchState s;
  TouchSample raw;
  raw.fill(0.0);
  touch_step(p, s, raw);
  raw.fill(1.0);
  t.clear();
  v.clear();
  for (int i = 0; i < 250; ++i) {
    touch_step(p, s, raw);
    if (i >= 25) {  // after the low-pass has settled
      t.push_back(i * 0.02);
      v.push_back(s.output[0]);
    }
  }
  EXPECT_NEAR(decay_time_constant(t, v), 1.0, 0.02);
}

TEST(Experiments, BadInputIsRefused) {
  EXPECT_THROW(score_gaze_trace({}, 0.1), InputError);
  EXPECT_THROW(score_gaze_trace({{1, {0, 0}, {0, 0}}, {1, {0, 0}, {0, 0}}}, 0.1), InputError);
  EXPECT_THROW(score_gaze_trace({{0, {NAN, 0}, {0, 0}}}, 0.1), InputError);
  EXPECT_THROW(rms_pixel_error({{0, 0}}, {}), InputError);
  EXPECT_THROW(decay_time_constant({0, 1}, {1, 2}), InputError);  // grows
  EXPECT_THROW(decay_time_constant({0}, {1}), InputError);
}

}  // namespace
}  // namespace cog::perception
