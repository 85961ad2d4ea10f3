#include "actors/cluster.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <fstream>
#include <set>
#include <sstream>

#include "common/check.hpp"

namespace cog::actors {

msg::Rack parse_rack(const std::string& text, const std::string& where) {
  msg::Rack r;
  struct Collector : google::protobuf::io::ErrorCollector {
    std::string first;
    void AddError(int line, int col, const std::string& m) override {
      if (first.empty()) first = "line " + std::to_string(line + 1) + ": " + m;
    }
  } errors;
  google::protobuf::TextFormat::Parser p;
  p.RecordErrorsTo(&errors);
  COG_REQUIRE(p.ParseFromString(text, &r), where << " is not a rack textproto (" << errors.first << ")");
  COG_REQUIRE(r.nodes_size() > 0, where << " names no nodes");
  std::set<std::string> names;
  for (const auto& n : r.nodes()) {
    COG_REQUIRE(!n.name().empty(), where << ": a node without a name");
    COG_REQUIRE(names.insert(n.name()).second, where << ": node '" << n.name() << "' appears twice");
    COG_REQUIRE(!n.host().empty() && n.port() > 0 && n.port() < 65536,
                where << ": node '" << n.name() << "' needs host and a port in 1..65535");
  }
  for (const auto& p : r.placements())
    COG_REQUIRE(names.count(p.node()), where << ": placement '" << p.prefix() << "' names unknown node '" << p.node()
                                             << "'");
  COG_REQUIRE(r.locator_node().empty() || names.count(r.locator_node()),
              where << ": locator_node '" << r.locator_node() << "' is not a rack node");
  return r;
}

msg::Rack load_rack(const std::string& path) {
  std::ifstream in(path);
  COG_REQUIRE(in, "cannot read rack file '" << path << "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_rack(ss.str(), "rack file '" + path + "'");
}

std::string place(const msg::Rack& rack, const std::string& module) {
  const msg::Placement* best = nullptr;
  for (const auto& p : rack.placements())
    if (module.compare(0, p.prefix().size(), p.prefix()) == 0 && (!best || p.prefix().size() > best->prefix().size()))
      best = &p;
  if (best) return best->node();
  return rack.locator_node().empty() ? rack.nodes(0).name() : rack.locator_node();
}

const msg::RackNode& rack_node(const msg::Rack& rack, const std::string& name) {
  std::string known;
  for (const auto& n : rack.nodes()) {
    if (n.name() == name) return n;
    known += (known.empty() ? "" : ", ") + n.name();
  }
  throw InputError("no node '" + name + "' in the rack (nodes: " + known + ")");
}

}  // namespace cog::actors
