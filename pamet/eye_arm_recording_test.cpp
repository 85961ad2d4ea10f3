#include "pamet/eye_arm_recording.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

EyeArmParams small() {
  EyeArmParams p;
  p.recordings = 2;
  p.samples = 60;
  return p;
}

TEST(EyeArmRecording, PairsOfJointAnglesAndTheHandInTheImage) {
  const auto r = record_eye_arm(small());
  ASSERT_EQ(r.pairs.size(), 120u);
  EXPECT_EQ(r.start, (std::vector<std::size_t>{0, 60, 120}));
  EXPECT_EQ(r.pairs.dx, 4u);
  EXPECT_EQ(r.pairs.dy, 2u);
  // The body plan read from the model: r_sh_a about −y, r_sh_b about −x, r_sh_c about z, r_elbow about −y.
  ASSERT_EQ(r.axes.size(), 4u);
  EXPECT_EQ(r.axes[0], (std::array<double, 3>{0, -1, 0}));
  EXPECT_EQ(r.axes[1], (std::array<double, 3>{-1, 0, 0}));
  EXPECT_EQ(r.axes[2], (std::array<double, 3>{0, 0, 1}));
  EXPECT_EQ(r.axes[3], (std::array<double, 3>{0, -1, 0}));
  const EyeArmParams p = small();
  for (std::size_t i = 0; i < r.pairs.size(); ++i) {
    for (std::size_t k = 0; k < 4; ++k) {  // within the babble's range (give or take the servo and pot noise)
      EXPECT_GT(r.pairs.x_row(i)[k], p.lo[k] - 0.15);
      EXPECT_LT(r.pairs.x_row(i)[k], p.hi[k] + 0.15);
    }
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_GE(r.pairs.y_row(i)[k], -0.5);
      EXPECT_LT(r.pairs.y_row(i)[k], 127.5);
    }
    if (i > 0) {
      EXPECT_GE(r.t[i] - r.t[i - 1], 1.0 / 30 - p.timestep_s);  // at most one pair per frame (1 ms steps)
    }
  }
  EXPECT_GT(r.robot_s, 4.0);  // 120 frames at 30 per second, and the settling
}

TEST(EyeArmRecording, TheArmMovesTheHandAcrossTheImage) {
  EyeArmParams p = small();
  p.recordings = 1;
  p.samples = 300;
  const auto r = record_eye_arm(p);
  for (std::size_t j = 0; j < 2; ++j) {
    double lo = 1e9, hi = -1e9;
    for (double v : y_column(r.pairs, j)) lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_GT(hi - lo, 50.0) << j;
  }
}

TEST(EyeArmRecording, DeterministicAndRefusesBadParams) {
  const auto a = record_eye_arm(small()), b = record_eye_arm(small());
  EXPECT_EQ(a.pairs.x, b.pairs.x);
  EXPECT_EQ(a.pairs.y, b.pairs.y);
  EyeArmParams p = small();
  p.lo[2] = 2;
  EXPECT_THROW(record_eye_arm(p), InputError);
  p = small();
  p.samples = 0;
  EXPECT_THROW(record_eye_arm(p), InputError);
}

}  // namespace
}  // namespace cog::pamet
