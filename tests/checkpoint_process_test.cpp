// Checkpoints across real processes: a `cog node` is dumped, killed, and a fresh node
// restores the same sok space; the accumulator's sum carries on. Plus the checkpoint
// command line, bad stores, and `kill --hold` ended by `resume`.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/process.hpp"

namespace cog::testing {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const char* b = std::getenv("COG_BINARY_DIR");
  fs::path p = fs::path(b ? b : fs::temp_directory_path().string()) / "scratch" / ("ckproc_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

nlohmann::json ls_json(const std::string& node) {
  auto r = run_cog({"sok", "ls", "--json", "--node", node});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::array();
}

// What must survive a restore: names, kinds, nodes, params, ports and connections.
nlohmann::json shape(const nlohmann::json& ls) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : ls) {
    // Incoming connections are re-made in record order, not first-made order: compare as sets.
    std::vector<std::string> conns;
    for (const auto& c : m["connections"]) conns.push_back(c.dump());
    std::sort(conns.begin(), conns.end());
    out.push_back({{"name", m["name"]}, {"kind", m["kind"]}, {"node", m["node"]}, {"params", m["params"]},
                   {"ports", m["ports"]}, {"connections", conns}});
  }
  return out;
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

std::string addr_of(const Daemon& d) { return "127.0.0.1:" + std::to_string(d.port()); }

TEST(CheckpointProcess, DumpKillFreshNodeRestore) {
  const auto db = scratch("db");
  nlohmann::json before;
  double frozen = 0;
  {
    Daemon node({"node", "--insecure", "--name", "n1", "--listen", "127.0.0.1:0", "--example", "--db", db}, "listening on");
    const auto addr = addr_of(node);
    ASSERT_EQ(run_cog({"sok", "spawn", "signal", "one", "shape=constant", "rate=100", "--node", addr}).exit_code, 0);
    ASSERT_EQ(run_cog({"sok", "spawn", "accumulator", "mine", "--node", addr}).exit_code, 0);
    ASSERT_EQ(run_cog({"sok", "connect", "one:STATE.out", "mine:STATE.in", "--node", addr}).exit_code, 0);
    // 50 sums seen: the sum is at least 50 (one per message of 1.0).
    ASSERT_EQ(run_cog({"sok", "echo", "mine:STATE.sum", "--count", "50", "--node", addr}).exit_code, 0);
    // Freeze the sum, so the value dumped is the value read.
    ASSERT_EQ(run_cog({"sok", "suspend", "one", "--node", addr}).exit_code, 0);
    auto d = run_cog({"sok", "dump", "--node", addr});  // into the node's --db
    ASSERT_EQ(d.exit_code, 0) << d.err;
    EXPECT_NE(d.out.find("checkpoint 1: 7 modules"), std::string::npos) << d.out;
    before = ls_json(addr);
    frozen = first_sum(*module(before, "mine"));
    EXPECT_GE(frozen, 50.0);
    EXPECT_EQ(node.stop(SIGKILL) & 0x7f, SIGKILL);  // the node dies without a word
  }
  auto ls = run_cog({"checkpoint", "ls", "--db", db});
  ASSERT_EQ(ls.exit_code, 0) << ls.err;
  EXPECT_EQ(ls.out.rfind("1  robot_time=", 0), 0u) << ls.out;
  EXPECT_NE(ls.out.find("modules=7"), std::string::npos) << ls.out;

  Daemon fresh({"node", "--insecure", "--name", "n1", "--listen", "127.0.0.1:0"}, "listening on");
  const auto addr = addr_of(fresh);
  EXPECT_EQ(ls_json(addr).size(), 0u);
  auto r = run_cog({"sok", "restore", "--db", db, "--node", addr});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("restored checkpoint 1: 7 modules, 4 connections"), std::string::npos) << r.out;
  auto after = ls_json(addr);
  EXPECT_EQ(shape(after), shape(before));
  // The sum carries on from the dumped value (a fresh accumulator would start near zero).
  EXPECT_GE(first_sum(*module(after, "mine")), frozen);

  // A second restore into the same node is refused: the names are taken; nothing changes.
  auto again = run_cog({"sok", "restore", "--db", db, "--node", addr});
  EXPECT_NE(again.exit_code, 0);
  EXPECT_NE(again.err.find("already running here"), std::string::npos) << again.err;
  EXPECT_EQ(std::count(again.err.begin(), again.err.end(), '\n'), 1) << again.err;
  EXPECT_EQ(shape(ls_json(addr)), shape(before));

  // checkpoint rm: a bad id is refused, a good one removes it.
  EXPECT_NE(run_cog({"checkpoint", "rm", "x1", "--db", db}).exit_code, 0);
  EXPECT_NE(run_cog({"checkpoint", "rm", "7", "--db", db}).exit_code, 0);
  EXPECT_EQ(run_cog({"checkpoint", "rm", "1", "--db", db}).exit_code, 0);
  EXPECT_EQ(run_cog({"checkpoint", "ls", "--db", db}).out, "");
}

TEST(CheckpointProcess, BadStoresGiveOneClearLine) {
  const auto garbage = scratch("garbage");
  { std::ofstream(garbage + "/CURRENT") << "junk\n"; }
  Daemon node({"node", "--insecure", "--name", "n1", "--listen", "127.0.0.1:0", "--example"}, "listening on");
  const auto addr = addr_of(node);
  const auto before = ls_json(addr);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"sok", "restore", "--db", garbage, "--node", addr},
           {"sok", "dump", "--db", garbage, "--node", addr},
           {"sok", "restore", "--id", "0", "--node", addr},
           {"checkpoint", "ls", "--db", garbage},
           {"checkpoint", "ls", "--db", garbage + "/none"}}) {
    auto r = run_cog(args);
    EXPECT_NE(r.exit_code, 0) << args[1];
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(garbage + "/none"));
  EXPECT_EQ(shape(ls_json(addr)), shape(before));
}

TEST(CheckpointProcess, HeldBodyIsEndedByResume) {
  Daemon node({"node", "--insecure", "--name", "n1", "--listen", "127.0.0.1:0", "--example"}, "listening on");
  const auto addr = addr_of(node);
  ASSERT_EQ(run_cog({"sok", "kill", "example/sum", "--hold", "--node", addr}).exit_code, 0);
  EXPECT_EQ((*module(ls_json(addr), "example/sum"))["state"], "held");
  ASSERT_EQ(run_cog({"sok", "resume", "example/sum", "--node", addr}).exit_code, 0);
  const auto m = *module(ls_json(addr), "example/sum");
  EXPECT_EQ(m["state"], "running");
  EXPECT_EQ(m["restarts"], 1);
}

TEST(CheckpointProcess, KilledShellIsRestoredByItsSupervisor) {
  Daemon node({"node", "--insecure", "--name", "n1", "--listen", "127.0.0.1:0", "--example"}, "listening on");
  const auto addr = addr_of(node);
  ASSERT_EQ(run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "5", "--node", addr}).exit_code, 0);
  const auto before = ls_json(addr);
  auto k = run_cog({"sok", "kill", "example/sum", "--shell", "--node", addr});
  ASSERT_EQ(k.exit_code, 0) << k.err;
  EXPECT_EQ(k.out, "killed example/sum's shell; its supervisor restarted it with 2 connections\n");
  const auto after = ls_json(addr);
  EXPECT_EQ(shape(after), shape(before));
  EXPECT_EQ((*module(after, "example/sum"))["state"], "running");
  EXPECT_GT((*module(after, "example/sum"))["param_bytes"].get<int>(), 0);
  // Data flows again through the re-made connections.
  EXPECT_EQ(run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "3", "--node", addr}).exit_code, 0);
  auto t = run_cog({"sok", "tree", "--node", addr});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(t.out.rfind("node n1 [one_for_one]", 0), 0u) << t.out;
  EXPECT_NE(t.out.find("example/sum worker transient restarts=1"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("example/noise worker transient restarts=0"), std::string::npos) << t.out;
}

}  // namespace
}  // namespace cog::testing
