#pragma once
// Restart intensity of a supervisor: at most R restarts within any window of T seconds.
// Pure logic, no CAF: time is passed in as seconds of actor-clock time.
#include <cstddef>
#include <deque>

namespace cog::supervision {

/// Sliding window of restart times. A restart at time t_i still counts at time `now` while
/// now - t_i <= period_s (inclusive, as in OTP). More than max_restarts counted restarts
/// means the supervisor has to give up.
class RestartIntensity {
 public:
  /// max_restarts >= 0 (0: no restart allowed); period_s > 0 and finite, in seconds.
  /// Throws cog::InputError on invalid values.
  RestartIntensity(int max_restarts, double period_s);

  /// Records a restart at now_s (seconds, never before the previous record) and returns
  /// true if it is within the intensity, false if it exceeds it.
  bool record(double now_s);

  /// Number of restarts still inside the window as of the last record.
  std::size_t in_window() const { return times_.size(); }

  /// The configured limit R (restarts).
  int max_restarts() const { return max_restarts_; }
  /// The configured window T (seconds).
  double period_s() const { return period_s_; }

 private:
  int max_restarts_;
  double period_s_;
  std::deque<double> times_;  // restart times in seconds, oldest first
};

/// Throws cog::InputError with a clear message unless max_restarts >= 0 and period_s is a
/// finite number > 0 (seconds).
void validate_intensity(int max_restarts, double period_s);

}  // namespace cog::supervision
