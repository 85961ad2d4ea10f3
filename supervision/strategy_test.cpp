#include "supervision/strategy.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::supervision {
namespace {

using V = std::vector<std::size_t>;
constexpr auto P = RestartType::permanent;
constexpr auto Tr = RestartType::transient;
constexpr auto Te = RestartType::temporary;

TEST(ShouldRestart, OtpMatrix) {
  EXPECT_TRUE(should_restart(P, ExitKind::normal));
  EXPECT_TRUE(should_restart(P, ExitKind::shutdown));
  EXPECT_TRUE(should_restart(P, ExitKind::crash));
  EXPECT_FALSE(should_restart(Tr, ExitKind::normal));
  EXPECT_FALSE(should_restart(Tr, ExitKind::shutdown));
  EXPECT_TRUE(should_restart(Tr, ExitKind::crash));
  EXPECT_FALSE(should_restart(Te, ExitKind::normal));
  EXPECT_FALSE(should_restart(Te, ExitKind::shutdown));
  EXPECT_FALSE(should_restart(Te, ExitKind::crash));
}

// Children a(P) b(Tr) c(Te) d(P), b is dead.
std::vector<ChildView> four() { return {{P, true}, {Tr, false}, {Te, true}, {P, true}}; }

TEST(PlanRestart, OneForOneRestartsOnlyTheDeadChild) {
  auto p = plan_restart(Strategy::one_for_one, four(), 1, ExitKind::crash);
  EXPECT_TRUE(p.restart);
  EXPECT_EQ(p.stop, V{});
  EXPECT_EQ(p.start, V{1});
  EXPECT_EQ(p.remove, V{});
}

TEST(PlanRestart, OneForAllStopsOthersInReverseAndDropsTemporaries) {
  auto p = plan_restart(Strategy::one_for_all, four(), 1, ExitKind::crash);
  EXPECT_TRUE(p.restart);
  EXPECT_EQ(p.stop, (V{3, 2, 0}));
  EXPECT_EQ(p.start, (V{0, 1, 3}));
  EXPECT_EQ(p.remove, V{2});
}

TEST(PlanRestart, RestForOneTouchesOnlyLaterChildren) {
  auto p = plan_restart(Strategy::rest_for_one, four(), 1, ExitKind::crash);
  EXPECT_EQ(p.stop, (V{3, 2}));
  EXPECT_EQ(p.start, (V{1, 3}));
  EXPECT_EQ(p.remove, V{2});
  // Last child dies: nothing after it.
  auto q = plan_restart(Strategy::rest_for_one, {{P, true}, {P, false}}, 1, ExitKind::normal);
  EXPECT_EQ(q.stop, V{});
  EXPECT_EQ(q.start, V{1});
}

TEST(PlanRestart, StoppedSiblingsAreStartedAgainButNotStopped) {
  // c is a permanent child that was terminated earlier (not running).
  std::vector<ChildView> kids{{P, false}, {P, true}, {P, false}};
  auto p = plan_restart(Strategy::one_for_all, kids, 0, ExitKind::crash);
  EXPECT_EQ(p.stop, V{1});
  EXPECT_EQ(p.start, (V{0, 1, 2}));
}

TEST(PlanRestart, NoRestartKeepsOrDropsTheSpec) {
  auto p = plan_restart(Strategy::one_for_all, four(), 1, ExitKind::normal);  // transient, normal
  EXPECT_FALSE(p.restart);
  EXPECT_EQ(p.stop, V{});
  EXPECT_EQ(p.start, V{});
  EXPECT_EQ(p.remove, V{});
  std::vector<ChildView> kids{{P, true}, {Te, false}};
  auto q = plan_restart(Strategy::one_for_all, kids, 1, ExitKind::crash);  // temporary never
  EXPECT_FALSE(q.restart);
  EXPECT_EQ(q.remove, V{1});
  EXPECT_EQ(q.stop, V{});
}

TEST(PlanRestart, SimpleOneForOneIsOneForOne) {
  std::vector<ChildView> kids{{Tr, true}, {Tr, false}, {Tr, true}};
  auto p = plan_restart(Strategy::simple_one_for_one, kids, 1, ExitKind::crash);
  EXPECT_EQ(p.stop, V{});
  EXPECT_EQ(p.start, V{1});
}

TEST(PlanRestart, OutOfRangeIsRefused) {
  EXPECT_THROW(plan_restart(Strategy::one_for_one, four(), 4, ExitKind::crash), InputError);
  EXPECT_THROW(plan_restart(Strategy::one_for_one, {}, 0, ExitKind::crash), InputError);
}

TEST(ShutdownOrder, RunningChildrenInReverse) {
  EXPECT_EQ(shutdown_order(four()), (V{3, 2, 0}));
  EXPECT_EQ(shutdown_order({}), V{});
}

TEST(Names, RoundTripAndRefuseUnknown) {
  for (auto s : {Strategy::one_for_one, Strategy::one_for_all, Strategy::rest_for_one,
                 Strategy::simple_one_for_one})
    EXPECT_EQ(parse_strategy(to_string(s)), s);
  for (auto r : {P, Tr, Te}) EXPECT_EQ(parse_restart_type(to_string(r)), r);
  EXPECT_THROW(parse_strategy("one_for_two"), InputError);
  EXPECT_THROW(parse_restart_type("sometimes"), InputError);
}

TEST(Flags, InvalidFlagsAreRefused) {
  SupervisorFlags f;
  EXPECT_NO_THROW(validate(f));
  f.max_restarts = -1;
  EXPECT_THROW(validate(f), InputError);
  f = {};
  f.period_s = 0;
  EXPECT_THROW(validate(f), InputError);
  f = {};
  f.name = "";
  EXPECT_THROW(validate(f), InputError);
  f = {};
  f.tree_timeout_s = -1;
  EXPECT_THROW(validate(f), InputError);
}

}  // namespace
}  // namespace cog::supervision
