#pragma once
// A node's runtime: the actor system (real-time threaded, or deterministic on CAF's
// test_coordinator in virtual time), the node actor, and synchronous helpers for the
// command line and tests.
#include <caf/all.hpp>
#include <caf/io/all.hpp>

#include <memory>
#include <optional>
#include <string>

#include "actors/cluster.hpp"
#include "actors/node.hpp"
#include "actors/requests.hpp"
#include "messages/control.pb.h"

namespace cog::actors {

struct RuntimeOptions {
  std::string node_name = "node";
  std::uint64_t seed = 1;
  bool deterministic = false;  // test_coordinator + virtual time
  bool network = false;        // load CAF's middleman (TCP)
  NetOptions net;              // with network: TLS files and tuning (actors/cluster.hpp)
  bool digest = false;         // hash every delivered message
  NodeOptions node;
  int threads = 0;             // real mode: scheduler threads (0 = CAF default)
  double time_scale = 1.0;     // real mode: robot seconds per wall second (modules' loops and timers run that much faster)
};

/// Registers cog's message types with a CAF config (Payload travels between nodes).
void add_cog_types(caf::actor_system_config& cfg);

class Runtime {
 public:
  Runtime(RuntimeOptions opts, const KindRegistry& kinds);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  caf::actor_system& system() { return *sys_; }
  const caf::actor& node() const { return node_; }
  NodeContextPtr context() const { return ctx_; }
  /// The node's services (put the simulated body here before spawning its glue).
  Services& services() { return *ctx_->services; }
  const RuntimeOptions& options() const { return opts_; }

  /// Sends a control request to this node and waits for the reply (in deterministic
  /// mode by running the scheduler until it arrives).
  msg::ControlReply control(const msg::ControlRequest& req);
  /// Convenience wrappers; each returns the reply (ok or error).
  msg::ControlReply spawn(const std::string& kind, const std::string& name,
                          const std::map<std::string, std::string>& params = {});
  msg::ControlReply connect(const std::string& src, const std::string& dst);  // "mod:PORT"
  msg::ControlReply ls();
  /// Real mode: the shell of `module` as the locator knows it, asked until it has
  /// registered (registration is asynchronous); throws cog::InputError if it never does.
  caf::actor shell_of(const std::string& module);
  /// Spawns the modules, then makes the connections; throws cog::InputError with the
  /// node's reply at the first refusal.
  void build(const std::vector<msg::ModuleSpec>& modules, const std::vector<msg::Connection>& connections);
  void build(const Plan& plan) { build(plan.modules, plan.connections); }

  // -- deterministic mode ---------------------------------------------------
  /// Runs every pending job (no time passes).
  void run();
  /// Advances virtual time by `seconds` in steps of `tick_s`, running all jobs at each step.
  void advance(double seconds, double tick_s = 0.001);
  /// Robot time now (s).
  double now() const;
  caf::scheduler::test_coordinator& scheduler();
  /// The delivery digest (deterministic runs with digest=true).
  const DeliveryDigest& digest() const { return *digest_; }

 private:
  RuntimeOptions opts_;
  std::unique_ptr<caf::actor_system_config> cfg_;
  std::unique_ptr<caf::actor_system> sys_;
  std::unique_ptr<DeliveryDigest> digest_;
  NodeContextPtr ctx_;
  caf::actor node_;
};

/// Throws cog::InputError "<what>: <the reply's error>" unless the control reply is ok.
void require_ok(const msg::ControlReply& r, const std::string& what);

}  // namespace cog::actors
