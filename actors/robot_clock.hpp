#pragma once
// Robot time on a real-time node, changed at run time (`cog sok clock`, the page's run
// control): robot time runs at `scale` robot seconds per clock second, stands still while
// paused, and never jumps when either changes. Pure: the clock's reading is passed in
// (seconds of the actor clock since the node's epoch). Safe to read from any thread; one
// writer (the node actor).
#include <mutex>
#include <string>

namespace cog::actors {

/// The fastest a robot may be asked to run (robot seconds per clock second).
inline constexpr double kMaxTimeScale = 100;
/// While the robot is paused, a module's loop looks again this often (clock seconds).
inline constexpr double kPausedPollS = 0.05;

class RobotClock {
 public:
  /// Runs at `scale` (0 < scale <= kMaxTimeScale; checked by set_scale's callers).
  explicit RobotClock(double scale = 1.0) : scale_(scale) {}

  /// Robot seconds at clock second `wall_s`.
  double robot_time(double wall_s) const;
  /// Robot seconds per clock second while running.
  double scale() const;
  /// Whether robot time stands still.
  bool paused() const;
  /// Clock seconds that `robot_s` robot seconds take at the current scale (paused or not).
  double clock_seconds(double robot_s) const;

  /// From clock second `wall_s` on, robot time runs at `scale` (robot time continuous).
  /// Throws cog::InputError unless 0 < scale <= kMaxTimeScale; nothing changes then.
  void set_scale(double scale, double wall_s);
  /// Robot time stands still from `wall_s` (already paused: nothing changes).
  void pause(double wall_s);
  /// Robot time runs again from `wall_s` where it stood (running: nothing changes).
  void run(double wall_s);
  /// Robot time at `wall_s` becomes at least `robot_s` (a restored robot continues its own
  /// time); it never runs backwards.
  void continue_from(double robot_s, double wall_s);

 private:
  double robot_at(double wall_s) const;  // with m_ held

  mutable std::mutex m_;
  double since_wall_s_ = 0;   // the clock second of the last change
  double robot_at_since_ = 0; // robot time then
  double scale_;
  bool paused_ = false;
};

/// "robot time T s, time scale xK, running|paused": what `cog sok clock` answers.
std::string describe_clock(const RobotClock& c, double wall_s);

}  // namespace cog::actors
