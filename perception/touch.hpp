#pragma once
// Touch (thesis §4.1): six tactile channels sampled at 50 Hz, each low-pass filtered and
// normalised to 0..1 between an adaptive minimum and the maximum filtered value seen.
// The minimum tracks the filtered signal with a one-second time constant while the
// signal rises above it and follows at once when the signal falls below it; so a
// steady touch habituates (its output decays to 0) and zero-offset drift is removed.
// Reading of the thesis' "maximum observed filtered signal": the signal is measured
// above the adaptive minimum (the zero-offset compensation), so
//   output = clip((filtered - minimum) / max_excursion, 0, 1),
// with max_excursion the largest (filtered - minimum) seen. (Normalising by the largest
// raw filtered value would pin a first steady touch at 1 and never habituate.)
#include <array>
#include <cstddef>

namespace cog::perception {

/// Number of tactile channels, in order: thumb_inner, thumb_outer, finger_inner,
/// finger_outer, paddle_inner, paddle_outer.
inline constexpr std::size_t kTactileChannels = 6;
/// Names of the tactile channels, index-aligned with TouchSample.
extern const std::array<const char*, kTactileChannels> kTactileChannelNames;

/// One sample of the six channels (raw sensor units, e.g. volts) or their output (0..1).
using TouchSample = std::array<double, kTactileChannels>;

/// Constant parameters of the touch filter.
struct TouchParams {
  double sample_rate_hz = 50.0;   ///< sampling rate (Hz); thesis: 50 Hz
  double lowpass_tau_s = 0.04;    ///< time constant of the first-order low-pass (s); our choice, 2 samples
  double min_rise_tau_s = 1.0;    ///< time constant of the adaptive minimum on rising signal (s); thesis: 1 s
  double min_span = 1e-6;         ///< max_excursion (raw units) below which the output is 0 (no touch seen yet)
};

/// Per-channel filter state. Empty (initialised == false) until the first sample.
struct TouchState {
  bool initialised = false;
  TouchSample filtered{};  ///< low-passed signal (raw units)
  TouchSample minimum{};   ///< adaptive minimum (raw units)
  TouchSample max_excursion{};  ///< largest (filtered - minimum) seen (raw units)
  TouchSample output{};    ///< last normalised output (0..1)
  long samples = 0;        ///< samples processed
};

/// Checks the parameters; throws cog::InputError naming the bad field.
void validate(const TouchParams& p);

/// Processes one 50 Hz sample of raw values; returns (and stores in state.output) the
/// normalised, clipped output (0..1). A non-finite raw value throws cog::InputError and
/// leaves the state unchanged. The first sample initialises filter, minimum and maximum.
TouchSample touch_step(const TouchParams& p, TouchState& s, const TouchSample& raw);

}  // namespace cog::perception
