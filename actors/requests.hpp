#pragma once
// Control-plane requests as the tools, harnesses and module bodies build them (no CAF).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <google/protobuf/message.h>

#include "messages/control.pb.h"

namespace cog::actors {

/// "src:port -> dst:port".
std::string describe(const msg::Connection& c);
/// Parses "module:PORT" into its two halves; throws cog::InputError when malformed.
std::pair<std::string, std::string> split_port_ref(const std::string& ref);
/// SPAWN of `kind` as `name` with `params`.
msg::ControlRequest spawn_request(const std::string& kind, const std::string& name,
                                  const std::map<std::string, std::string>& params = {});
/// SPAWN of a whole spec.
msg::ControlRequest spawn_request(const msg::ModuleSpec& spec);
/// CONNECT "src_module:PORT" -> "dst_module:PORT"; throws cog::InputError on a malformed ref.
msg::ControlRequest connect_request(const std::string& src, const std::string& dst);
/// CONNECT of a whole connection.
msg::ControlRequest connect_request(const msg::Connection& c);
/// A request of `op` naming one module (KILL, SUSPEND, RESUME, EXIT, FIND's prefix, ...).
msg::ControlRequest module_request(msg::ControlRequest::Op op, const std::string& module);

/// A network to build: modules to spawn, then connections to make (Runtime::build, or a
/// tool's requests to a rack's nodes).
struct Plan {
  std::vector<msg::ModuleSpec> modules;
  std::vector<msg::Connection> connections;
  /// Adds a module (kind, name, params) and returns its spec.
  msg::ModuleSpec& spawn(const std::string& kind, const std::string& name, const std::map<std::string, std::string>& params = {});
  /// Adds a connection "src_module:PORT" -> "dst_module:PORT" (InputError when malformed).
  void connect(const std::string& src, const std::string& dst);
  /// Adds everything of another plan after this one's.
  void append(const Plan& other);
};

/// Parses a textproto into `m`; throws cog::InputError "<where> is not a <what> textproto
/// (line N: …)" naming the first error.
void parse_text_message(const std::string& text, google::protobuf::Message& m, const std::string& where,
                        const std::string& what);
/// A network file (msg::Network as textproto) as a Plan; throws cog::InputError for an
/// unreadable file, a syntax error, a module without kind or name, a name twice, or a
/// malformed connection. Kinds and ports are checked by check_network.
Plan load_network(const std::string& path);

}  // namespace cog::actors
