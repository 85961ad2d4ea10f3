#pragma once
// The machinery around a module body: its BodyContext, its loop and timers, the
// pigeonholes it reads and the per-destination batching of what it emits. It runs on a
// host actor: the module's shell itself (bodies that are not detached: inputs reach the
// body without a message), or a body actor of its own (detached bodies in real time:
// blocking I/O, long analysis). Exceptions from the user's code leave the core's calls;
// the host treats them as a crash of the body.
//
// Messages the host forwards to the core (both sent to the host itself by the core):
//   (tick, generation)       the loop; stale generations (suspend, an earlier body) are ignored
//   (timer, incarnation, tag) after() timers; another incarnation's are ignored
//   (ctlreply, incarnation, tag, ControlReply bytes)  the node's answer to control()
#include <caf/all.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "actors/atoms.hpp"
#include "actors/body.hpp"
#include "actors/node_context.hpp"

namespace cog::actors {

/// Where a body's side effects on its shell go.
struct BodyHooks {
  std::function<void(const std::string&)> params;             // parameter memory saved
  std::function<void(const std::string&)> status;             // status line changed
  std::function<void(std::uint32_t, const Payload&)> outport;  // a copy of outport traffic (while tapped)
};

class BodyRuntime;

class BodyCore {
 public:
  /// Makes the body (kind.make_body; may throw). `incarnation` tells this body's timers
  /// from an earlier one's on the same host (any value for a body actor of its own).
  BodyCore(caf::event_based_actor* host, NodeContextPtr ctx, const msg::ModuleSpec& spec,
           std::shared_ptr<const ModuleDecl> decl, std::string params, RouteTablePtr routes,
           const std::vector<Payload>& last_in, bool suspended, BodyHooks hooks, std::uint64_t incarnation);
  ~BodyCore();
  BodyCore(const BodyCore&) = delete;
  BodyCore& operator=(const BodyCore&) = delete;

  /// Body::start, then the loop (unless suspended).
  void start();
  /// One input (after arbitration) for inport `port`.
  void input(std::uint32_t port, Payload p);
  /// Several inputs, in order.
  void batch(Batch& b);
  /// A (tick, generation) message.
  void tick(std::uint64_t generation);
  /// A (timer, incarnation, tag) message.
  void timer(std::uint64_t incarnation, int tag);
  /// A (ctlreply, incarnation, tag, bytes) message: Body::on_reply (another incarnation's are ignored).
  void reply(std::uint64_t incarnation, int tag, const std::string& bytes);
  void set_routes(RouteTablePtr r);
  /// Outport traffic is copied to the hooks only while the shell has taps on outports.
  void set_copy_to_shell(bool on);
  void suspend();
  void resume();

 private:
  void start_loop();
  /// Runs one body callback: its sends are flushed after it; if it throws, they are
  /// discarded and the exception goes on to the shell (a body crash).
  template <class F>
  void run_callback(F&& f);  // defined in body_core.cpp, where BodyRuntime is complete
  caf::event_based_actor* host_;
  std::shared_ptr<const ModuleDecl> decl_;  // the runtime refers to it
  std::uint64_t incarnation_;
  std::unique_ptr<BodyRuntime> rt_;
  std::unique_ptr<Body> body_;
  /// The clock time to the next tick: one period at the robot's current scale, or (paused)
  /// kPausedPollS of the clock, after which a paused loop looks again.
  caf::actor_clock::duration_type next_tick_in() const;
  NodeContextPtr ctx_;
  double period_s_;  // robot seconds between ticks (0: no loop)
  std::uint64_t gen_;
  bool running_;
};

/// Spawns a detached body actor of its own for a shell (real time only). It reports to
/// the shell with (params, bytes), (status, text) and (data, port, 0, Payload), takes
/// (input, port, Payload), (batch, Batch), (routes, RouteTablePtr), (tap, bool),
/// (suspend), (resume), and ends when the shell does; a crash ends it with
/// "body crashed: <what>".
caf::actor spawn_body_actor(caf::local_actor* shell, NodeContextPtr ctx, const msg::ModuleSpec& spec,
                            std::shared_ptr<const ModuleDecl> decl, std::string params, RouteTablePtr routes,
                            std::vector<Payload> last_in, bool suspended);

/// The exit reason of a body whose code threw `eptr`: "body crashed: <what>".
caf::error crash_reason(const std::exception_ptr& eptr);

}  // namespace cog::actors
