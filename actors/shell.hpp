#pragma once
// The module shell: owns the module's name, declared ports, connections, inport
// arbitrators and parameter memory, and runs the body that computes — inside itself
// (actors/body_core.hpp: a port message reaches the body with no further hop), or, for
// a detached body in real time, on an actor of its own. Killing or crashing the body
// loses none of these; the shell respawns it (at most NodeContext::restart_max times in
// restart_window_s, then the module is "failed").
//
// Protocol (requests answered with the value shown, or an error):
//   (data, port, conn, Payload)                 a message for inport `port`
//   (info)                      → string        ModuleInfo bytes
//   (record)                    → string        ModuleRecord bytes (for checkpoints)
//   (add_in, Connection bytes)  → uint32        record an incoming connection; inport index
//   (add_out, Connection bytes, actor, uint32) → ok   route an outport to a shell's inport
//   (del_in | del_out, Connection bytes) → ok
//   (tap, port name, actor)     → ok            copy a port's traffic to `actor` as data messages
//   (kill, hold, hold_for_s)    → ok            kill the body; respawn unless held
//   (suspend) | (resume) | (exit) → ok
#include <caf/all.hpp>

#include <memory>
#include <mutex>
#include <string>

#include "actors/node_context.hpp"
#include "actors/requests.hpp"

namespace cog::actors {

/// The last parameter memory a shell reported, kept outside the shell so that a
/// supervisor restarting a killed shell starts it with what it had. Shared by the shell
/// (writer) and the node (reader); thread-safe.
class ParamCell {
 public:
  explicit ParamCell(std::string params = {}, std::uint32_t restarts = 0)
      : params_(std::move(params)), restarts_(restarts), version_(next_param_version()) {}
  void set_params(const std::string& p) {
    const auto v = next_param_version();
    std::lock_guard<std::mutex> g(m_);
    params_ = p;
    version_ = v;
  }
  void set_restarts(std::uint32_t r) {
    std::lock_guard<std::mutex> g(m_);
    restarts_ = r;
  }
  std::string params() const {
    std::lock_guard<std::mutex> g(m_);
    return params_;
  }
  /// The memory's size (bytes), without copying it.
  std::size_t param_size() const {
    std::lock_guard<std::mutex> g(m_);
    return params_.size();
  }
  /// Identifies the memory now held: a new value at every write, unique within this
  /// process and, with overwhelming odds, across processes (FIND's known_params).
  std::uint64_t version() const {
    std::lock_guard<std::mutex> g(m_);
    return version_;
  }
  std::uint32_t restarts() const {
    std::lock_guard<std::mutex> g(m_);
    return restarts_;
  }

 private:
  /// A process-wide counter above a random 32-bit base drawn once per process.
  static std::uint64_t next_param_version();
  mutable std::mutex m_;
  std::string params_;
  std::uint32_t restarts_ = 0;
  std::uint64_t version_ = 0;
};
using ParamCellPtr = std::shared_ptr<ParamCell>;

/// Spawns a module shell (which spawns its body). `params` seeds parameter memory
/// (from a checkpoint; empty for a new module). The kind must already be validated.
caf::actor spawn_shell(caf::local_actor* parent, NodeContextPtr ctx, const msg::ModuleSpec& spec,
                       const std::string& params = {}, std::uint32_t restarts = 0);
/// The same, reporting parameter memory and body restarts to `cell` as they change
/// (and starting from the cell's contents).
caf::actor spawn_shell(caf::local_actor* parent, NodeContextPtr ctx, const msg::ModuleSpec& spec, ParamCellPtr cell);
caf::actor spawn_shell(caf::actor_system& sys, NodeContextPtr ctx, const msg::ModuleSpec& spec,
                       const std::string& params = {}, std::uint32_t restarts = 0);

/// Stable id of a connection (both ends by name).
std::uint64_t connection_id(const msg::Connection& c);

}  // namespace cog::actors

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(cog::actors::ParamCellPtr)
