// The chaos run's accounting on hand-made records: each count and each loss window's cause.
#include "tests/chaos_ledger.hpp"

#include <gtest/gtest.h>

namespace cog::testing {
namespace {

const LinkSpec kLink{"n1-n2", "n1/seq/n1-n2", "n2/chk/n1-n2", "n1", "n2", 50};

// Numbers from..to (inclusive), read 0.02 s apart from `t`.
void add(std::vector<Arrival>& v, std::uint64_t from, std::uint64_t to, double& t) {
  for (auto n = from; n <= to; ++n) v.push_back({n, t += 0.02});
}

TEST(ChaosLedger, AWholeStreamHasNothingToReport) {
  std::vector<Arrival> a;
  double t = 0;
  add(a, 3, 102, t);  // 0..2 went out before the connection was made
  const auto l = account(kLink, a, 103, {});
  EXPECT_EQ(l.sent, 100u);
  EXPECT_EQ(l.delivered, 100u);
  EXPECT_EQ(l.lost + l.duplicated + l.replayed + l.reordered, 0u);
  EXPECT_TRUE(l.windows.empty());
}

TEST(ChaosLedger, AGapWhileTheReceiversNodeWasDownIsPutDownToIt) {
  std::vector<Arrival> a;
  double t = 0;
  add(a, 0, 99, t);  // up to t = 2.0
  t = 5.0;
  add(a, 250, 299, t);  // back at 5.02: 150 numbers (3 s) lost
  const Fault down{Fault::Kind::node, "n2", 2.1, 4.9};
  const auto l = account(kLink, a, 300, {down});
  ASSERT_EQ(l.windows.size(), 1u);
  EXPECT_EQ(l.windows[0].first, 100u);
  EXPECT_EQ(l.windows[0].count, 150u);
  EXPECT_DOUBLE_EQ(l.windows[0].seconds, 3.0);
  EXPECT_EQ(l.windows[0].cause, "node n2");
  EXPECT_EQ(l.lost, 150u);
  EXPECT_EQ(l.lost_between_live(), 0u);
  // A fault on another node explains nothing: the same gap is a loss between live modules.
  const auto other = account(kLink, a, 300, {Fault{Fault::Kind::node, "n3", 2.1, 4.9}});
  EXPECT_EQ(other.windows[0].cause, "live");
  EXPECT_EQ(other.lost_between_live(), 150u);
  // So is a gap while a body was down (a body's kill must lose nothing).
  const auto body = account(kLink, a, 300, {Fault{Fault::Kind::body, "n2/chk/n1-n2", 2.1, 2.2}});
  EXPECT_EQ(body.windows[0].cause, "body n2/chk/n1-n2");
  EXPECT_EQ(body.lost_between_live(), 150u);
}

TEST(ChaosLedger, ASendersReplayFromItsCheckpointIsReplayedNotDuplicated) {
  std::vector<Arrival> a;
  double t = 0;
  add(a, 0, 99, t);
  t = 6.0;
  add(a, 80, 149, t);  // its node back from a checkpoint at 80: 80..99 again
  const auto l = account(kLink, a, 150, {Fault{Fault::Kind::node, "n1", 2.1, 5.9}});
  EXPECT_EQ(l.replayed, 20u);
  EXPECT_EQ(l.duplicated, 0u);
  EXPECT_EQ(l.lost, 0u);
  EXPECT_EQ(l.delivered, 150u);
  // Without a restore of the sender's node the same numbers are duplicates.
  const auto d = account(kLink, a, 150, {Fault{Fault::Kind::node, "n2", 2.1, 5.9}});
  EXPECT_EQ(d.duplicated, 20u);
  EXPECT_EQ(d.replayed, 0u);
}

TEST(ChaosLedger, ALateNumberIsReorderedAndAMissingTailIsLost) {
  std::vector<Arrival> a{{0, 0.1}, {1, 0.2}, {3, 0.3}, {2, 0.4}, {4, 0.5}};
  const auto l = account(kLink, a, 8, {});
  EXPECT_EQ(l.reordered, 1u);
  EXPECT_EQ(l.delivered, 5u);
  ASSERT_EQ(l.windows.size(), 1u);  // 5, 6, 7 never came
  EXPECT_EQ(l.windows[0].first, 5u);
  EXPECT_EQ(l.windows[0].count, 3u);
  EXPECT_EQ(l.windows[0].cause, "live");
  EXPECT_EQ(account(kLink, {}, 10, {}).lost, 10u);
}

}  // namespace
}  // namespace cog::testing
