// `cog sok ...`: the sok utility — talks to a running node over CAF's middleman.
#include <caf/io/all.hpp>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "actors/atoms.hpp"
#include "actors/body.hpp"
#include "actors/payload_inspect.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "apps/tool_client.hpp"
#include "apps/sok_request.hpp"
#include "common/check.hpp"
#include "pamet/modules/registry.hpp"

namespace cog::apps {
namespace {

using actors::control_atom;

// One node reached by a tool.
struct Client {
  ToolClient tool;
  caf::actor node;
  caf::actor_system* sys;
  Client(const std::string& where, const actors::NetOptions& net) : tool(net), node(tool.reach(where)), sys(&tool.system()) {}
  msg::ControlReply call(const msg::ControlRequest& req) { return tool.call(node, req); }
};

nlohmann::json to_json(const msg::ModuleInfo& m) {
  nlohmann::json j;
  j["name"] = m.spec().name();
  j["kind"] = m.spec().kind();
  j["node"] = m.spec().node();
  j["state"] = m.state();
  j["restarts"] = m.restarts();
  j["status"] = m.status();
  j["param_bytes"] = m.param_bytes();
  j["refused"] = m.refused();
  j["last_exit"] = m.last_exit();
  j["params"] = nlohmann::json::object();
  for (auto& [k, v] : m.spec().params()) j["params"][k] = v;
  j["ports"] = nlohmann::json::array();
  for (auto& p : m.ports())
    j["ports"].push_back({{"name", p.name()},
                          {"direction", p.inport() ? "in" : "out"},
                          {"type", actors::describe_type(p.type())},
                          {"arbitrator", p.arbitrator()}});
  j["connections"] = nlohmann::json::array();
  for (auto& c : m.connections())
    j["connections"].push_back(
        {{"src", c.src_module() + ":" + c.src_port()}, {"dst", c.dst_module() + ":" + c.dst_port()}});
  return j;
}

void print_ls(const msg::ControlReply& r) {
  for (const auto& m : r.modules()) {
    std::cout << m.spec().name() << "  kind=" << m.spec().kind() << "  state=" << m.state()
              << "  restarts=" << m.restarts();
    if (!m.status().empty()) std::cout << "  " << m.status();
    if (m.restarts() > 0 && !m.last_exit().empty() && m.state() != "failed") std::cout << "  (last exit: " << m.last_exit() << ")";
    std::cout << "\n";
    for (const auto& p : m.ports()) {
      std::cout << "    " << (p.inport() ? "in  " : "out ") << p.name() << "  " << actors::describe_type(p.type());
      if (!p.arbitrator().empty()) std::cout << "  [" << p.arbitrator() << "]";
      for (const auto& c : m.connections()) {
        if (p.inport() && c.dst_module() == m.spec().name() && c.dst_port() == p.name())
          std::cout << "  <- " << c.src_module() << ":" << c.src_port();
        if (!p.inport() && c.src_module() == m.spec().name() && c.src_port() == p.name())
          std::cout << "  -> " << c.dst_module() << ":" << c.dst_port();
      }
      std::cout << "\n";
    }
  }
}

int echo(Client& client, const std::string& ref, long count) {
  auto [module, port] = actors::split_port_ref(ref);
  auto printer = client.sys->spawn([count](caf::event_based_actor* self) -> caf::behavior {
    auto seen = std::make_shared<long>(0);
    return {[=](actors::data_atom, std::uint32_t, std::uint64_t, const actors::Payload& p) {
      std::cout << actors::payload_to_text(p) << std::endl;
      if (count > 0 && ++*seen >= count) self->quit();
    }};
  });
  caf::scoped_actor self{*client.sys};
  self->monitor(printer);
  msg::ControlReply reply;
  self->request(client.node, std::chrono::seconds(30), actors::tap_atom::value, module, port, printer)
      .receive([&](const std::string& r) { reply.ParseFromString(r); },
               [&](const caf::error& e) { reply.set_error(client.sys->render(e)); });
  if (!reply.ok()) {
    caf::anon_send_exit(printer, caf::exit_reason::user_shutdown);
    throw InputError(reply.error());
  }
  self->receive([](const caf::down_msg&) {});
  return 0;
}

// `cog sok registry`: what pamet has learned, read from sok space (FIND of the run-time
// modules and their parameter memory, across the rack), as text or JSON.
int registry(Client& client, bool json) {
  const auto reply = client.call(pamet::find_request());
  if (!reply.ok()) throw InputError(reply.error());
  std::vector<std::string> problems;
  const auto reg = pamet::registry_of(reply, &problems);
  nlohmann::json j;
  j["movers"] = nlohmann::json::array();
  for (const auto& [n, m] : reg.movers)
    j["movers"].push_back({{"name", n}, {"mover", m.model.mover}, {"module", m.mover_module}, {"state", m.state_ref},
                           {"axes", pamet::claimed_axes(m.model.axes)}, {"m", m.model.m}, {"r2", m.model.r2}});
  j["controllers"] = nlohmann::json::array();
  for (const auto& [n, c] : reg.controllers)
    j["controllers"].push_back({{"name", n}, {"state", c.state_ref}, {"movers", c.movers}, {"axes", pamet::claimed_axes(c.axes)}});
  j["actors"] = nlohmann::json::array();
  for (const auto& [n, a] : reg.actors)
    j["actors"].push_back({{"name", n}, {"state", a.state_ref}, {"goal_state", a.goal_ref}, {"controller", a.controller},
                           {"axes", pamet::claimed_axes(a.model.axes)}, {"goal", pamet::goal_offset(a.model)},
                           {"active", a.active}, {"activations", a.activations}, {"merges", a.model.merges}});
  j["triggers"] = nlohmann::json::array();
  for (const auto& [n, t] : reg.triggers)
    j["triggers"].push_back({{"name", n}, {"stimulus", t.stimulus_ref}, {"actor", t.actor},
                             {"axes", pamet::claimed_axes(t.model.axes)}, {"lag_s", t.model.lag_s}, {"firings", t.firings}});
  j["transformers"] = nlohmann::json::array();
  for (const auto& [n, t] : reg.transformers) {
    std::vector<double> sd;
    for (double v : t.model->noise_var) sd.push_back(std::sqrt(v));
    j["transformers"].push_back({{"name", n}, {"x", t.x_ref}, {"y", t.y_ref}, {"approximator", pamet::kind_name(t.model->f)},
                                 {"share", t.model->share}, {"noise_sd", sd}, {"version", t.version},
                                 {"controller", t.controller}});
  }
  j["problems"] = problems;
  if (json) {
    std::cout << j.dump(2) << std::endl;
    return 0;
  }
  for (const char* family : {"movers", "controllers", "actors", "triggers", "transformers"}) {
    std::cout << family << " (" << j[family].size() << ")\n";
    for (const auto& e : j[family]) {
      std::cout << "  " << e["name"].get<std::string>();
      for (auto it = e.begin(); it != e.end(); ++it)
        if (it.key() != "name") std::cout << "  " << it.key() << "=" << it->dump();
      std::cout << "\n";
    }
  }
  for (const auto& p : problems) std::cout << "unreadable: " << p << "\n";
  return 0;
}

}  // namespace

int cmd_sok(int argc, char** argv) {
  Args args(argc, argv, 2, "sok");
  const auto& pos = args.positional();
  const std::string where = args.get("node", "127.0.0.1:4242");
  const auto net = tool_net(args);
  if (!pos.empty() && pos[0] == "registry") {  // read from the node's modules, not one request
    COG_REQUIRE(pos.size() == 1, "usage: cog sok registry [--json]");
    Client client(where, net);
    return registry(client, args.flag("json"));
  }
  const auto request = sok_request(args);
  if (!request) {  // echo
    Client client(where, net);
    return echo(client, pos[1], args.get_int("count", 0));
  }
  const auto& req = *request;
  const std::string verb = pos[0];
  Client client(where, net);  // after the request is parsed: bad input is refused without a node
  const auto reply = client.call(req);
  if (!reply.ok()) throw InputError(reply.error().empty() ? "the node refused the request" : reply.error());
  if (verb == "ls") {
    if (args.flag("json")) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& m : reply.modules()) j.push_back(to_json(m));
      std::cout << j.dump(2) << std::endl;
    } else {
      print_ls(reply);
    }
  } else if (!reply.text().empty()) {
    std::cout << reply.text() << std::endl;
  }
  return 0;
}

}  // namespace cog::apps
