#pragma once
// Racks (messages/rack.proto as textproto): the nodes of a cluster and where modules go.
//
// Node-to-node protocol (besides the control plane):
//   (peer, name)                               node → itself: (re)connect to rack peer `name`
//   (rconnect, Connection bytes, PortType bytes) → (uint32 inport, actor shell)
//        asked of the node holding the destination: type-check against the source's
//        outport type, record the incoming half, and hand back the shell to route to
//   (remake, Connection bytes)                  → ControlReply bytes
//        asked of the node holding the source after the destination's shell was
//        restarted (kill --shell): drop the route to the old shell and connect anew
// A node watches its peers (remote monitors: a lost TCP connection is a down message
// with exit_reason::unreachable); the modules it knew on a lost peer are listed as
// "lost" and it keeps trying to reach the peer again.
#include <caf/all.hpp>
#include <caf/io/all.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "actors/tls.hpp"
#include "messages/rack.pb.h"

namespace cog::actors {

using peer_atom = caf::atom_constant<caf::atom("peer")>;
using rconnect_atom = caf::atom_constant<caf::atom("rconnect")>;
using remake_atom = caf::atom_constant<caf::atom("remake")>;

/// Parses and validates a rack textproto (nodes with unique names, hosts and ports;
/// placements naming rack nodes); throws cog::InputError with one line naming the problem.
msg::Rack parse_rack(const std::string& text, const std::string& where = "rack");
/// Reads and parses a rack file.
msg::Rack load_rack(const std::string& path);
/// The rack node a module goes to: the longest matching placement prefix; without one,
/// the rack's locator_node, else its first node.
std::string place(const msg::Rack& rack, const std::string& module);
/// The node of the longest placement prefix matching `module`; "" when none matches.
std::string placement(const msg::Rack& rack, const std::string& module);
/// The rack node named `name` (throws cog::InputError naming the rack's nodes if none).
const msg::RackNode& rack_node(const msg::Rack& rack, const std::string& name);

/// How a process reaches other nodes. Fields left unset keep CAF's defaults.
struct NetOptions {
  std::optional<TlsFiles> tls;   // set: TLS with certificates (actors/tls.hpp); else plain TCP
  bool low_latency = false;      // tune for round trips: WakeAfterUnlock scheduler, no BASP workers (docs/cluster.md)
  // A peer that falls silent (frozen, its cable pulled) is lost after connection_timeout_s
  // without a byte from it; every heartbeat_s each process sends a BASP heartbeat to
  // every peer, so a live one is never silent that long (docs/reliability.md, "A silent peer").
  double heartbeat_s = 1;           // s between heartbeats (CAF's middleman.heartbeat-interval)
  double connection_timeout_s = 5;  // s of silence after which a connection is closed (middleman.connection-timeout)
  std::map<std::string, std::string> caf_settings;  // more CAF settings, "key" → value text (applied last)
};

/// Loads the middleman into a config, gives it `opts.tls` (cog's TLS transport) and applies
/// the tuning; throws cog::InputError for a caf_settings value that does not parse.
void configure_network(caf::actor_system_config& cfg, const NetOptions& opts);
/// Publishes `who` on host:port (TLS when the system has TLS files); returns
/// the bound port (port 0: one the OS picks).
caf::expected<std::uint16_t> publish_node(caf::actor_system& sys, const caf::actor& who, const std::string& host,
                                          std::uint16_t port);
/// Connects to the actor published at host:port (TLS when the system has TLS files).
caf::expected<caf::actor> reach_node(caf::actor_system& sys, const std::string& host, std::uint16_t port);
/// One line on why reach_node failed, with a hint when the TLS handshake was refused.
std::string reach_error(caf::actor_system& sys, const caf::error& e);
/// The middleman actor to connect through: the TLS one (tls_middleman) with TLS files, else CAF's.
caf::io::middleman_actor connector(caf::actor_system& sys);

}  // namespace cog::actors
