#include <gtest/gtest.h>

#include <cmath>

#include "actors/arbitrator.hpp"
#include "common/check.hpp"
#include "messages/payloads.pb.h"

namespace cog::actors {
namespace {

Payload vec(double t, std::vector<double> v) { return payload_with_values("cog.msg.Vector", t, v); }
std::vector<double> values(const std::optional<Payload>& p) {
  double t;
  std::vector<double> v;
  EXPECT_TRUE(p.has_value());
  if (p) EXPECT_TRUE(payload_values(*p, t, v));
  return v;
}

TEST(Arbitrator, PigeonholeIsDefaultAndPassesThrough) {
  auto a = make_arbitrator("", {});
  EXPECT_EQ(a->kind(), "pigeonhole");
  EXPECT_EQ(values(a->offer(1, vec(0, {4}), 0)), std::vector<double>{4});
  EXPECT_EQ(values(a->offer(2, vec(0, {5}), 0)), std::vector<double>{5});
}

TEST(Arbitrator, UnknownKindAndBadParamsAreRefused) {
  EXPECT_THROW(make_arbitrator("averaging", {}), InputError);
  EXPECT_THROW(make_arbitrator("grab", {{"timeout", "soon"}}), InputError);
  EXPECT_THROW(make_arbitrator("filter", {{"tau", "-1"}}), InputError);
}

TEST(Arbitrator, AccumulateDeliversRunningSumAndRefusesBadShapes) {
  auto a = make_arbitrator("accumulate", {});
  EXPECT_EQ(values(a->offer(1, vec(0, {1, 2}), 0)), (std::vector<double>{1, 2}));
  EXPECT_EQ(values(a->offer(2, vec(0, {10, 20}), 0)), (std::vector<double>{11, 22}));
  EXPECT_FALSE(a->offer(1, vec(0, {1}), 0).has_value());        // wrong dimension
  EXPECT_FALSE(a->offer(1, vec(0, {NAN, 1}), 0).has_value());   // NaN
  EXPECT_EQ(a->refused(), 2u);
  EXPECT_EQ(values(a->offer(1, vec(0, {1, 1}), 0)), (std::vector<double>{12, 23}));
}

TEST(Arbitrator, FilterLowPassesEachConnectionSeparately) {
  auto a = make_arbitrator("filter", {{"tau", "1"}});
  EXPECT_EQ(values(a->offer(1, vec(0, {0}), 0)), std::vector<double>{0});
  EXPECT_EQ(values(a->offer(2, vec(0, {100}), 0)), std::vector<double>{100});  // own state
  // dt = 1 s, tau = 1 s: y = 0 + (1 - e^-1)(10 - 0)
  EXPECT_NEAR(values(a->offer(1, vec(1, {10}), 1))[0], 10 * (1 - std::exp(-1.0)), 1e-12);
}

TEST(Arbitrator, SubsumptionStrongInhibitsWeakForAWhile) {
  auto a = make_arbitrator("subsumption", {{"order", "boss:OUT,worker:OUT"}, {"inhibit", "0.5"}});
  a->connected(1, "boss:OUT");
  a->connected(2, "worker:OUT");
  EXPECT_TRUE(a->offer(2, vec(0, {1}), 0.0).has_value());   // weak alone passes
  EXPECT_TRUE(a->offer(1, vec(0, {2}), 0.1).has_value());   // strong passes
  EXPECT_FALSE(a->offer(2, vec(0, {3}), 0.3).has_value());  // inhibited until 0.6
  EXPECT_TRUE(a->offer(1, vec(0, {4}), 0.4).has_value());   // strong renews to 0.9
  EXPECT_FALSE(a->offer(2, vec(0, {5}), 0.8).has_value());
  EXPECT_TRUE(a->offer(2, vec(0, {6}), 0.95).has_value());  // released
}

TEST(Arbitrator, WeightedSumUsesWeightsAndDropsStaleSources) {
  auto a = make_arbitrator("weighted_sum", {{"weight.a:OUT", "2"}, {"weight.b:OUT", "-0.5"}, {"stale", "1"}});
  a->connected(1, "a:OUT");
  a->connected(2, "b:OUT");
  EXPECT_EQ(values(a->offer(1, vec(0, {1, 1}), 0)), (std::vector<double>{2, 2}));
  EXPECT_EQ(values(a->offer(2, vec(0, {4, 0}), 0.5)), (std::vector<double>{0, 2}));
  // At t = 1.6 the source a is stale (last heard at 0).
  EXPECT_EQ(values(a->offer(2, vec(0, {2, 2}), 1.6)), (std::vector<double>{-1, -1}));
}

TEST(Arbitrator, GrabHoldsUntilHolderSilentForTimeout) {
  auto a = make_arbitrator("grab", {});  // 60 ms
  EXPECT_TRUE(a->offer(1, vec(0, {1}), 0.000).has_value());
  EXPECT_FALSE(a->offer(2, vec(0, {2}), 0.020).has_value());
  EXPECT_TRUE(a->offer(1, vec(0, {3}), 0.050).has_value());
  EXPECT_FALSE(a->offer(2, vec(0, {4}), 0.100).has_value());  // 50 ms since holder
  EXPECT_TRUE(a->offer(2, vec(0, {5}), 0.111).has_value());   // 61 ms: grabbed
  EXPECT_FALSE(a->offer(1, vec(0, {6}), 0.120).has_value());
}

TEST(Arbitrator, MaskedMergeCombinesSendersBitByBit) {
  auto a = make_arbitrator("masked_merge", {{"stale", "0.2"}});
  msg::MaskedCommand c1;
  c1.set_mask(0b0011);
  for (double v : {1, 2, 0, 0}) c1.add_velocity(v);
  for (double k : {10, 20, 0, 0}) c1.add_stiffness(k);
  msg::MaskedCommand c2;
  c2.set_mask(0b0110);
  for (double v : {0, 7, 8, 0}) c2.add_velocity(v);
  for (double k : {0, 70, 80, 0}) c2.add_stiffness(k);
  a->offer(1, make_payload(c1), 0.0);
  auto out = a->offer(2, make_payload(c2), 0.01);
  ASSERT_TRUE(out);
  auto m = out->as<msg::MaskedCommand>();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->mask(), 0b0111u);
  EXPECT_EQ(m->velocity(0), 1);
  EXPECT_EQ(m->velocity(1), 7);  // newest sender wins the shared bit
  EXPECT_EQ(m->velocity(2), 8);
  EXPECT_EQ(m->stiffness(2), 80);
  // Sender 1 goes stale: only sender 2's bits remain.
  out = a->offer(2, make_payload(c2), 0.5);
  EXPECT_EQ(out->as<msg::MaskedCommand>()->mask(), 0b0110u);
  EXPECT_FALSE(a->offer(3, vec(0, {1}), 0.5).has_value());  // not a MaskedCommand
  EXPECT_EQ(a->refused(), 1u);
}

}  // namespace
}  // namespace cog::actors
