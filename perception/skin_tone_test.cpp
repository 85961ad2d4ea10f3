#include "perception/skin_tone.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "perception/test_frames.hpp"

namespace cog::perception {
namespace {
using testing::flat_frame;

TEST(SkinTone, FormulaAgainstHandComputedPixels) {
  // (200,150,120): 38.72 + 43.4 - 11.2725 - 54.6 - 41.328 + 108.72 - 50.1 = 33.5395; x2.5
  EXPECT_NEAR(skin_tone_value(200, 150, 120), 83.84875, 1e-9);
  // (180,120,100): 31.3632 + 39.06 - 7.2144 - 43.68 - 28.7 + 90.6 - 50.1 = 31.3288; x2.5
  EXPECT_NEAR(skin_tone_value(180, 120, 100), 78.322, 1e-9);
  // (240,200,125): 55.7568 + 52.08 - 20.04 - 72.8 - 44.84375 + 113.25 - 50.1 = 33.30305; x2.5
  EXPECT_NEAR(skin_tone_value(240, 200, 125), 83.257625, 1e-9);
  EXPECT_EQ(skin_tone_value(100, 100, 100), 0.0);  // grey fails R > 1.05G
  EXPECT_EQ(skin_tone_value(250, 200, 150), 0.0);  // R must be < 250
  EXPECT_EQ(skin_tone_value(19, 12, 12), 0.0);     // R must be > 20
  EXPECT_EQ(skin_tone_value(200, 90, 120), 0.0);   // R >= 2G
  // (30,25,16): in the box but the polynomial is negative -> clipped to 0
  EXPECT_EQ(skin_tone_value(30, 25, 16), 0.0);
}

TEST(SkinTone, ImageMatchesReferenceOnRandomPixels) {
  cog::Rng rng(7);
  cv::Mat f(128, 128, CV_8UC3);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      // Bias toward skin-like colours so both branches are well exercised.
      const int r = 20 + static_cast<int>(rng.below(236));
      const int g = static_cast<int>(rng.below(static_cast<std::uint64_t>(r) + 1));
      const int b = static_cast<int>(rng.below(static_cast<std::uint64_t>(r) + 1));
      f.at<cv::Vec3b>(y, x) = cv::Vec3b(r, g, b);
    }
  SkinState s;
  compute_skin_tone(f, s.skin, s);
  ASSERT_EQ(s.skin.type(), CV_32F);
  int nonzero = 0, checked = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const cv::Vec3b px = f.at<cv::Vec3b>(y, x);
      const double r = px[0], g = px[1], b = px[2];
      // Skip pixels on a constraint boundary, where float and double may disagree.
      const double eps = 1e-3;
      if (std::abs(r - 1.05 * g) < eps || std::abs(r - 0.9 * b) < eps || std::abs(r - 2 * g) < eps ||
          std::abs(r - 2 * b) < eps)
        continue;
      const double want = skin_tone_value(r, g, b);
      ++checked;
      if (want > 0) ++nonzero;
      ASSERT_NEAR(s.skin.at<float>(y, x), want, 1e-3) << "pixel " << r << "," << g << "," << b;
    }
  EXPECT_GT(checked, 16000);
  EXPECT_GT(nonzero, 1000);
}

TEST(SkinTone, RegionGrowingNeedsASeed) {
  cv::Mat f = flat_frame({60, 120, 200});  // blue: no skin
  // A strong patch (S ~ 83.9) and a weak patch (S below the seed threshold).
  cv::rectangle(f, cv::Rect(10, 10, 20, 16), cv::Scalar(200, 150, 120), cv::FILLED);
  // (120,110,95): 13.9392 + 26.04 - 6.0621 - 40.04 - 25.90175 + 86.07 - 50.1 = 3.94545 -> S = 9.86 (< grow 20)
  cv::rectangle(f, cv::Rect(70, 70, 20, 20), cv::Scalar(120, 110, 95), cv::FILLED);
  SkinParams p;
  SkinState s;
  const auto& r = skin_step(p, s, f);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].centre.x, 19.5, 1e-4);
  EXPECT_NEAR(r[0].centre.y, 17.5, 1e-4);
  EXPECT_EQ(r[0].box, cv::Rect(10, 10, 20, 16));
  EXPECT_NEAR(r[0].strength, 320 * 83.84875 / 255.0, 1e-2);
  // Lowering the grow threshold lets the weak patch join only if it has a seed: it has none.
  p.grow_threshold = 5;
  EXPECT_EQ(skin_step(p, s, f).size(), 1u);
  p.seed_threshold = 5;
  EXPECT_EQ(skin_step(p, s, f).size(), 2u);
}

TEST(SkinTone, BadInputIsRefused) {
  SkinParams p;
  SkinState s;
  EXPECT_THROW(skin_step(p, s, cv::Mat(128, 128, CV_8UC4, cv::Scalar(0))), InputError);
  p.seed_threshold = 10;  // below grow threshold
  EXPECT_THROW(skin_step(p, s, flat_frame({0, 0, 0})), InputError);
  EXPECT_TRUE(s.skin.empty());
}

}  // namespace
}  // namespace cog::perception
