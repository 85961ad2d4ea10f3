#pragma once
// One port's stream for the page (GET /api/stream): the node taps the port as for
// `cog sok echo` (tap_atom to the node's control actor, a receiving actor of ours) and
// each message is kept as one JSON line until the HTTP layer takes it. A slow reader
// loses the oldest lines (counted), never slows the module that emits.
#include <caf/all.hpp>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace cog::web {

class PortStream {
 public:
  /// Taps `module`:`port` on `node`, keeping at most `max_lines` untaken lines; error()
  /// says why when the node refused (unknown module or port).
  PortStream(caf::actor_system& sys, const caf::actor& node, const std::string& module, const std::string& port,
             std::size_t max_lines = 512);
  /// Ends the tap (the shell drops taps of actors that are gone).
  ~PortStream();
  PortStream(const PortStream&) = delete;
  PortStream& operator=(const PortStream&) = delete;

  /// "" when the port is tapped, else the node's one-line refusal.
  const std::string& error() const { return error_; }
  /// The lines that arrived, waiting up to `wait` for the first: {"t": s, "v": [...]} for
  /// vector-like payloads, {"t": s, "text": "..."} for the others.
  std::vector<std::string> take(std::chrono::milliseconds wait);
  /// Lines lost because the reader was slower than the stream.
  std::uint64_t dropped() const;

  struct Queue;

 private:
  std::shared_ptr<Queue> q_;
  caf::actor tap_;
  std::string error_;
};

}  // namespace cog::web
