#include "actors/requests.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <fstream>
#include <set>
#include <sstream>

#include "common/check.hpp"

namespace cog::actors {

std::string describe(const msg::Connection& c) {
  return c.src_module() + ":" + c.src_port() + " -> " + c.dst_module() + ":" + c.dst_port();
}

std::pair<std::string, std::string> split_port_ref(const std::string& ref) {
  const auto pos = ref.rfind(':');
  COG_REQUIRE(pos != std::string::npos && pos > 0 && pos + 1 < ref.size(), "expected MODULE:PORT, got '" << ref << "'");
  return {ref.substr(0, pos), ref.substr(pos + 1)};
}

msg::ControlRequest spawn_request(const std::string& kind, const std::string& name,
                                  const std::map<std::string, std::string>& params) {
  msg::ModuleSpec spec;
  spec.set_kind(kind);
  spec.set_name(name);
  for (const auto& [k, v] : params) (*spec.mutable_params())[k] = v;
  return spawn_request(spec);
}

msg::ControlRequest spawn_request(const msg::ModuleSpec& spec) {
  msg::ControlRequest req;
  req.set_op(msg::ControlRequest::SPAWN);
  req.set_module(spec.name());
  *req.mutable_spec() = spec;
  return req;
}

msg::ControlRequest connect_request(const std::string& src, const std::string& dst) {
  const auto [sm, sp] = split_port_ref(src);
  const auto [dm, dp] = split_port_ref(dst);
  msg::Connection c;
  c.set_src_module(sm);
  c.set_src_port(sp);
  c.set_dst_module(dm);
  c.set_dst_port(dp);
  return connect_request(c);
}

msg::ControlRequest connect_request(const msg::Connection& c) {
  msg::ControlRequest req;
  req.set_op(msg::ControlRequest::CONNECT);
  *req.mutable_connection() = c;
  return req;
}

msg::ControlRequest module_request(msg::ControlRequest::Op op, const std::string& module) {
  msg::ControlRequest req;
  req.set_op(op);
  req.set_module(module);
  return req;
}

msg::ModuleSpec& Plan::spawn(const std::string& kind, const std::string& name,
                             const std::map<std::string, std::string>& params) {
  modules.push_back(spawn_request(kind, name, params).spec());
  return modules.back();
}

void Plan::connect(const std::string& src, const std::string& dst) {
  connections.push_back(connect_request(src, dst).connection());
}

void Plan::append(const Plan& other) {
  modules.insert(modules.end(), other.modules.begin(), other.modules.end());
  connections.insert(connections.end(), other.connections.begin(), other.connections.end());
}

void parse_text_message(const std::string& text, google::protobuf::Message& m, const std::string& where,
                        const std::string& what) {
  struct Collector : google::protobuf::io::ErrorCollector {
    std::string first;
    void AddError(int line, int col, const std::string& e) override {
      if (first.empty()) first = "line " + std::to_string(line + 1) + ": " + e;
    }
  } errors;
  google::protobuf::TextFormat::Parser p;
  p.RecordErrorsTo(&errors);
  COG_REQUIRE(p.ParseFromString(text, &m), where << " is not a " << what << " textproto (" << errors.first << ")");
}

Plan load_network(const std::string& path) {
  std::ifstream in(path);
  COG_REQUIRE(in, "cannot read network file '" << path << "'");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string where = "network file '" + path + "'";
  msg::Network n;
  parse_text_message(ss.str(), n, where, "network");
  Plan plan;
  std::set<std::string> names;
  for (const auto& m : n.modules()) {
    COG_REQUIRE(!m.kind().empty() && !m.name().empty(), where << ": a module needs a kind and a name");
    COG_REQUIRE(names.insert(m.name()).second, where << ": module '" << m.name() << "' appears twice");
    plan.modules.push_back(m);
  }
  for (const auto& c : n.connections()) {
    COG_REQUIRE(!c.src_module().empty() && !c.src_port().empty() && !c.dst_module().empty() && !c.dst_port().empty(),
                where << ": connection " << describe(c) << " needs both modules and both ports");
    plan.connections.push_back(c);
  }
  return plan;
}

}  // namespace cog::actors
