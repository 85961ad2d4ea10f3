// Two real `cog node` processes of one rack on loopback: `cog boot` places the example
// network across them, data crosses nodes, and when one node dies the other runs on and
// lists the lost node's modules as lost.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/process.hpp"

namespace cog::testing {
namespace {

namespace fs = std::filesystem;

const nlohmann::json* module(const nlohmann::json& ls, const std::string& name) {
  for (const auto& m : ls)
    if (m["name"] == name) return &m;
  return nullptr;
}

nlohmann::json ls_json(const std::string& node) {
  auto r = run_cog({"sok", "ls", "--json", "--node", node});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::array();
}

struct Rack {
  std::string file;
  int p1, p2;
};

// Ports from the process id, so parallel runs of the test do not collide.
Rack write_rack() {
  const char* b = std::getenv("COG_BINARY_DIR");
  fs::path dir = fs::path(b ? b : fs::temp_directory_path().string()) / "scratch";
  fs::create_directories(dir);
  Rack r;
  r.p1 = 20000 + (getpid() % 6000) * 2;  // below the ephemeral range (32768+)
  r.p2 = r.p1 + 1;
  r.file = (dir / "rack_test.textproto").string();
  std::ofstream(r.file) << "name: \"test\"\n"
                        << "nodes { name: \"n1\" host: \"127.0.0.1\" port: " << r.p1 << " }\n"
                        << "nodes { name: \"n2\" host: \"127.0.0.1\" port: " << r.p2 << " }\n"
                        << "placements { prefix: \"example/sum\" node: \"n2\" }\n";
  return r;
}

// The rack's two nodes, started, and their addresses.
struct Nodes {
  explicit Nodes(const Rack& r)
      : n1({"node", "--insecure", "--rack", r.file, "--name", "n1"}, "listening on"),
        n2({"node", "--insecure", "--rack", r.file, "--name", "n2"}, "listening on"),
        a1("127.0.0.1:" + std::to_string(r.p1)),
        a2("127.0.0.1:" + std::to_string(r.p2)) {}
  Daemon n1, n2;
  std::string a1, a2;
};

TEST(RackProcess, BootPlacesModulesAcrossNodesAndALostNodeIsMarkedLost) {
  const auto rack = write_rack();
  Nodes nodes(rack);
  auto &n1 = nodes.n1, &n2 = nodes.n2;
  const auto &a1 = nodes.a1, &a2 = nodes.a2;
  auto boot = run_cog({"boot", "--rack", rack.file, "--example"});
  ASSERT_EQ(boot.exit_code, 0) << boot.err;
  EXPECT_NE(boot.out.find("spawned example/sum on n2"), std::string::npos) << boot.out;
  EXPECT_NE(boot.out.find("booted rack test: 2 nodes, 5 modules, 3 connections"), std::string::npos) << boot.out;

  // example/sum lives on n2 and hears example/smooth and example/noise from n1.
  auto echo = run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "5", "--node", a2});
  ASSERT_EQ(echo.exit_code, 0) << echo.err;
  auto ls2 = ls_json(a2);
  ASSERT_NE(module(ls2, "example/sum"), nullptr);
  EXPECT_EQ((*module(ls2, "example/sum"))["node"], "n2");
  EXPECT_EQ((*module(ls2, "example/sum"))["connections"].size(), 2u);
  ASSERT_NE(module(ls2, "example/noise"), nullptr);
  EXPECT_EQ((*module(ls2, "example/noise"))["state"], "remote");
  EXPECT_EQ((*module(ls2, "example/noise"))["node"], "n1");
  EXPECT_EQ(module(ls_json(a1), "example/sum")->at("state"), "remote");

  // kill --shell of example/sum: its supervisor restores it, and n1 re-routes its two
  // connections into example/sum to the new shell.
  auto ks = run_cog({"sok", "kill", "example/sum", "--shell", "--node", a2});
  ASSERT_EQ(ks.exit_code, 0) << ks.err;
  EXPECT_NE(ks.out.find("restarted it with 2 connections"), std::string::npos) << ks.out;
  auto ls3 = ls_json(a2);
  EXPECT_EQ((*module(ls3, "example/sum"))["connections"].size(), 2u) << ls3.dump();
  auto echo3 = run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "3", "--node", a2});
  ASSERT_EQ(echo3.exit_code, 0) << echo3.err;

  // A connection to a module nobody has is refused on the source's node.
  auto bad = run_cog({"sok", "connect", "example/sine:STATE.out", "example/sumx:STATE.in", "--node", a1});
  EXPECT_NE(bad.exit_code, 0);

  // n1 takes a checkpoint of its own modules (their connections to n2 included).
  const auto db = (fs::path(rack.file).parent_path() / "rack_n1_db").string();
  fs::remove_all(db);
  auto dump = run_cog({"sok", "dump", "--db", db, "--node", a1});
  ASSERT_EQ(dump.exit_code, 0) << dump.err;
  EXPECT_NE(dump.out.find("4 modules"), std::string::npos) << dump.out;

  // n1 dies: n2 runs on, n1's modules are lost there.
  n1.stop(SIGKILL);
  n2.wait_for("peer n1 lost");
  auto after = ls_json(a2);
  EXPECT_EQ((*module(after, "example/noise"))["state"], "lost");
  EXPECT_EQ((*module(after, "example/smooth"))["state"], "lost");
  EXPECT_EQ((*module(after, "example/sum"))["state"], "running");
  // n2 still answers the control plane and takes new work.
  EXPECT_EQ(run_cog({"sok", "spawn", "accumulator", "late", "--node", a2}).exit_code, 0);

  // n1 returns from its latest checkpoint; its modules reconnect to example/sum on n2.
  Daemon back({"node", "--insecure", "--rack", rack.file, "--name", "n1", "--db", db, "--restore"}, "listening on");
  // Its restore and its reconnection to n2 race: either line may come first.
  const auto lines = back.wait_for_all({"restored checkpoint", "peer n2 connected"});
  EXPECT_NE(lines[0].find("4 modules, 3 connections"), std::string::npos) << lines[0];
  n2.wait_for("peer n1 connected");
  auto echo2 = run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "5", "--node", a2});
  ASSERT_EQ(echo2.exit_code, 0) << echo2.err;
  auto again = ls_json(a2);
  EXPECT_EQ((*module(again, "example/noise"))["state"], "remote");
  EXPECT_EQ((*module(again, "example/sum"))["connections"].size(), 2u);
  const auto n1ls = ls_json(a1);
  ASSERT_NE(module(n1ls, "example/smooth"), nullptr);
  EXPECT_EQ((*module(n1ls, "example/smooth"))["connections"].size(), 2u);
}

// A frozen peer (SIGSTOP: its sockets stay open and it sends nothing) is lost through the
// heartbeats CAF's middleman sends and its connection timeout (NetOptions), not through
// TCP's timeouts (hours); thawed (SIGCONT), it is back and its modules serve again.
TEST(RackProcess, AFrozenPeerIsLostByItsSilenceAndReturnsWhenThawed) {
  const auto rack = write_rack();
  Nodes nodes(rack);
  auto &n1 = nodes.n1, &n2 = nodes.n2;
  const auto &a1 = nodes.a1, &a2 = nodes.a2;
  ASSERT_EQ(run_cog({"boot", "--rack", rack.file, "--example"}).exit_code, 0);
  n1.drain();
  ASSERT_EQ(kill(n2.pid(), SIGSTOP), 0);
  n1.wait_for("peer n2 lost", 60);
  EXPECT_EQ((*module(ls_json(a1), "example/sum"))["state"], "lost");
  ASSERT_EQ(kill(n2.pid(), SIGCONT), 0);
  n1.wait_for("peer n2 connected", 60);
  n2.wait_for("peer n1 connected", 60);
  EXPECT_EQ((*module(ls_json(a1), "example/sum"))["state"], "remote");
  auto echo = run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "3", "--node", a2});
  EXPECT_EQ(echo.exit_code, 0) << echo.err;
}

TEST(RackProcess, BadRackFilesAreRefusedInOneLine) {
  const char* b = std::getenv("COG_BINARY_DIR");
  fs::path f = fs::path(b ? b : fs::temp_directory_path().string()) / "scratch" / "bad_rack.textproto";
  fs::create_directories(f.parent_path());
  for (const std::string& text : {std::string("nodes { name: \"a\" host: \"127.0.0.1\" port: 1 }\nbogus: 3\n"),
                                  std::string("nodes { name: \"a\" host: \"h\" port: 1 } nodes { name: \"a\" host: \"h\" port: 2 }"),
                                  std::string("nodes { name: \"a\" host: \"h\" port: 1 } placements { prefix: \"x\" node: \"b\" }")}) {
    std::ofstream(f) << text;
    auto r = run_cog({"node", "--insecure", "--rack", f.string(), "--name", "a"});
    EXPECT_NE(r.exit_code, 0) << text;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  std::ofstream(f) << "nodes { name: \"a\" host: \"127.0.0.1\" port: 1 }";
  auto r = run_cog({"node", "--insecure", "--rack", f.string(), "--name", "zz"});
  EXPECT_NE(r.err.find("no node 'zz' in the rack (nodes: a)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cog::testing
