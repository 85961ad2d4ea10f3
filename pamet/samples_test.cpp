#include "pamet/samples.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

TEST(Samples, AddSubsetAndRefusals) {
  SampleSet s;
  EXPECT_TRUE(s.empty());
  add_sample(s, {1, 2}, {3});
  add_sample(s, {4, 5}, {6});
  add_sample(s, {7, 8}, {9});
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.x_at(1), (std::vector<double>{4, 5}));
  EXPECT_EQ(s.y_at(2), (std::vector<double>{9}));
  const auto t = subset(s, {2, 0});
  EXPECT_EQ(t.x, (std::vector<double>{7, 8, 1, 2}));
  EXPECT_EQ(t.y, (std::vector<double>{9, 3}));
  EXPECT_THROW(subset(s, {3}), InputError);
  EXPECT_EQ(y_column(s, 0), (std::vector<double>{3, 6, 9}));
  EXPECT_THROW(y_column(s, 1), InputError);
  // Mismatched dimensions, NaN and empty pairs change nothing.
  EXPECT_THROW(add_sample(s, {1}, {3}), InputError);
  EXPECT_THROW(add_sample(s, {1, 2}, {3, 4}), InputError);
  EXPECT_THROW(add_sample(s, {1, NAN}, {3}), InputError);
  EXPECT_THROW(add_sample(s, {1, 2}, {INFINITY}), InputError);
  EXPECT_THROW(add_sample(s, {}, {3}), InputError);
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.x.size(), 6u);
  EXPECT_NO_THROW(validate(s, "test"));
  EXPECT_THROW(validate(SampleSet{}, "test"), InputError);
  SampleSet ragged = s;
  ragged.y.pop_back();
  EXPECT_THROW(validate(ragged, "test"), InputError);
  EXPECT_NO_THROW(validate_weights(s, {0, 1, 0}, "test"));
  EXPECT_THROW(validate_weights(s, {0, 0, 0}, "test"), InputError);
  EXPECT_THROW(validate_weights(s, {1, -1, 1}, "test"), InputError);
  EXPECT_THROW(validate_weights(s, {1, 1}, "test"), InputError);
  EXPECT_THROW(validate_weights(s, {1, NAN, 1}, "test"), InputError);
}

}  // namespace
}  // namespace cog::pamet
