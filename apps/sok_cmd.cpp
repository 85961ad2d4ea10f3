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
#include "apps/sok_json.hpp"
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
  // Ends with the stream's count, or with an error when the node goes away under it (a
  // shutdown, a crash): a tool never waits for a node that is gone.
  self->monitor(client.node);
  bool node_gone = false;
  self->receive([&](const caf::down_msg& dm) { node_gone = dm.source == client.node.address(); });
  if (node_gone) {
    caf::anon_send_exit(printer, caf::exit_reason::user_shutdown);
    throw InputError("the node went away during the echo of " + ref);
  }
  return 0;
}

// `cog sok shutdown`: asks the node to stop and waits (at most 60 s) until it is gone.
// The node's "shutting down" reply may never leave its process (its middleman stops with
// it), so the node's going away is the answer that counts.
int shutdown(Client& client, const msg::ControlRequest& req) {
  caf::scoped_actor self{*client.sys};
  self->monitor(client.node);
  self->send(client.node, control_atom::value, req.SerializeAsString());
  msg::ControlReply reply;
  bool gone = false, late = false;
  while (!gone && !late)
    self->receive([&](const std::string& r) { reply.ParseFromString(r); },
                  [&](const caf::down_msg& dm) { gone = dm.source == client.node.address(); },
                  caf::after(std::chrono::seconds(60)) >> [&] { late = true; });
  if (!reply.error().empty()) throw InputError(reply.error());
  COG_REQUIRE(gone, "the node did not stop within 60 s");
  std::cout << "node stopped" << std::endl;
  return 0;
}

// `cog sok registry`: what pamet has learned, read from sok space (FIND of the run-time
// modules and their parameter memory, across the rack), as text or JSON.
int registry(Client& client, bool json) {
  const auto reply = client.call(pamet::find_request());
  if (!reply.ok()) throw InputError(reply.error());
  const auto j = registry_json(reply);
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
  for (const auto& p : j["problems"]) std::cout << "unreadable: " << p.get<std::string>() << "\n";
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
  if (verb == "shutdown") return shutdown(client, req);
  const auto reply = client.call(req);
  if (!reply.ok()) throw InputError(reply.error().empty() ? "the node refused the request" : reply.error());
  if (verb == "ls") {
    if (args.flag("json")) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& m : reply.modules()) j.push_back(module_json(m));
      std::cout << j.dump(2) << std::endl;
    } else {
      print_ls(reply);
    }
  } else if (verb == "checkpoints") {
    if (args.flag("json")) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& m : reply.checkpoints()) j.push_back(checkpoint_json(m));
      std::cout << j.dump(2) << std::endl;
    } else {
      for (const auto& m : reply.checkpoints()) std::cout << checkpoint_line(m) << "\n";
    }
  } else if (!reply.text().empty()) {
    std::cout << reply.text() << std::endl;
  }
  return 0;
}

}  // namespace cog::apps
