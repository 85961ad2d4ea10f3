#pragma once
// The body of a module: the user's computation. A body sees its inports as pigeonholes
// (latest value + new-data flag, after the shell's arbitrator), sends on its outports,
// keeps what it learns in parameter memory (held by the shell, so it survives a crash
// or kill of the body), and reads time only from its context. No CAF in this header.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "actors/payload.hpp"
#include "actors/services.hpp"
#include "common/rng.hpp"
#include "messages/control.pb.h"
#include "messages/ports.pb.h"

namespace cog::actors {

/// What a body can see and do. Implemented by the runtime.
class BodyContext {
 public:
  virtual ~BodyContext() = default;
  /// Robot time in seconds, from the actor clock.
  virtual double now() const = 0;
  /// The module's own generator, seeded from the run's seed and the module's name.
  virtual Rng& rng() = 0;
  /// The module's spec (kind, name, node, parameters).
  virtual const msg::ModuleSpec& spec() const = 0;
  /// Index of a declared port by name; throws cog::InvariantError when undeclared.
  virtual std::size_t port(std::string_view name) const = 0;
  /// Sends on an outport (fan-out to every connection).
  virtual void emit(std::size_t outport, Payload p) = 0;
  void emit(std::string_view outport, Payload p) { emit(port(outport), std::move(p)); }
  /// Latest value delivered to an inport (empty if none yet).
  virtual const Payload& latest(std::size_t inport) const = 0;
  /// Whether the inport has received data since the last take().
  virtual bool fresh(std::size_t inport) const = 0;
  /// Returns the latest value and clears the new-data flag.
  virtual const Payload& take(std::size_t inport) = 0;
  /// Parameter memory as last saved (empty for a new module).
  virtual const std::string& params() const = 0;
  /// Replaces parameter memory; the shell keeps it across body restarts and checkpoints.
  virtual void save_params(std::string bytes) = 0;
  /// A one-line status shown by `cog sok ls` (e.g. "sum=12.5").
  virtual void set_status(std::string status) = 0;
  /// Asks for on_timer(tag) after `delay_s` robot seconds.
  virtual void after(double delay_s, int tag) = 0;
  /// Sends a control-plane request (spawn, connect, exit, find, ...) to this module's
  /// node, as any tool would; the node's reply comes back as Body::on_reply(ctx, tag,
  /// reply) to this body (not to a later incarnation). Requests from one body reach the
  /// node in the order they were made.
  virtual void control(const msg::ControlRequest& req, int tag) = 0;
  /// The node's shared services: device handles that the glue modules of one body share
  /// (the MuJoCo instance). Nothing else: modules reach each other through ports and
  /// control().
  virtual Services& services() = 0;
};

/// Base class of module bodies. All callbacks run on the body's actor.
class Body {
 public:
  virtual ~Body() = default;
  /// Called once when the body is (re)spawned; parameter memory is available.
  virtual void start(BodyContext& ctx) {}
  /// Called when an inport receives data (after arbitration).
  virtual void on_input(BodyContext& ctx, std::size_t inport) {}
  /// Called at the module's declared rate.
  virtual void on_tick(BodyContext& ctx) {}
  /// Called for timers requested with after().
  virtual void on_timer(BodyContext& ctx, int tag) {}
  /// Called with the node's reply to a control() request made with `tag`.
  virtual void on_reply(BodyContext& ctx, int tag, const msg::ControlReply& reply) {}
};

/// A module's declaration: its ports and its loop rate.
struct ModuleDecl {
  std::vector<msg::PortDecl> ports;
  double rate_hz = 0;     // on_tick rate; 0 = no periodic tick
  bool detached = false;  // body on its own thread (blocking I/O, long analysis)
};

/// Declaration helpers for common port types.
msg::PortType vector_type(std::uint32_t dim, std::vector<std::string> labels = {});
msg::PortType type_of(const std::string& message_full_name, std::uint32_t dim = 0);
msg::PortDecl inport(std::string name, msg::PortType type, std::string arbitrator = "",
                     std::vector<std::pair<std::string, std::string>> arb_params = {});
msg::PortDecl outport(std::string name, msg::PortType type);

/// "cog.msg.Vector[3]" for messages.
std::string describe_type(const msg::PortType& t);
/// Whether an outport of type `out` may feed an inport of type `in`: the same message,
/// and the same dimension unless either leaves it open (0).
bool types_compatible(const msg::PortType& out, const msg::PortType& in);

}  // namespace cog::actors
