// The generic kinds sequence and sequence_check on the real module path, in virtual time.
#include "actors/generic_kinds.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "actors/test_runtime.hpp"

namespace cog::actors {
namespace {

using test::op;
using Op = msg::ControlRequest;

std::string status(Runtime& rt, const std::string& name) {
  const auto ls = rt.ls();
  for (const auto& m : ls.modules())
    if (m.spec().name() == name) return m.status();
  ADD_FAILURE() << "no module " << name;
  return "";
}

TEST(SequenceKinds, EveryNumberArrivesOnceAndInOrderAcrossBodyKills) {
  Runtime rt(test::deterministic(), test::generic_kinds());
  ASSERT_TRUE(rt.spawn("sequence", "seq", {{"rate", "100"}}).ok());
  ASSERT_TRUE(rt.spawn("sequence_check", "check").ok());
  ASSERT_TRUE(rt.connect("seq:STATE.out", "check:STATE.in").ok());
  rt.advance(1.0);
  EXPECT_EQ(status(rt, "check"), "received=100 lost=0 duplicated=0 reordered=0 highest=99 refused=0");
  EXPECT_EQ(status(rt, "seq"), "next=100");
  // A killed source goes on from its parameter memory; a killed checker keeps its counts.
  ASSERT_TRUE(op(rt, Op::KILL, "seq").ok());
  ASSERT_TRUE(op(rt, Op::KILL, "check").ok());
  rt.run();
  rt.advance(1.0);
  EXPECT_EQ(status(rt, "check"), "received=200 lost=0 duplicated=0 reordered=0 highest=199 refused=0");
}

TEST(SequenceKinds, GapsAndForeignValuesAreCountedNotTrusted) {
  Runtime rt(test::deterministic(), test::generic_kinds());
  ASSERT_TRUE(rt.spawn("sequence", "seq", {{"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("signal", "junk", {{"shape", "constant"}, {"amp", "-1"}, {"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("sequence_check", "check").ok());
  ASSERT_TRUE(rt.connect("seq:STATE.out", "check:STATE.in").ok());
  rt.advance(0.5);
  ASSERT_TRUE(op(rt, Op::SUSPEND, "seq").ok());
  rt.advance(0.1);
  ASSERT_TRUE(rt.connect("junk:STATE.out", "check:STATE.in").ok());  // -1: not a sequence number
  rt.advance(0.3);
  const auto s = status(rt, "check");
  EXPECT_EQ(s.substr(0, s.find(" highest")), "received=5 lost=0 duplicated=0 reordered=0") << s;
  EXPECT_NE(s.find("refused=3"), std::string::npos) << s;
  EXPECT_FALSE(rt.spawn("sequence", "bad", {{"rate", "0"}}).ok());
}

// file=PATH: every number received appended as a line, across a body kill; a file in no
// folder is refused at spawn.
TEST(SequenceKinds, TheCheckAppendsEachNumberToItsFile) {
  const auto path = ::testing::TempDir() + "sequence_check_" + std::to_string(::getpid()) + ".txt";
  std::remove(path.c_str());
  Runtime rt(test::deterministic(), test::generic_kinds());
  ASSERT_TRUE(rt.spawn("sequence", "seq", {{"rate", "10"}}).ok());
  ASSERT_TRUE(rt.spawn("sequence_check", "check", {{"file", path}}).ok());
  ASSERT_TRUE(rt.connect("seq:STATE.out", "check:STATE.in").ok());
  rt.advance(0.5);
  ASSERT_TRUE(op(rt, Op::KILL, "check").ok());
  rt.run();
  rt.advance(0.5);
  ASSERT_TRUE(op(rt, Op::SUSPEND, "seq").ok());
  rt.run();
  std::ifstream in(path);
  std::vector<std::uint64_t> seen;
  for (std::uint64_t n; in >> n;) seen.push_back(n);
  ASSERT_EQ(seen.size(), 10u) << status(rt, "check");
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], i);
  std::remove(path.c_str());
  const auto bad = rt.spawn("sequence_check", "bad", {{"file", "/no/such/folder/x.txt"}});
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("no folder /no/such/folder"), std::string::npos) << bad.error();
  EXPECT_EQ(status(rt, "check").substr(0, 11), "received=10");
}

}  // namespace
}  // namespace cog::actors

namespace cog::actors {
namespace {

TEST(PulseKind, SendsItsValuesForItsDurationThenZerosThenNothing) {
  Runtime rt(test::deterministic(), test::generic_kinds());
  ASSERT_TRUE(rt.spawn("pulse", "touch", {{"values", "1,0,0.5"}, {"for_s", "0.1"}}).ok());
  ASSERT_TRUE(rt.spawn("accumulator", "acc").ok());
  ASSERT_TRUE(rt.connect("touch:STATE.out", "acc:STATE.in").ok());
  rt.advance(1.0);
  // 50 Hz for 0.1 s: five vectors of values (then the zeros add nothing).
  const auto ls = rt.ls();
  for (const auto& m : ls.modules())
    if (m.spec().name() == "acc") EXPECT_DOUBLE_EQ(std::stod(m.status().substr(m.status().find('=') + 1)), 5.0) << m.status();
  for (const auto* bad : {"", "1,,2", "1,x", "nan"}) EXPECT_FALSE(rt.spawn("pulse", "bad", {{"values", bad}}).ok()) << bad;
  EXPECT_FALSE(rt.spawn("pulse", "bad", {{"values", "1"}, {"for_s", "0"}}).ok());
}

}  // namespace
}  // namespace cog::actors
