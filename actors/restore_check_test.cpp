#include "actors/restore_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "common/check.hpp"

namespace cog::actors {
namespace {

// Kinds: "src" (out STATE.out Vector[1]), "dst" (in STATE.in Vector[1]), "wide" (in
// STATE.in Vector[2]), "world" (provides "svc"), "glue" (needs "svc").
KindRegistry kinds() {
  KindRegistry k;
  auto kind = [&](const std::string& name, std::vector<msg::PortDecl> ports) {
    ModuleKind m{name, name, [ports](const msg::ModuleSpec& s) {
                   COG_REQUIRE(s.params().count("bad") == 0, s.name() << ": bad parameter");
                   ModuleDecl d;
                   d.ports = ports;
                   return d;
                 },
                 [](const msg::ModuleSpec&) { return std::unique_ptr<Body>{}; }};  // never spawned here
    return m;
  };
  k.add(kind("src", {outport("STATE.out", vector_type(1))}));
  k.add(kind("dst", {inport("STATE.in", vector_type(1))}));
  k.add(kind("wide", {inport("STATE.in", vector_type(2))}));
  auto world = kind("world", {});
  world.provides = "svc";
  k.add(world);
  auto glue = kind("glue", {});
  glue.needs = [](const msg::ModuleSpec&) { return std::string("svc"); };
  k.add(glue);
  return k;
}

msg::ModuleRecord record(const std::string& kind, const std::string& name) {
  msg::ModuleRecord r;
  r.mutable_spec()->set_kind(kind);
  r.mutable_spec()->set_name(name);
  return r;
}

void link(msg::ModuleRecord& r, const std::string& dst) {
  auto* c = r.add_connections();
  c->set_src_module(r.spec().name());
  c->set_src_port("STATE.out");
  c->set_dst_module(dst);
  c->set_dst_port("STATE.in");
}

struct Node {
  KindRegistry k = kinds();
  std::map<std::string, std::pair<msg::ModuleSpec, ModuleDecl>> here;
  std::vector<std::string> placed_elsewhere;
  bool service = false;
  RestoreView view() {
    RestoreView v;
    v.kinds = &k;
    v.node_name = "n1";
    v.running = [this](const std::string& n) -> const ModuleDecl* {
      auto it = here.find(n);
      return it == here.end() ? nullptr : &it->second.second;
    };
    v.running_specs = [this] {
      std::vector<msg::ModuleSpec> s;
      for (const auto& [n, e] : here) s.push_back(e.first);
      return s;
    };
    v.elsewhere = [this](const std::string& n) {
      return std::find(placed_elsewhere.begin(), placed_elsewhere.end(), n) != placed_elsewhere.end();
    };
    v.has_service = [this](const std::string&) { return service; };
    return v;
  }
};

TEST(RestoreCheck, AGoodCheckpointPassesAndItsDeclarationsComeBack) {
  Node n;
  persistence::Checkpoint cp;
  cp.modules = {record("src", "a"), record("dst", "b")};
  link(cp.modules[0], "b");
  std::map<std::string, ModuleDecl> decls;
  EXPECT_EQ(check_restore(n.view(), cp, decls), "");
  EXPECT_EQ(decls.size(), 2u);
  EXPECT_NE(find_decl(decls["b"], "STATE.in", true), nullptr);
  EXPECT_EQ(find_decl(decls["b"], "STATE.in", false), nullptr);
}

TEST(RestoreCheck, EachProblemIsOneLine) {
  std::map<std::string, ModuleDecl> decls;
  {  // an unknown kind
    Node n;
    persistence::Checkpoint cp;
    cp.modules = {record("wings", "a")};
    EXPECT_NE(check_restore(n.view(), cp, decls).find("wings"), std::string::npos);
  }
  {  // a module already running
    Node n;
    n.here["a"] = {record("src", "a").spec(), ModuleDecl{}};
    persistence::Checkpoint cp;
    cp.modules = {record("src", "a")};
    EXPECT_NE(check_restore(n.view(), cp, decls).find("a"), std::string::npos);
  }
  {  // a spec that no longer declares
    Node n;
    persistence::Checkpoint cp;
    cp.modules = {record("src", "a")};
    (*cp.modules[0].mutable_spec()->mutable_params())["bad"] = "1";
    EXPECT_EQ(check_restore(n.view(), cp, decls), "a: a: bad parameter");
  }
  {  // mismatched types
    Node n;
    persistence::Checkpoint cp;
    cp.modules = {record("src", "a"), record("wide", "b")};
    link(cp.modules[0], "b");
    EXPECT_NE(check_restore(n.view(), cp, decls).find("does not fit"), std::string::npos);
  }
  {  // a port that does not exist
    Node n;
    persistence::Checkpoint cp;
    cp.modules = {record("src", "a"), record("src", "b")};
    link(cp.modules[0], "b");
    EXPECT_NE(check_restore(n.view(), cp, decls).find("names a port that does not exist"), std::string::npos);
  }
}

TEST(RestoreCheck, AConnectionToAModulePlacedElsewhereIsLeftToItsNode) {
  Node n;
  n.placed_elsewhere = {"far"};
  persistence::Checkpoint cp;
  cp.modules = {record("src", "a")};
  link(cp.modules[0], "far");
  std::map<std::string, ModuleDecl> decls;
  EXPECT_EQ(check_restore(n.view(), cp, decls), "");
}

TEST(RestoreCheck, AServiceUserNeedsItsProviderHereOrComing) {
  Node n;
  std::map<std::string, ModuleDecl> decls;
  persistence::Checkpoint alone;
  alone.modules = {record("glue", "g")};
  const auto why = check_restore(n.view(), alone, decls);
  EXPECT_NE(why.find("g (glue) must run on the node of world"), std::string::npos) << why;
  EXPECT_NE(why.find("node n1 has none"), std::string::npos) << why;
  persistence::Checkpoint both = alone;
  both.modules.push_back(record("world", "w"));
  EXPECT_EQ(check_restore(n.view(), both, decls), "");
  n.here["w"] = {record("world", "w").spec(), ModuleDecl{}};
  EXPECT_EQ(missing_service(n.view(), alone.modules[0].spec(), {}), "");
  Node with_service;
  with_service.service = true;
  EXPECT_EQ(missing_service(with_service.view(), alone.modules[0].spec(), {}), "");
}

TEST(RestoreCheck, ANetworkIsCheckedBeforeAnythingSpawns) {
  const auto k = kinds();
  Plan p;
  p.spawn("src", "a");
  p.spawn("dst", "b");
  p.connect("a:STATE.out", "b:STATE.in");
  p.connect("a:STATE.out", "running_elsewhere:STATE.in");
  EXPECT_EQ(check_network(k, p), "");
  Plan wide = p;
  wide.spawn("wide", "w");
  wide.connect("a:STATE.out", "w:STATE.in");
  EXPECT_NE(check_network(k, wide).find("does not fit"), std::string::npos);
  Plan unknown = p;
  unknown.spawn("wings", "x");
  EXPECT_EQ(check_network(k, unknown), "x: unknown module kind 'wings'");
  Plan bad = p;
  bad.spawn("src", "y", {{"bad", "1"}});
  EXPECT_EQ(check_network(k, bad), "y: y: bad parameter");
  Plan noport = p;
  noport.connect("a:STATE.nope", "b:STATE.in");
  EXPECT_NE(check_network(k, noport).find("names a port that does not exist"), std::string::npos);
}

TEST(RestoreCheck, ANetworkFileIsReadWholeOrRefusedWithOneLine) {
  const std::string f = ::testing::TempDir() + "network.textproto";
  auto write = [&](const std::string& text) { std::ofstream(f) << text; };
  write("modules { kind: \"src\" name: \"a\" } modules { kind: \"dst\" name: \"b\" }\n"
        "connections { src_module: \"a\" src_port: \"STATE.out\" dst_module: \"b\" dst_port: \"STATE.in\" }\n");
  const auto plan = load_network(f);
  EXPECT_EQ(plan.modules.size(), 2u);
  EXPECT_EQ(plan.connections.size(), 1u);
  EXPECT_EQ(check_network(kinds(), plan), "");
  auto refusal = [&](const std::string& text) {
    write(text);
    try {
      load_network(f);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("modules { kind: \"src\" name: ").find("is not a network textproto (line 1"), std::string::npos);
  EXPECT_NE(refusal("modules { kind: \"src\" }").find("needs a kind and a name"), std::string::npos);
  EXPECT_NE(refusal("modules { kind: \"src\" name: \"a\" } modules { kind: \"dst\" name: \"a\" }").find("appears twice"),
            std::string::npos);
  EXPECT_NE(refusal("connections { src_module: \"a\" }").find("needs both modules and both ports"), std::string::npos);
  EXPECT_NE(refusal("").find("accepted"), std::string::npos);  // an empty network is a network
  EXPECT_THROW(load_network(f + ".missing"), InputError);
}

}  // namespace
}  // namespace cog::actors
