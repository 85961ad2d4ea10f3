#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <chrono>
#include <thread>

#include "common/check.hpp"
#include "common/cpu_time.hpp"
#include "common/hash.hpp"
#include "common/rng.hpp"
#include "common/worker.hpp"
#include "common/svg_plot.hpp"

namespace cog {
namespace {

TEST(CpuTime, CountsWorkOnOtherThreads) {
  const double t0 = process_cpu_s();
  std::thread busy([] {
    volatile double x = 0;
    for (long i = 0; i < 20000000; ++i) x = x + 1e-9 * i;
  });
  busy.join();
  const double t1 = process_cpu_s();
  EXPECT_GT(t1, t0);
  EXPECT_GE(process_cpu_s(), t1);
  EXPECT_LT(thread_cpu_s(), process_cpu_s());  // the busy thread's time is not this one's
}

TEST(Worker, RunsEachJobOnItsThreadAndWaitsForIt) {
  Worker w("cog-test");
  EXPECT_FALSE(w.busy());
  w.wait();  // nothing posted: returns at once
  std::thread::id ran_on;
  int n = 0;
  w.post([&] { ran_on = std::this_thread::get_id(), ++n; });
  EXPECT_TRUE(w.busy());
  w.wait();
  EXPECT_FALSE(w.busy());
  EXPECT_EQ(n, 1);
  EXPECT_NE(ran_on, std::this_thread::get_id());
  for (int i = 0; i < 100; ++i) w.post([&] { ++n; });  // each post waits for the last
  w.wait();
  EXPECT_EQ(n, 101);
  w.post([] { throw InputError("bad frame"); });
  EXPECT_THROW(w.wait(), InputError);
  w.post([] { throw InputError("again"); });
  EXPECT_THROW(w.post([&] { ++n; }), InputError);  // the error comes first, the job is dropped
  w.wait();
  EXPECT_EQ(n, 101);
  w.post([&] { std::this_thread::sleep_for(std::chrono::milliseconds(20)), ++n; });  // left in flight
}

TEST(Hash, Fnv1aKnownValues) {
  // Reference values of the FNV-1a specification.
  EXPECT_EQ(fnv1a32(""), 0x811c9dc5u);
  EXPECT_EQ(fnv1a32("a"), 0xe40c292cu);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
}

TEST(Hash, HashedNameIsStableAndFormatted) {
  const auto n = hashed_name("MMod", "mover 3 on STATE.arm");
  EXPECT_EQ(n, hashed_name("MMod", "mover 3 on STATE.arm"));
  EXPECT_NE(n, hashed_name("MMod", "mover 4 on STATE.arm"));
  ASSERT_EQ(n.size(), std::string("_MMod/0x12345678").size());
  EXPECT_EQ(n.substr(0, 8), "_MMod/0x");
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", fnv1a32("mover 3 on STATE.arm"));
  EXPECT_EQ(n.substr(8), buf);
}

TEST(Rng, SameSeedSameStreamOtherSeedOther) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    (void)c;
  }
  EXPECT_NE(Rng(42).next_u64(), c.next_u64());
}

TEST(Rng, PerModuleSeedsDiffer) {
  auto a = Rng::for_module(7, "motor/msprings");
  auto b = Rng::for_module(7, "motor/jlimits");
  auto a2 = Rng::for_module(7, "motor/msprings");
  EXPECT_NE(a.next_u64(), b.next_u64());
  EXPECT_EQ(Rng::for_module(7, "motor/msprings").next_u64(), a2.next_u64());
}

TEST(Rng, DistributionsHaveTheirMoments) {
  Rng r(3);
  double su = 0, sn = 0, sn2 = 0, se = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
    se += r.exponential(4.0);
  }
  EXPECT_NEAR(su / n, 0.5, 0.01);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.02);
  EXPECT_NEAR(se / n, 0.25, 0.005);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) seen.insert(r.below(10));
  EXPECT_EQ(seen.size(), 10u);
}

TEST(Check, RequireThrowsInputErrorWithMessage) {
  try {
    COG_REQUIRE(1 == 2, "bad value " << 7);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad value 7");
  }
  EXPECT_THROW(COG_CHECK(false, "x"), InvariantError);
}

TEST(SvgChart, RendersSeriesAndEllipses) {
  SvgChart c("t", "x", "y");
  c.add(SvgSeries{"line", "#000", {{0, 0}, {1, 2}, {2, 1}}, false});
  c.add(SvgEllipse{0, 0, 2, 1, 0.3, "#f00", "ell"});
  c.marker(1.0, "stage");
  const auto s = c.render();
  EXPECT_NE(s.find("<polyline"), std::string::npos);
  EXPECT_NE(s.find("<ellipse"), std::string::npos);
  EXPECT_NE(s.find(">stage<"), std::string::npos);
  EXPECT_NE(s.find(">line<"), std::string::npos);
}

TEST(SvgChart, MarkerLabelsThatWouldOverlapTakeRowsOfTheirOwn) {
  SvgChart c("t", "robot time (s)", "y");
  c.add(SvgSeries{"line", "#000", {{0, 0}, {100, 1}}, false});
  c.marker(10, "training").marker(11, "test").marker(80, "rest");
  const auto s = c.render();
  auto y_of = [&](const std::string& label) {
    const auto end = s.find(">" + label + "<");
    const auto y = s.rfind(" y='", end);
    return std::stod(s.substr(y + 4));
  };
  EXPECT_LT(y_of("training"), y_of("test"));    // close: the second a row lower
  EXPECT_EQ(y_of("training"), y_of("rest"));    // far apart: the same row
}

}  // namespace
}  // namespace cog
