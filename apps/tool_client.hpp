#pragma once
// A tool's connection to running nodes (cog sok, cog boot, cog scenario run --node):
// one actor system with CAF's middleman (TLS with the cluster's client identity, or
// plain TCP), the nodes it reached, and their control plane.
#include <caf/all.hpp>

#include <chrono>
#include <memory>
#include <string>

#include "actors/cluster.hpp"
#include "messages/control.pb.h"

namespace cog::apps {

class ToolClient {
 public:
  explicit ToolClient(const actors::NetOptions& net);
  ~ToolClient();
  /// The node listening at "HOST:PORT"; throws cog::InputError saying why it is not reachable.
  caf::actor reach(const std::string& host_port);
  /// Sends a control request and waits for the reply (an error reply when the node does not answer in time).
  msg::ControlReply call(const caf::actor& node, const msg::ControlRequest& req,
                         std::chrono::seconds timeout = std::chrono::seconds(30));
  /// The same; throws cog::InputError "<what>: <the node's error>" unless the reply is ok.
  msg::ControlReply must(const caf::actor& node, const msg::ControlRequest& req, const std::string& what);
  caf::actor_system& system() { return *sys_; }

 private:
  caf::actor_system_config cfg_;
  std::unique_ptr<caf::actor_system> sys_;
};

}  // namespace cog::apps
