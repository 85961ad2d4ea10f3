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

#include <openssl/ssl.h>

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
                          << "placements { prefix: \"example/sum\" node: \"n2\" }\n"
                          << "placements { prefix: \"stream/check\" node: \"n2\" }\n";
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

// A raw TCP connection to loopback:port (-1 if refused).
int tcp_to(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// Connects over raw TCP, writes garbage, and returns whether the node closed the connection
// within 10 s (it must not answer garbage with anything but a close).
bool garbage_is_dropped(int port) {
  const int fd = tcp_to(port);
  if (fd < 0) return false;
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

// A member's TLS client that completes the handshake and hangs up without a close_notify,
// as a tool that exits does; returns whether the handshake completed.
bool tls_hang_up(int port, const std::string& certs) {
  std::unique_ptr<SSL_CTX, decltype(&SSL_CTX_free)> ctx(SSL_CTX_new(TLS_client_method()), SSL_CTX_free);
  if (!ctx || SSL_CTX_use_certificate_chain_file(ctx.get(), (certs + "/client.pem").c_str()) != 1 ||
      SSL_CTX_use_PrivateKey_file(ctx.get(), (certs + "/client.key").c_str(), SSL_FILETYPE_PEM) != 1 ||
      SSL_CTX_load_verify_locations(ctx.get(), (certs + "/ca.pem").c_str(), nullptr) != 1)
    return false;
  SSL_CTX_set_verify(ctx.get(), SSL_VERIFY_PEER, nullptr);
  const int fd = tcp_to(port);
  if (fd < 0) return false;
  SSL* ssl = SSL_new(ctx.get());
  SSL_set_fd(ssl, fd);
  const bool ok = SSL_connect(ssl) == 1;
  close(fd);  // no SSL_shutdown: the node sees an unexpected EOF
  SSL_free(ssl);
  return ok;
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

// The defect of issue 15: every tool that left a TLS node (no close_notify) made it drop
// its healthy link to the other rack node (caf-openssl's stale OpenSSL error queue, see
// actors/tls.hpp), so peers flapped lost/connected and streams between them lost messages.
TEST(TlsProcess, ToolsAndStrangersNeverMakeALivePeerLookLostNorLoseAMessage) {
  const auto& c = cluster();
  Daemon n1({"node", "--certs", c.certs, "--rack", c.rack, "--name", "n1"}, "listening on");
  Daemon n2({"node", "--certs", c.certs, "--rack", c.rack, "--name", "n2"}, "listening on");
  const auto a1 = "127.0.0.1:" + std::to_string(c.p1);
  const auto a2 = "127.0.0.1:" + std::to_string(c.p2);
  auto tool = [&](std::vector<std::string> args, const std::string& node) {
    args.insert(args.end(), {"--node", node, "--certs", c.certs});
    return args;
  };
  auto boot = run_cog({"boot", "--rack", c.rack, "--example", "--certs", c.certs});
  ASSERT_EQ(boot.exit_code, 0) << boot.err;
  // A numbered stream from n1 to n2, 100 messages a second.
  ASSERT_EQ(run_cog(tool({"sok", "spawn", "sequence", "stream/seq", "rate=100"}, a1)).exit_code, 0);
  ASSERT_EQ(run_cog(tool({"sok", "spawn", "sequence_check", "stream/check"}, a2)).exit_code, 0);
  auto conn = run_cog(tool({"sok", "connect", "stream/seq:STATE.out", "stream/check:STATE.in"}, a1));
  ASSERT_EQ(conn.exit_code, 0) << conn.err;
  ASSERT_EQ(run_cog(tool({"sok", "echo", "stream/check:STATE.stats", "--count", "1"}, a2)).exit_code, 0);
  auto check_status = [&] {
    auto r = run_cog(tool({"sok", "ls", "--json"}, a2));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for (const auto& m : nlohmann::json::parse(r.exit_code == 0 ? r.out : "[]"))
      if (m["name"] == "stream/check") return m["status"].get<std::string>();
    return std::string("no stream/check");
  };
  const auto highest = [](const std::string& st) { return std::stoull(st.substr(st.find("highest=") + 8)); };
  const auto before = check_status();

  // 100 tool connections, four at a time, to both nodes; strangers between the rounds.
  int tools = 0, lost_listings = 0;
  std::string first_lost;
  for (int round = 0; round < 25; ++round) {
    std::vector<std::vector<std::string>> batch;
    for (int i = 0; i < 4; ++i) batch.push_back(tool({"sok", "ls", "--json"}, i % 2 ? a1 : a2));
    for (const auto& r : run_cogs(batch)) {
      ++tools;
      ASSERT_EQ(r.exit_code, 0) << r.err;
      for (const auto& m : nlohmann::json::parse(r.out))
        if (m["state"] == "lost" && lost_listings++ == 0) first_lost = "tool " + std::to_string(tools) + ": " + m.dump();
    }
    if (round % 5 == 0) {
      EXPECT_TRUE(tls_hang_up(c.p2, c.certs));
      EXPECT_TRUE(garbage_is_dropped(c.p2));
      EXPECT_NE(run_cog({"sok", "ls", "--node", a2, "--certs", c.other}).exit_code, 0);  // another CA
    }
  }
  EXPECT_EQ(tools, 100);
  EXPECT_EQ(lost_listings, 0) << "first: " << first_lost;
  const auto after = check_status();
  EXPECT_EQ(after.substr(after.find(" lost=")), " lost=0 duplicated=0 reordered=0 highest=" +
                                                    std::to_string(highest(after)) + " refused=0")
      << after;
  EXPECT_GT(highest(after), highest(before)) << before << " → " << after;  // it flowed all along
  const auto log1 = n1.drain(), log2 = n2.drain();
  EXPECT_EQ(log1.find("lost"), std::string::npos) << log1;
  EXPECT_EQ(log2.find("lost"), std::string::npos) << log2;

  // A peer that really dies is still reported lost at once.
  n1.stop(SIGKILL);
  EXPECT_NO_THROW(n2.wait_for("peer n1 lost", 5));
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
