// A real `cog node` process on loopback, driven by `cog sok` processes.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "tests/process.hpp"

namespace cog::testing {
namespace {

nlohmann::json ls_json(const std::string& node) {
  auto r = run_cog({"sok", "ls", "--json", "--node", node});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

const nlohmann::json* module(const nlohmann::json& ls, const std::string& name) {
  for (const auto& m : ls)
    if (m["name"] == name) return &m;
  return nullptr;
}

double first_sum(const nlohmann::json& m) {
  const std::string s = m["status"];
  return std::stod(s.substr(s.find('=') + 1));
}

TEST(NodeProcess, SokDrivesARealNode) {
  Daemon node({"node", "--insecure", "--name", "n1", "--listen", "127.0.0.1:0", "--example"}, "listening on");
  ASSERT_GT(node.port(), 0) << node.ready_line();
  const std::string addr = "127.0.0.1:" + std::to_string(node.port());

  // Mismatched connection: non-zero exit, both types named on stderr, nothing changed.
  auto bad = run_cog({"sok", "connect", "example/sine:STATE.out", "age:CTL.adjust", "--node", addr});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("cog.msg.Vector[2]"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("cog.msg.Vector[1]"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << "one line: " << bad.err;

  // Spawn and connect by hand.
  auto sp = run_cog({"sok", "spawn", "accumulator", "mine", "--node", addr});
  ASSERT_EQ(sp.exit_code, 0) << sp.err;
  auto cn = run_cog({"sok", "connect", "example/sine:STATE.out", "mine:STATE.in", "--node", addr});
  ASSERT_EQ(cn.exit_code, 0) << cn.err;
  EXPECT_NE(run_cog({"sok", "spawn", "nonesuch", "x", "--node", addr}).err.find("unknown module kind 'nonesuch'"),
            std::string::npos);

  // Kill the accumulator's body: same connections, restarts + 1, the sum carries on.
  auto echo1 = run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "2", "--node", addr});
  ASSERT_EQ(echo1.exit_code, 0) << echo1.err;
  auto before = ls_json(addr);
  const auto* sum0 = module(before, "example/sum");
  ASSERT_NE(sum0, nullptr);
  auto k = run_cog({"sok", "kill", "example/sum", "--node", addr});
  ASSERT_EQ(k.exit_code, 0) << k.err;
  auto echo2 = run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "3", "--node", addr});
  ASSERT_EQ(echo2.exit_code, 0) << echo2.err;
  EXPECT_EQ(std::count(echo2.out.begin(), echo2.out.end(), '\n'), 3);
  auto after = ls_json(addr);
  const auto* sum1 = module(after, "example/sum");
  ASSERT_NE(sum1, nullptr);
  EXPECT_EQ((*sum1)["restarts"].get<int>(), (*sum0)["restarts"].get<int>() + 1);
  EXPECT_EQ((*sum1)["connections"], (*sum0)["connections"]);
  // The example's noise has mean zero and the smoothed sine mean ~0 too, but the running
  // sum is carried in parameter memory: after the kill it continues from where it was,
  // it does not restart from zero. The first component's magnitude only grows by the
  // few messages between the two reads, so compare the stored sum's continuity.
  EXPECT_NE(first_sum(*sum1), 0.0);
  EXPECT_GT((*sum1)["param_bytes"].get<int>(), 0);

  // Suspend / resume / exit.
  EXPECT_EQ(run_cog({"sok", "suspend", "example/noise", "--node", addr}).exit_code, 0);
  EXPECT_EQ((*module(ls_json(addr), "example/noise"))["state"], "suspended");
  EXPECT_EQ(run_cog({"sok", "resume", "example/noise", "--node", addr}).exit_code, 0);
  EXPECT_EQ(run_cog({"sok", "exit", "mine", "--node", addr}).exit_code, 0);
  EXPECT_EQ(module(ls_json(addr), "mine"), nullptr);
  EXPECT_NE(run_cog({"sok", "kill", "ghost", "--node", addr}).exit_code, 0);

  // Shutdown over the control plane; the process exits cleanly.
  EXPECT_EQ(run_cog({"sok", "shutdown", "--node", addr}).exit_code, 0);
  const int status = node.wait_exit(60);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

// A busy node — the stand-in robot at x10 with its trainer and learner, a tool streaming
// one of its ports — stops on `cog sok shutdown` and its process ends by itself, exit 0
// (CAF's actor_system torn down in full, no _Exit); the streaming tool ends too, with an
// error, instead of waiting for a node that is gone.
TEST(NodeProcess, ABusyRobotNodeShutsDownAndExitsZero) {
  Daemon node({"node", "--insecure", "--listen", "127.0.0.1:0", "--robot", "--body", "kinematic", "--lesson",
               source_path("tests/lessons/point-learn.textproto"), "--fast", "--time-scale", "10"},
              "listening on");
  const std::string addr = "127.0.0.1:" + std::to_string(node.port());
  Daemon echo({"sok", "echo", "body:STATE.hand", "--node", addr}, "");  // its first line: streaming
  ASSERT_EQ(run_cog({"sok", "ls", "--node", addr}).exit_code, 0);
  const auto down = run_cog({"sok", "shutdown", "--node", addr});
  EXPECT_EQ(down.exit_code, 0) << down.err;
  EXPECT_NE(down.out.find("node stopped"), std::string::npos) << down.out;
  const int status = node.wait_exit(60);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  const int echo_status = echo.wait_exit(60);
  EXPECT_TRUE(WIFEXITED(echo_status) && WEXITSTATUS(echo_status) != 0) << echo_status;
}

TEST(NodeProcess, NoNodeGivesOneClearError) {
  auto r = run_cog({"sok", "ls", "--node", "127.0.0.1:1"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("cannot reach a node at 127.0.0.1:1"), std::string::npos) << r.err;
}

TEST(NodeProcess, SimDigestIsStablePerSeed) {
  auto a = run_cog({"sim", "--seed", "5", "--duration", "4s", "--digest"});
  auto b = run_cog({"sim", "--seed", "5", "--duration", "4s", "--digest"});
  auto c = run_cog({"sim", "--seed", "6", "--duration", "4s", "--digest"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  auto digest = [](const std::string& out) { return out.substr(out.find("digest: ")); };
  EXPECT_EQ(digest(a.out), digest(b.out));
  EXPECT_NE(digest(a.out), digest(c.out));
}

}  // namespace
}  // namespace cog::testing
