#pragma once
// What every module shell on a node shares: the node's name, the run's seed, the kind
// registry, the robot-time epoch and (in deterministic mode) the delivery digest.
#include <caf/all.hpp>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "actors/module_kind.hpp"
#include "actors/payload.hpp"
#include "actors/robot_clock.hpp"
#include "actors/services.hpp"

namespace cog::actors {

/// A running hash over every message delivered to an inport: (receiver, port,
/// virtual time in ns, payload type and bytes). Same run, same digest.
class DeliveryDigest {
 public:
  void add(const std::string& receiver, const std::string& port, std::int64_t time_ns, const Payload& p);
  std::uint64_t value() const;
  std::uint64_t count() const;

 private:
  mutable std::mutex m_;
  std::uint64_t h_ = 0xcbf29ce484222325ull;
  std::uint64_t n_ = 0;
};

/// The longest delay a module or a request can ask of the actor clock (s, about 31 years):
/// far beyond any robot's day, well within the clock's 292 years of nanoseconds.
inline constexpr double kMaxDelayS = 1e9;

struct NodeContext {
  std::string node_name = "node";
  std::uint64_t seed = 1;
  const KindRegistry* kinds = nullptr;
  caf::actor_clock::time_point epoch{};
  DeliveryDigest* digest = nullptr;  // set in deterministic runs that want one
  std::shared_ptr<Services> services = std::make_shared<Services>();
  bool deterministic = false;        // test_coordinator: no detached bodies (one thread)
  double restart_window_s = 10.0;    // body restart intensity: at most
  int restart_max = 20;              // restart_max restarts in restart_window_s

  // The node actor (weak: the node holds this context). Set by the node before it spawns
  // any shell; bodies send it their control requests.
  mutable caf::actor_addr node;

  // Robot time against the actor clock: its scale (robot seconds per clock second; real
  // mode: > 1 runs the robot faster), paused or running, changed at run time by the node
  // (`cog sok clock`); carries on from a restored checkpoint's robot time.
  mutable RobotClock clock;

  /// Actor-clock seconds since the epoch at t.
  double clock_s(caf::actor_clock::time_point t) const { return std::chrono::duration<double>(t - epoch).count(); }
  /// Robot seconds at actor-clock time t.
  double robot_time(caf::actor_clock::time_point t) const { return clock.robot_time(clock_s(t)); }
  /// The actor-clock duration of `robot_s` robot seconds at the current scale (for delayed
  /// messages); below 0 (or NaN) it is 0, beyond kMaxDelayS robot seconds it is kMaxDelayS
  /// (s), so that any request's delay stays within the clock's range.
  caf::actor_clock::duration_type clock_duration(double robot_s) const {
    const double s = robot_s > 0 ? clock.clock_seconds(std::min(robot_s, kMaxDelayS)) : 0.0;
    return std::chrono::duration_cast<caf::actor_clock::duration_type>(std::chrono::duration<double>(std::min(s, kMaxDelayS)));
  }
  /// Makes robot time at actor-clock time `now` at least `s` seconds (a restored robot
  /// continues its own time); robot time never runs backwards.
  void continue_robot_time(double s, caf::actor_clock::time_point now) const { clock.continue_from(s, clock_s(now)); }
};
using NodeContextPtr = std::shared_ptr<const NodeContext>;

}  // namespace cog::actors

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(cog::actors::NodeContextPtr)
