// The chaos run, short (tests/chaos_run.*; the long one is chaos_bench): a 3-node rack of
// real `cog node` processes, a sequence-numbered stream on every link, for 40 s random
// kills of bodies and shells and one SIGKILL of a whole node that returns from its
// checkpoint. What it asserts is what must hold whatever the timing: nothing lost or
// duplicated between live modules, every node loss seen by both peers and the node back.
#include <gtest/gtest.h>

#include "tests/chaos_run.hpp"

namespace cog::testing {
namespace {

TEST(ChaosProcess, NothingIsLostOrDuplicatedBetweenLiveModules) {
  ChaosOptions o;
  o.name = "chaos_test";
  o.seconds = 40;
  o.node_gap_s = 15;
  o.node_share = 1;  // a node as soon as the gap allows: at 15 s and 30 s
  const auto r = run_chaos(o);
  const auto j = r.to_json();
  EXPECT_TRUE(r.problems.empty()) << j.dump(1);
  ASSERT_EQ(r.ledgers.size(), 6u);
  int kinds[3] = {0, 0, 0};
  for (const auto& f : r.faults) ++kinds[static_cast<int>(f.kind)];
  EXPECT_GT(kinds[0], 0) << "no body kill";
  EXPECT_GT(kinds[1], 0) << "no shell kill";
  EXPECT_GE(kinds[2], 1) << "no node kill";
  for (std::size_t k = 0; k < r.ledgers.size(); ++k) {
    const auto& l = r.ledgers[k];
    EXPECT_GT(l.delivered, 1000u) << r.links[k].name;
    EXPECT_EQ(l.lost_between_live(), 0u) << r.links[k].name << ": " << j["links"][k].dump();
    EXPECT_EQ(l.duplicated, 0u) << r.links[k].name << ": " << j["links"][k].dump();
  }
  for (const auto& n : r.losses) {
    ASSERT_EQ(n.detect_s.size(), 2u);
    for (double d : n.detect_s) EXPECT_GE(d, 0) << n.node << " not seen lost";
  }
}

}  // namespace
}  // namespace cog::testing
