#include "apps/tool_client.hpp"

#include "actors/atoms.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "common/check.hpp"

namespace cog::apps {

ToolClient::ToolClient(const actors::NetOptions& net) {
  actors::add_cog_types(cfg_);
  actors::configure_network(cfg_, net);
  cfg_.set("logger.verbosity", caf::atom("quiet"));
  sys_ = std::make_unique<caf::actor_system>(cfg_);
}

ToolClient::~ToolClient() = default;

caf::actor ToolClient::reach(const std::string& host_port) {
  const auto [host, port] = parse_host_port(host_port);
  auto n = actors::reach_node(*sys_, host, port);
  COG_REQUIRE(n, "cannot reach a node at " << host_port << ": " << actors::reach_error(*sys_, n.error()));
  return *n;
}

msg::ControlReply ToolClient::call(const caf::actor& node, const msg::ControlRequest& req, std::chrono::seconds timeout) {
  msg::ControlReply reply;
  caf::scoped_actor self{*sys_};
  self->request(node, timeout, actors::control_atom::value, req.SerializeAsString())
      .receive([&](const std::string& r) { reply.ParseFromString(r); },
               [&](const caf::error& e) { reply.set_error("node did not answer: " + sys_->render(e)); });
  return reply;
}

msg::ControlReply ToolClient::must(const caf::actor& node, const msg::ControlRequest& req, const std::string& what) {
  auto r = call(node, req);
  actors::require_ok(r, what);
  return r;
}

}  // namespace cog::apps
