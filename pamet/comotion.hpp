#pragma once
// The proto-transform-modeller's cheap relatedness test (thesis §6.4: a transform
// modeller is worth running for "every pair of state parameters" that might be two views
// of one process): two views of one process move together. Each stream, sampled at the
// proto-module's instants, gives a speed per instant (‖v_t − v_{t−1}‖, in its own units);
// "moving" is a speed above the stream's median over the window, and the pair's score is
// the φ coefficient (the correlation of the two moving indicators) over the instants both
// streams have. Scale-free and blind to units, O(window) per judgement; unrelated streams
// score ≈ 0, the arm and the tracker that follows the hand part of the time ≈ its share.
#include <cstddef>
#include <deque>
#include <vector>

namespace cog::pamet {

/// Constants of the relatedness test.
struct ComotionParams {
  std::size_t window = 300;       // speeds kept per stream (instants), ≥ 10
  std::size_t min_samples = 100;  // instants both streams need before the pair is judged, in [10, window]
  double threshold = 0.25;        // φ ≥ this: related, in (0, 1]
};
/// Throws cog::InputError unless usable.
void validate(const ComotionParams& p);

/// The recent speeds of one state parameter (units of it per instant).
struct SpeedTrace {
  std::vector<double> last;   // the last value (empty before the first)
  std::deque<double> speeds;  // at most window, the newest at the back
};
/// Adds the stream's value at the next instant (the first only sets `last`). Empty,
/// non-finite or resized values throw InputError and leave the trace unchanged.
void add_value(const ComotionParams& p, SpeedTrace& s, const std::vector<double>& v);
/// φ of the two traces' moving indicators over their common newest instants (0 when
/// either has fewer than two, or never varies).
double comotion(const SpeedTrace& a, const SpeedTrace& b);
/// Whether the pair looks related: ≥ min_samples common instants and φ ≥ threshold.
bool related(const ComotionParams& p, const SpeedTrace& a, const SpeedTrace& b);

}  // namespace cog::pamet
