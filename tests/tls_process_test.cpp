// Mutual TLS between real processes on loopback: `cog cluster init` makes the cluster's
// certificates; a node with --certs lets members in (`cog sok`, a second rack node) and
// refuses strangers — a plain CAF client without certificates, a raw TCP connection
// writing garbage, a certificate of another CA — while it keeps serving its members.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/process.hpp"

namespace cog::testing {
namespace {

namespace fs = std::filesystem;

struct Cluster {
  fs::path dir;       // scratch directory of this run
  std::string rack;   // rack file: n1, n2 on loopback
  std::string certs;  // the cluster's certificates
  std::string other;  // another cluster's (another CA, same node names)
  int p1 = 0, p2 = 0;
};

// One scratch cluster per test process (ports from the pid, so parallel runs differ).
const Cluster& cluster() {
  static const Cluster c = [] {
    Cluster c;
    const char* b = std::getenv("COG_BINARY_DIR");
    c.dir = fs::path(b ? b : fs::temp_directory_path().string()) / "scratch" / ("tls_" + std::to_string(getpid()));
    fs::remove_all(c.dir);
    fs::create_directories(c.dir);
    c.p1 = 10000 + (getpid() % 5000) * 2;  // below the ephemeral range (32768+)
    c.p2 = c.p1 + 1;
    c.rack = (c.dir / "rack.textproto").string();
    std::ofstream(c.rack) << "name: \"tlstest\"\n"
                          << "nodes { name: \"n1\" host: \"127.0.0.1\" port: " << c.p1 << " }\n"
                          << "nodes { name: \"n2\" host: \"127.0.0.1\" port: " << c.p2 << " }\n"
                          << "placements { prefix: \"example/sum\" node: \"n2\" }\n";
    c.certs = (c.dir / "certs").string();
    c.other = (c.dir / "other").string();
    for (const auto& d : {c.certs, c.other}) {
      auto r = run_cog({"cluster", "init", d, "--rack", c.rack});
      if (r.exit_code != 0) throw std::runtime_error("cluster init: " + r.err);
    }
    return c;
  }();
  return c;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// Connects over raw TCP, writes garbage, and returns whether the node closed the connection
// within 10 s (it must not answer garbage with anything but a close).
bool garbage_is_dropped(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return false;
  }
  const std::string junk = "GET / HTTP/1.0\r\n\r\n\x16\x03\x01\xff\xff garbage garbage garbage";
  (void)!write(fd, junk.data(), junk.size());
  bool closed = false;
  char buf[512];
  for (int i = 0; i < 100 && !closed; ++i) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 100) > 0) {
      const ssize_t n = read(fd, buf, sizeof buf);
      closed = n <= 0;  // a TLS alert may come first; then the close
    }
  }
  close(fd);
  return closed;
}

TEST(TlsProcess, MembersGetInStrangersAreRefusedAndTheNodeServesOn) {
  const auto& c = cluster();
  Daemon node({"node", "--certs", c.certs, "--name", "n1", "--listen", "127.0.0.1:0", "--example"}, "listening on");
  ASSERT_GT(node.port(), 0) << node.ready_line();
  const std::string addr = "127.0.0.1:" + std::to_string(node.port());

  // A member: ls and spawn.
  auto ls = run_cog({"sok", "ls", "--node", addr, "--certs", c.certs});
  ASSERT_EQ(ls.exit_code, 0) << ls.err;
  EXPECT_NE(ls.out.find("example/sum"), std::string::npos);
  auto sp = run_cog({"sok", "spawn", "accumulator", "member", "--node", addr, "--certs", c.certs});
  EXPECT_EQ(sp.exit_code, 0) << sp.err;

  // A plain CAF client (no certificate, no TLS): refused, cannot spawn.
  auto plain = run_cog({"sok", "spawn", "accumulator", "stranger", "--node", addr});
  EXPECT_NE(plain.exit_code, 0);
  EXPECT_EQ(lines(plain.err), 1) << plain.err;
  EXPECT_NE(plain.err.find("cannot reach a node"), std::string::npos) << plain.err;
  EXPECT_NE(run_cog({"sok", "ls", "--node", addr}).exit_code, 0);

  // Raw TCP garbage: the connection is dropped.
  EXPECT_TRUE(garbage_is_dropped(node.port()));

  // A certificate from another cluster's CA: refused.
  auto foreign = run_cog({"sok", "spawn", "accumulator", "foreigner", "--node", addr, "--certs", c.other});
  EXPECT_NE(foreign.exit_code, 0);
  EXPECT_NE(foreign.err.find("TLS handshake failed"), std::string::npos) << foreign.err;

  // The node serves its members on, and nothing the strangers asked for happened.
  auto after = run_cog({"sok", "ls", "--json", "--node", addr, "--certs", c.certs});
  ASSERT_EQ(after.exit_code, 0) << after.err;
  std::vector<std::string> names;
  for (const auto& m : nlohmann::json::parse(after.out)) names.push_back(m["name"]);
  EXPECT_NE(std::find(names.begin(), names.end(), "member"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "stranger"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "foreigner"), names.end());
  auto echo = run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "2", "--node", addr, "--certs", c.certs});
  EXPECT_EQ(echo.exit_code, 0) << echo.err;
  EXPECT_EQ(lines(echo.out), 2) << echo.out;
}

TEST(TlsProcess, RackNodesMeetOverTlsAndStreamsCross) {
  const auto& c = cluster();
  Daemon n1({"node", "--certs", c.certs, "--rack", c.rack, "--name", "n1"}, "listening on");
  Daemon n2({"node", "--certs", c.certs, "--rack", c.rack, "--name", "n2"}, "listening on");
  auto boot = run_cog({"boot", "--rack", c.rack, "--example", "--certs", c.certs});
  ASSERT_EQ(boot.exit_code, 0) << boot.err;
  // example/sum runs on n2 and sums n1's sine: its stream carries data that crossed TLS.
  const auto a2 = "127.0.0.1:" + std::to_string(c.p2);
  auto echo = run_cog({"sok", "echo", "example/sum:STATE.sum", "--count", "3", "--node", a2, "--certs", c.certs});
  EXPECT_EQ(echo.exit_code, 0) << echo.err;
  EXPECT_EQ(lines(echo.out), 3) << echo.out;
  // Without certificates boot is refused at the first node.
  auto bare = run_cog({"boot", "--rack", c.rack});
  EXPECT_NE(bare.exit_code, 0);
  EXPECT_EQ(lines(bare.err), 1) << bare.err;
}

TEST(TlsProcess, BadCertificatesAndMissingChoicesAreOneClearError) {
  const auto& c = cluster();
  auto refused = [](const std::vector<std::string>& args, const std::string& says) {
    auto r = run_cog(args);
    EXPECT_NE(r.exit_code, 0) << args[0] << " " << says;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  };
  const std::vector<std::string> listen = {"--listen", "127.0.0.1:0"};
  auto node = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = {"node"};
    a.insert(a.end(), extra.begin(), extra.end());
    a.insert(a.end(), listen.begin(), listen.end());
    return a;
  };
  refused(node({}), "--insecure");
  refused(node({"--insecure", "--certs", c.certs}), "exclude each other");
  refused(node({"--certs", (c.dir / "nonesuch").string()}), "cannot read cluster directory");
  refused(node({"--certs", c.rack}), "cannot read cluster directory");  // a file, not a directory
  refused(node({"--certs", c.certs, "--name", "zz"}), "zz.pem");
  // A damaged copy of the cluster: mismatched key, a foreign certificate, garbage.
  const auto bad = c.dir / "bad";
  fs::remove_all(bad);
  fs::copy(c.certs, bad);
  fs::copy_file(fs::path(c.certs) / "n2.key", bad / "n1.key", fs::copy_options::overwrite_existing);
  refused(node({"--certs", bad.string(), "--name", "n1"}), "does not belong to certificate");
  fs::copy_file(fs::path(c.other) / "n2.pem", bad / "n2.pem", fs::copy_options::overwrite_existing);
  fs::copy_file(fs::path(c.other) / "n2.key", bad / "n2.key", fs::copy_options::overwrite_existing);
  refused(node({"--certs", bad.string(), "--name", "n2"}), "not signed by the cluster CA");
  std::ofstream(bad / "client.pem") << "not a certificate\n";
  refused({"sok", "ls", "--node", "127.0.0.1:1", "--certs", bad.string()}, "is not a PEM certificate");
  if (geteuid() != 0) {  // root reads everything
    fs::permissions(bad, fs::perms::none);
    refused(node({"--certs", bad.string(), "--name", "n1"}), "cannot read cluster directory");
    fs::permissions(bad, fs::perms::owner_all);
  }
  // cluster init: never over an existing cluster, never from a rack that does not parse.
  refused({"cluster", "init", c.certs, "--rack", c.rack}, "holds a cluster already");
  const auto partial = c.dir / "partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  std::ofstream(partial / "n2.pem") << "someone's\n";
  refused({"cluster", "init", partial.string(), "--rack", c.rack}, "holds n2.pem already");
  EXPECT_FALSE(fs::exists(partial / "ca.pem"));
  const auto junk = (c.dir / "junk.textproto").string();
  std::ofstream(junk) << "nodes { name: \"a\" host: \"h\" port: 1 }\nbogus: 3\n";
  refused({"cluster", "init", (c.dir / "fresh").string(), "--rack", junk}, "is not a rack textproto");
  EXPECT_FALSE(fs::exists(c.dir / "fresh"));
}

}  // namespace
}  // namespace cog::testing
