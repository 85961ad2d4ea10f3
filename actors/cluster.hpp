#pragma once
// Racks (messages/rack.proto as textproto): the nodes of a cluster and where modules go.
//
// Node-to-node protocol (besides the control plane):
//   (peer, name)                               node → itself: (re)connect to rack peer `name`
//   (rconnect, Connection bytes, PortType bytes) → (uint32 inport, actor shell)
//        asked of the node holding the destination: type-check against the source's
//        outport type, record the incoming half, and hand back the shell to route to
// A node watches its peers (remote monitors: a lost TCP connection is a down message
// with exit_reason::unreachable); the modules it knew on a lost peer are listed as
// "lost" and it keeps trying to reach the peer again.
#include <caf/all.hpp>

#include <string>

#include "messages/rack.pb.h"

namespace cog::actors {

using peer_atom = caf::atom_constant<caf::atom("peer")>;
using rconnect_atom = caf::atom_constant<caf::atom("rconnect")>;

/// Parses and validates a rack textproto (nodes with unique names, hosts and ports;
/// placements naming rack nodes); throws cog::InputError with one line naming the problem.
msg::Rack parse_rack(const std::string& text, const std::string& where = "rack");
/// Reads and parses a rack file.
msg::Rack load_rack(const std::string& path);
/// The rack node a module goes to: the longest matching placement prefix; without one,
/// the rack's locator_node, else its first node.
std::string place(const msg::Rack& rack, const std::string& module);
/// The rack node named `name` (throws cog::InputError naming the rack's nodes if none).
const msg::RackNode& rack_node(const msg::Rack& rack, const std::string& name);

}  // namespace cog::actors
