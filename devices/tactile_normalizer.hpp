#pragma once
// The tactile signal conditioning of the thesis (§4.1, done in glue/uei): each of the six
// channels is sampled at 50 Hz and turned into a value in [0, 1], normalized and clipped
// between an adaptive minimum and maximum. The maximum is the largest filtered value seen;
// the minimum tracks the filtered value with a 1 s time constant on rising transitions
// and no delay on falling ones. This cancels drift of the sensors' zero offset and makes
// touch habituate to a steady stimulus.
#include <array>

namespace cog::devices {

/// Constant parameters of the normalizer.
struct TactileNormalizerParams {
  double sample_rate_hz = 50.0;  ///< sampling rate of the tactile channels (Hz); thesis: 50
  double min_rise_tau_s = 1.0;   ///< time constant of the minimum on rising signal (s); thesis: 1
  double filter_tau_s = 0.0;     ///< optional first-order low-pass on the raw signal (s); 0 = none
};

/// State of one channel.
struct TactileChannelState {
  bool started = false;
  double filtered = 0;  ///< low-passed signal (input units, e.g. V)
  double minimum = 0;   ///< adaptive minimum (input units)
  double maximum = 0;   ///< largest filtered value seen (input units)
};

/// Feed one sample (one 1/sample_rate period) of a channel; returns the normalized
/// touch value in [0, 1]: (filtered - minimum)/(maximum - minimum), clipped, and 0 while
/// maximum == minimum. The first sample sets filtered, minimum and maximum to itself.
/// A NaN or infinite sample throws cog::InputError and leaves the state unchanged.
double tactile_normalize(const TactileNormalizerParams& p, TactileChannelState& s, double sample);

/// The six channels (kTactileChannels order) together.
using TactileState = std::array<TactileChannelState, 6>;

/// Feed one sample of all six channels (all-or-nothing on bad input); returns [0, 1] values.
std::array<double, 6> tactile_normalize(const TactileNormalizerParams& p, TactileState& s,
                                        const std::array<double, 6>& samples);

}  // namespace cog::devices
