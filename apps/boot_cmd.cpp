// `cog boot --rack FILE [--example | --robot ...]`: connects to every node of a rack,
// waits until the nodes see each other, then spawns the example network or the robot
// (scenarios/robot_plan.hpp) with each module on the node its placement names, and makes
// the connections (across nodes where the ends are on different nodes).
#include <caf/io/all.hpp>

#include <iostream>
#include <optional>

#include "actors/atoms.hpp"
#include "actors/cluster.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/restore_check.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "apps/robot_args.hpp"
#include "common/check.hpp"

namespace cog::apps {

int cmd_boot(int argc, char** argv) {
  Args args(argc, argv, 2, "boot");
  COG_REQUIRE(args.has("rack") && args.positional().empty(),
              "usage: cog boot --rack FILE [--example | --robot [--body B] [--vision] [--groups G] [--stimuli S] "
              "[--lesson FILE [--fast]]] [--network FILE] [--certs DIR]");
  COG_REQUIRE(!(args.flag("example") && args.flag("robot")), "--example and --robot exclude each other");
  const auto rack = actors::load_rack(args.get("rack", ""));
  std::optional<RobotArgs> robot;
  if (args.flag("robot")) robot = robot_args(args, static_cast<std::uint64_t>(args.get_int("seed", 1)));
  std::optional<actors::Plan> network;
  if (args.has("network")) {  // checked whole before anything is spawned
    network = actors::load_network(args.get("network", ""));
    actors::KindRegistry kinds;
    register_all_kinds(kinds);
    const auto problem = actors::check_network(kinds, *network);
    COG_REQUIRE(problem.empty(), "network file '" << args.get("network", "") << "': " << problem << "; nothing spawned");
  }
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
  // Each module on the node its placement names; each connection made by its source's node.
  auto build = [&](const actors::Plan& plan) {
    for (auto spec : plan.modules) {
      const auto node = actors::place(rack, spec.name());
      spec.set_node(node);
      call(node, actors::spawn_request(spec));
      if (plan.modules.size() <= 50) std::cout << "spawned " << spec.name() << " on " << node << "\n";
      ++spawned;
    }
    for (const auto& c : plan.connections) {
      call(actors::place(rack, c.src_module()), actors::connect_request(c));
      ++connected;
    }
  };
  if (network) build(*network);
  if (args.flag("example")) {
    actors::Plan example;
    example.modules = actors::example_network_modules();
    example.connections = actors::example_network_connections();
    build(example);
  }
  if (robot) {
    const auto plan = pamet::plan_robot(robot->config);
    build(plan.plan);
    if (!robot->lesson_text.empty()) build(pamet::trainer_plan(robot->config, plan.ports, robot->lesson_text, robot->fast));
  }
  std::cout << "booted rack " << rack.name() << ": " << nodes.size() << " nodes, " << spawned << " modules, "
            << connected << " connections" << std::endl;
  return 0;
}

}  // namespace cog::apps
