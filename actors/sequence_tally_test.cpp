#include "actors/sequence_tally.hpp"

#include <gtest/gtest.h>

namespace cog::actors {
namespace {

SequenceTally tally(std::initializer_list<std::uint64_t> ns) {
  SequenceTally t;
  for (auto n : ns) t.see(n);
  return t;
}

TEST(SequenceTally, AnInOrderStreamFromAnyBaselineIsClean) {
  const auto t = tally({7, 8, 9, 10});
  EXPECT_EQ(t.received(), 4u);
  EXPECT_EQ(t.lost() + t.duplicated() + t.reordered(), 0u);
  EXPECT_EQ(t.highest(), 10u);
  EXPECT_EQ(t.summary(), "received=4 lost=0 duplicated=0 reordered=0 highest=10");
}

TEST(SequenceTally, GapsAreLostUntilTheyArriveLate) {
  auto t = tally({0, 1, 4, 5});
  EXPECT_EQ(t.lost(), 2u);
  t.see(2);  // late: reordered, no longer lost
  EXPECT_EQ(t.lost(), 1u);
  EXPECT_EQ(t.reordered(), 1u);
  EXPECT_EQ(t.duplicated(), 0u);
}

TEST(SequenceTally, RepeatsAreDuplicates) {
  const auto t = tally({0, 1, 1, 2, 0, 3, 2});
  EXPECT_EQ(t.duplicated(), 3u);
  EXPECT_EQ(t.lost(), 0u);
  EXPECT_EQ(t.reordered(), 0u);
  EXPECT_EQ(t.received(), 7u);
}

TEST(SequenceTally, AHugeGapStaysCountedButForgetsItsOldestMembers) {
  auto t = tally({0, 10001});
  EXPECT_EQ(t.lost(), 10000u);
  t.see(1);  // forgotten: counts as a duplicate, its loss stays
  EXPECT_EQ(t.duplicated(), 1u);
  t.see(10000);  // still remembered
  EXPECT_EQ(t.reordered(), 1u);
  EXPECT_EQ(t.lost(), 9999u);
  t.see(UINT64_MAX);  // a stranger's jump costs no time
  EXPECT_EQ(t.lost(), 9999u + (UINT64_MAX - 10001 - 1));
}

TEST(SequenceTally, ResumesFromItsCounts) {
  auto t = SequenceTally::resume(tally({0, 1, 3}).counts());
  t.see(4);
  EXPECT_EQ(t.summary(), "received=4 lost=1 duplicated=0 reordered=0 highest=4");
  t.see(2);  // the open gap was not carried
  EXPECT_EQ(t.duplicated(), 1u);
}

}  // namespace
}  // namespace cog::actors
