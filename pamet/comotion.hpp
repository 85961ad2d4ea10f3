#pragma once
// The proto-transform-modeller's cheap relatedness test (thesis §6.4: a transform
// modeller is worth running for "every pair of state parameters" that might be two views
// of one process): two views of one process move together. Each stream, sampled at the
// proto-module's instants, gives a speed per instant (‖v_t − v_{t−1}‖, in its own units);
// the pair's score is Spearman's rank correlation of the two speed series over the
// instants both streams have and where both moved (a value repeated exactly, a pose
// held or a tracker holding a junk target, is no observation of the other's motion;
// ties get their mean rank). Ranks make it scale-free and blind to units, and the
// tracker's jumps to junk count as no more than the fastest speeds; O(window log
// window) per judgement. Unrelated streams score ≈ 0 (±0.2 over a window of the test's
// babble); the test arm with a tracker on its hand 40-50 % of the time ≈ 0.5.
#include <cstddef>
#include <deque>
#include <vector>

namespace cog::pamet {

/// Constants of the relatedness test.
struct ComotionParams {
  std::size_t window = 300;       // speeds kept per stream (instants), ≥ 10
  std::size_t min_samples = 100;  // instants both streams need before the pair is judged, in [10, window]
  double threshold = 0.3;         // ρ ≥ this: related, in (0, 1]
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
/// Spearman's ρ of the two traces' speeds over their common newest instants where both
/// moved (speed > 0); 0 when there are fewer than two, or either never varies.
/// How many of their common newest instants both moved in.
std::size_t moved_together(const SpeedTrace& a, const SpeedTrace& b);
double comotion(const SpeedTrace& a, const SpeedTrace& b);
/// Whether the pair looks related: ≥ min_samples common instants, ≥ min_samples/4 of
/// them moving together, and ρ ≥ threshold.
bool related(const ComotionParams& p, const SpeedTrace& a, const SpeedTrace& b);

}  // namespace cog::pamet
