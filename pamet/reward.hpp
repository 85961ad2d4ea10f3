#pragma once
// Reward conditioning shared by the action and trigger modellers (thesis §6.2, §6.3):
// detrend, smooth, differentiate and threshold the raw reward R into discrete reward
// events (the onsets of the thresholded pulses).
#include <cstddef>
#include <vector>

namespace cog::pamet {

/// Constants of reward conditioning.
struct RewardParams {
  double dt = 0.02;               // sample period (s)
  std::size_t smooth_half = 5;    // half-width of the centred moving average (samples)
  double rise_threshold = 0.5;    // dR/dt above this marks a pulse (reward units/s): a squeeze
                                  // (two channels at 1) lifts emo/happy by ~1/s, a light tap ~0.3/s
  double refractory_s = 1.0;      // minimum time between two events (s)
  bool detrend = true;            // subtract the batch's least-squares line first
};
/// Throws cog::InputError unless the params are usable.
void validate(const RewardParams& p);

/// Sample indices of the reward events in R (onset of each pulse of dR/dt > threshold,
/// at most one per refractory period). Throws InputError on NaN.
std::vector<std::size_t> reward_events(const RewardParams& p, const std::vector<double>& r);

/// Subtracts the least-squares straight line from x (returns a copy).
std::vector<double> detrend_linear(const std::vector<double>& x);

}  // namespace cog::pamet
