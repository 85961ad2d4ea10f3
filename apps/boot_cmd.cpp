// `cog boot --rack FILE [--example]`: connects to every node of a rack, waits until the
// nodes see each other, then (with --example) spawns the example network with each
// module on the node its placement names, and makes the connections (across nodes
// where the ends are on different nodes).
#include <caf/io/all.hpp>

#include <iostream>

#include "actors/atoms.hpp"
#include "actors/cluster.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"

namespace cog::apps {

int cmd_boot(int argc, char** argv) {
  Args args(argc, argv, 2, {"example"}, {"rack", "certs"});
  COG_REQUIRE(args.has("rack") && args.positional().empty(), "usage: cog boot --rack FILE [--example] [--certs DIR]");
  const auto rack = actors::load_rack(args.get("rack", ""));
  caf::actor_system_config cfg;
  actors::add_cog_types(cfg);
  actors::configure_network(cfg, tool_net(args));
  cfg.set("logger.verbosity", caf::atom("quiet"));
  caf::actor_system sys{cfg};
  std::map<std::string, caf::actor> nodes;
  for (const auto& n : rack.nodes()) {
    auto a = actors::reach_node(sys, n.host(), static_cast<std::uint16_t>(n.port()));
    COG_REQUIRE(a, "node " << n.name() << " at " << n.host() << ":" << n.port() << " is not reachable: "
                           << actors::reach_error(sys, a.error()));
    nodes[n.name()] = *a;
  }
  caf::scoped_actor self{sys};
  auto call = [&](const std::string& node, const msg::ControlRequest& req) {
    msg::ControlReply reply;
    self->request(nodes.at(node), std::chrono::seconds(30), actors::control_atom::value, req.SerializeAsString())
        .receive([&](const std::string& r) { reply.ParseFromString(r); },
                 [&](const caf::error& e) { reply.set_error("node " + node + " did not answer: " + sys.render(e)); });
    COG_REQUIRE(reply.ok(), "node " << node << ": " << reply.error());
    return reply;
  };
  for (const auto& [name, a] : nodes) {
    std::string err;
    self->request(a, std::chrono::seconds(30), actors::peer_atom::value, actors::query_atom::value)
        .receive([](const std::string&) {}, [&](const caf::error& e) { err = sys.render(e); });
    COG_REQUIRE(err.empty(), "node " << name << " does not reach its peers: " << err);
  }
  std::size_t spawned = 0, connected = 0;
  if (args.flag("example")) {
    for (auto spec : actors::example_network_modules()) {
      const auto node = actors::place(rack, spec.name());
      spec.set_node(node);
      msg::ControlRequest r;
      r.set_op(msg::ControlRequest::SPAWN);
      *r.mutable_spec() = spec;
      call(node, r);
      std::cout << "spawned " << spec.name() << " on " << node << "\n";
      ++spawned;
    }
    for (const auto& c : actors::example_network_connections()) {
      msg::ControlRequest r;
      r.set_op(msg::ControlRequest::CONNECT);
      *r.mutable_connection() = c;
      call(actors::place(rack, c.src_module()), r);
      ++connected;
    }
  }
  std::cout << "booted rack " << rack.name() << ": " << nodes.size() << " nodes, " << spawned << " modules, "
            << connected << " connections" << std::endl;
  return 0;
}

}  // namespace cog::apps
