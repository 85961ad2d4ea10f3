// The page's HTTP server through real HTTP on loopback, against a real-time node with a
// few generic modules: what it answers, what it refuses, and that a refusal changes nothing.
#include "web/server.hpp"

#include <gtest/gtest.h>
#include <httplib.h>
#include <ifaddrs.h>
#include <arpa/inet.h>
#include <netinet/in.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <thread>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"

namespace cog::web {
namespace {

using nlohmann::json;

actors::KindRegistry& kinds() {
  static actors::KindRegistry k = [] {
    actors::KindRegistry r;
    actors::register_generic_kinds(r);
    return r;
  }();
  return k;
}

struct Node {
  actors::Runtime rt{actors::RuntimeOptions{}, kinds()};
  Node() {
    EXPECT_TRUE(rt.spawn("signal", "src", {{"dim", "2"}, {"rate", "50"}}).ok());
    EXPECT_TRUE(rt.spawn("age", "age").ok());
    EXPECT_TRUE(rt.spawn("accumulator", "acc").ok());
    EXPECT_TRUE(rt.connect("src:STATE.out", "acc:STATE.in").ok());
  }
};

struct Page : ::testing::Test {
  Node node;
  std::unique_ptr<WebServer> server;
  void start(ServerOptions o = {}) {
    o.port = 0;
    server = std::make_unique<WebServer>(node.rt.system(), node.rt.node(), o);
  }
  httplib::Client client() { return httplib::Client("127.0.0.1", server->port()); }
  httplib::Result post(const std::string& body, const std::string& type = "application/json", httplib::Headers h = {}) {
    return client().Post("/api/sok", h, body, type);
  }
  // What a refusal must leave alone: each module's connections and restart count.
  std::string space() {
    auto r = client().Get("/api/ls");
    EXPECT_TRUE(r && r->status == 200);
    std::string out;
    for (const auto& m : json::parse(r->body)["modules"]) out += m["name"].dump() + m["restarts"].dump() + m["connections"].dump();
    return out;
  }
};

json body_of(const httplib::Result& r) { return json::parse(r->body); }

TEST_F(Page, ListsTheModulesAndTheirConnections) {
  start();
  auto r = client().Get("/api/ls");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  std::set<std::string> names;
  const auto ls = body_of(r);
  for (const auto& m : ls["modules"]) names.insert(m["name"].get<std::string>());
  EXPECT_EQ(names, (std::set<std::string>{"acc", "age", "src"}));
  EXPECT_NE(r->body.find("\"src\":\"src:STATE.out\""), std::string::npos) << r->body;
  auto m = client().Get("/api/module?name=acc");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->status, 200);
  EXPECT_EQ(body_of(m)["kind"], "accumulator");
  EXPECT_TRUE(body_of(m).contains("param_memory"));
  auto none = client().Get("/api/module?name=nosuch");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 404);
  EXPECT_NE(body_of(none)["error"].get<std::string>().find("nosuch"), std::string::npos);
}

TEST_F(Page, ServesTheBuiltPageOrSaysItWasNotBuilt) {
  start();  // no assets folder
  auto r = client().Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(r->body.find("not built"), std::string::npos);
  auto missing = client().Get("/api/nothing-here");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_TRUE(body_of(missing).contains("error"));
}

TEST_F(Page, AMismatchedConnectionIsRefusedNamingBothTypes) {
  start();
  const auto before = space();
  auto r = post(R"({"args": ["connect", "src:STATE.out", "age:CTL.adjust"]})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 409);
  const auto err = body_of(r)["error"].get<std::string>();
  EXPECT_NE(err.find("Vector[2]"), std::string::npos) << err;
  EXPECT_NE(err.find("Vector[1]"), std::string::npos) << err;
  EXPECT_EQ(space(), before);
}

TEST_F(Page, MalformedChangesAreRefusedAndChangeNothing) {
  start();
  const auto before = space();
  for (const std::string body : {"kill src", R"({"args": "kill src"})", R"({"args": []})", R"({"args": ["kill", 3]})",
                                 R"({"args": ["frobnicate"]})", R"({"args": ["kill"]})", R"({"args": ["kill", "src", "--node", "1.2.3.4:1"]})",
                                 R"({"args": ["echo", "src:STATE.out"]})", R"({"args": ["connect", "src", "acc:STATE.in"]})",
                                 R"([1, 2])"}) {
    auto r = post(body);
    ASSERT_TRUE(r) << body;
    EXPECT_EQ(r->status, 400) << body << " -> " << r->body;
    EXPECT_FALSE(body_of(r)["error"].get<std::string>().empty()) << body;
  }
  EXPECT_EQ(space(), before);
}

TEST_F(Page, AnOversizedRequestIsRefusedClearly) {
  start();
  const auto before = space();
  const std::string big = R"({"args": ["kill", "src"], "pad": ")" + std::string(100 * 1024, 'x') + "\"}";
  auto r = post(big);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_NE(body_of(r)["error"].get<std::string>().find("too large"), std::string::npos);
  auto uri = client().Get(("/api/module?name=" + std::string(20000, 'a')).c_str());
  ASSERT_TRUE(uri);
  EXPECT_EQ(uri->status, 414);
  EXPECT_EQ(space(), before);
}

TEST_F(Page, WhatAFormOrAForeignPageSendsIsRefused) {
  start();
  const auto before = space();
  auto form = post(R"({"args": ["kill", "src"]})", "text/plain");
  ASSERT_TRUE(form);
  EXPECT_EQ(form->status, 403);
  auto foreign = post(R"({"args": ["kill", "src"]})", "application/json", {{"Origin", "http://evil.example"}});
  ASSERT_TRUE(foreign);
  EXPECT_EQ(foreign->status, 403);
  EXPECT_EQ(space(), before);
}

TEST_F(Page, AKillIsDoneAndTheShellRestartsTheBody) {
  start();
  auto r = post(R"({"args": ["kill", "src"]})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(body_of(r)["ok"], true);
  int restarts = 0;
  for (int i = 0; i < 100 && restarts == 0; ++i) {  // the respawn is asynchronous: wait up to 5 s
    const auto ls = body_of(client().Get("/api/ls"));
    for (const auto& m : ls["modules"])
      if (m["name"] == "src") restarts = m["restarts"];
    if (restarts == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(restarts, 1);
}

// Run control: the robot's time read, its scale changed and paused through the page's API;
// bad words are refused and change nothing.
TEST_F(Page, TheClockIsReadScaledPausedAndRunAgain) {
  start();
  auto c = body_of(client().Get("/api/clock"));
  EXPECT_EQ(c["time_scale"], 1.0);
  EXPECT_EQ(c["paused"], false);
  EXPECT_GE(c["robot_time_s"].get<double>(), 0.0);
  for (const std::string bad : {R"({"args": ["clock", "--scale", "0"]})", R"({"args": ["clock", "--scale", "101"]})",
                                R"({"args": ["clock", "--scale", "fast"]})", R"({"args": ["clock", "--pause", "--run"]})",
                                R"({"args": ["clock"]})", R"({"args": ["clock", "now"]})"}) {
    auto r = post(bad);
    ASSERT_TRUE(r) << bad;
    EXPECT_EQ(r->status, 400) << bad << " -> " << r->body;
  }
  c = body_of(client().Get("/api/clock"));
  EXPECT_EQ(c["time_scale"], 1.0);
  EXPECT_EQ(c["paused"], false);
  auto r = post(R"({"args": ["clock", "--scale", "4", "--pause"]})");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(body_of(r)["time_scale"], 4.0);
  EXPECT_EQ(body_of(r)["paused"], true);
  EXPECT_NE(body_of(r)["text"].get<std::string>().find("time scale x4, paused"), std::string::npos) << r->body;
  const double t = body_of(r)["robot_time_s"];
  EXPECT_EQ(body_of(client().Get("/api/clock"))["robot_time_s"].get<double>(), t);  // paused: it stands still
  r = post(R"({"args": ["clock", "--run"]})");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(body_of(r)["paused"], false);
  double later = t;
  for (int i = 0; i < 100 && later <= t; ++i) later = body_of(client().Get("/api/clock"))["robot_time_s"];
  EXPECT_GT(later, t);  // running again from where it stood
}

// The node lists the checkpoints of its own db: none yet is one line (409), a dump is listed.
TEST(PageCheckpoints, TheNodeListsItsDbsCheckpoints) {
  const auto db = std::filesystem::temp_directory_path() / ("cog-web-ckpt-" + std::to_string(::getpid()));
  std::filesystem::remove_all(db);
  actors::RuntimeOptions o;
  o.node.db_dir = db.string();
  actors::Runtime rt{o, kinds()};
  ASSERT_TRUE(rt.spawn("age", "age").ok());
  ServerOptions so;
  so.port = 0;
  WebServer server(rt.system(), rt.node(), so);
  httplib::Client c("127.0.0.1", server.port());
  auto none = c.Get("/api/checkpoints");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 409);
  EXPECT_NE(json::parse(none->body)["error"].get<std::string>().find("cannot list the checkpoints in " + db.string()),
            std::string::npos) << none->body;
  auto dump = c.Post("/api/sok", R"({"args": ["dump"]})", "application/json");
  ASSERT_TRUE(dump);
  ASSERT_EQ(dump->status, 200) << dump->body;
  auto list = c.Get("/api/checkpoints");
  ASSERT_TRUE(list);
  ASSERT_EQ(list->status, 200) << list->body;
  const auto cps = json::parse(list->body)["checkpoints"];
  ASSERT_EQ(cps.size(), 1u) << list->body;
  EXPECT_EQ(cps[0]["id"], json::parse(dump->body)["checkpoint_id"]);
  EXPECT_EQ(cps[0]["modules"], 1);
  auto words = c.Post("/api/sok", R"({"args": ["checkpoints"]})", "application/json");
  ASSERT_TRUE(words);
  EXPECT_EQ(words->status, 400);  // reading is GET /api/checkpoints
  std::filesystem::remove_all(db);
}

TEST_F(Page, WithATokenAChangeNeedsIt) {
  ServerOptions o;
  o.token = "0123456789abcdef0123";
  start(o);
  const auto before = space();
  auto none = post(R"({"args": ["kill", "src"]})");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 403);
  EXPECT_NE(body_of(none)["error"].get<std::string>().find("access token"), std::string::npos);
  auto wrong = post(R"({"args": ["kill", "src"]})", "application/json", {{"Authorization", "Bearer 0123456789abcdef0124"}});
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 403);
  EXPECT_EQ(space(), before);
  auto right = post(R"({"args": ["suspend", "src"]})", "application/json", {{"Authorization", "Bearer 0123456789abcdef0123"}});
  ASSERT_TRUE(right);
  EXPECT_EQ(right->status, 200) << right->body;
}

// This machine's first non-loopback IPv4 address, or "".
std::string own_address() {
  ifaddrs* ifs = nullptr;
  if (getifaddrs(&ifs) != 0) return "";
  std::string out;
  for (auto* i = ifs; i && out.empty(); i = i->ifa_next) {
    if (!i->ifa_addr || i->ifa_addr->sa_family != AF_INET) continue;
    char buf[INET_ADDRSTRLEN];
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(i->ifa_addr)->sin_addr, buf, sizeof buf);
    if (!is_loopback(buf)) out = buf;
  }
  freeifaddrs(ifs);
  return out;
}

TEST_F(Page, OffLoopbackAChangeWithoutTheTokenIsRefused) {
  const auto addr = own_address();
  if (addr.empty()) GTEST_SKIP() << "no non-loopback address on this machine";
  for (const std::string token : {"", "0123456789abcdef0123"}) {
    ServerOptions o;
    o.host = addr;
    o.token = token;
    start(o);
    httplib::Client c(addr, server->port());
    auto read = c.Get("/api/ls");  // reading is open
    ASSERT_TRUE(read);
    EXPECT_EQ(read->status, 200);
    auto r = c.Post("/api/sok", R"({"args": ["kill", "src"]})", "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 403) << token;
    EXPECT_FALSE(body_of(r)["error"].get<std::string>().empty());
    server.reset();
  }
  start();
  int restarts = 0;
  const auto ls = body_of(client().Get("/api/ls"));
  for (const auto& m : ls["modules"]) restarts += m["restarts"].get<int>();
  EXPECT_EQ(restarts, 0);
}

TEST_F(Page, StreamsAPortAsServerSentEvents) {
  start();
  std::string got;
  int events = 0;
  auto r = client().Get("/api/stream?port=src:STATE.out", [&](const char* data, std::size_t n) {
    got.append(data, n);
    std::size_t pos;
    while ((pos = got.find("\n\n")) != std::string::npos) {
      const auto ev = got.substr(0, pos);
      got.erase(0, pos + 2);
      if (ev.rfind("data: ", 0) != 0) continue;
      const auto j = json::parse(ev.substr(6));
      EXPECT_EQ(j["v"].size(), 2u) << ev;
      ++events;
    }
    return events < 5;  // then the client hangs up and the server ends the tap
  });
  EXPECT_EQ(events, 5);
  auto bad = client().Get("/api/stream?port=src:NOPE");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 404);
  EXPECT_NE(body_of(bad)["error"].get<std::string>().find("NOPE"), std::string::npos);
  auto malformed = client().Get("/api/stream?port=nocolon");
  ASSERT_TRUE(malformed);
  EXPECT_EQ(malformed->status, 400);
}

}  // namespace
}  // namespace cog::web

namespace cog::web {
namespace {

// With the cluster's certificates the page is HTTPS and wants a client certificate the
// cluster CA signed: a tool with one may change sok space, a client without one is not
// served at all.
TEST_F(Page, WithTheClustersCertificatesOnlyItsMembersAreServed) {
  const auto dir = std::filesystem::temp_directory_path() / ("cog-web-certs-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const char* bin = std::getenv("COG_BINARY_DIR");
  ASSERT_NE(bin, nullptr) << "run through ctest";
  const auto cmd = std::string(bin) + "/bin/cog cluster init " + dir.string() + " >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ServerOptions o;
  o.tls = actors::load_tls(dir.string(), "node");
  start(o);
  EXPECT_EQ(server->url().rfind("https://", 0), 0u);
  const auto member = actors::load_tls(dir.string(), "client");
  httplib::SSLClient c("127.0.0.1", server->port(), member.cert, member.key);
  c.enable_server_certificate_verification(false);  // cluster certificates name no host
  auto r = c.Post("/api/sok", R"({"args": ["suspend", "src"]})", "application/json");
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 200) << r->body;
  httplib::SSLClient stranger("127.0.0.1", server->port());
  stranger.enable_server_certificate_verification(false);
  EXPECT_FALSE(stranger.Get("/api/ls"));  // the handshake fails: no certificate
  httplib::Client plain("127.0.0.1", server->port());
  auto p = plain.Post("/api/sok", R"({"args": ["kill", "src"]})", "application/json");
  EXPECT_TRUE(!p || p->status >= 400);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cog::web
