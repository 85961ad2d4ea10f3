#pragma once
// The emotional system (thesis §5.4.2): emo/happy and emo/sad are leaky integrators
// R ← λR + g·Σ s run at 40 Hz with λ giving a 2 s time constant. Happy sums the tactile
// channels (any touch is good touch); sad sums joint pain and fatigue discomfort.
#include <vector>

namespace cog::pamet {

/// Constants of one emotion module.
struct EmotionParams {
  double rate_hz = 40.0;   // update rate (Hz)
  double tau_s = 2.0;      // time constant (s); λ = exp(−1/(rate·τ))
  double gain = 1.0 / 80;  // input gain g; 1/(rate·τ) makes a steady input x give R ≈ x
};
/// Throws cog::InputError unless usable.
void validate(const EmotionParams& p);
/// The per-step decay factor λ = exp(−1/(rate_hz·tau_s)).
double decay_factor(const EmotionParams& p);

/// State: the output R (reward units).
struct EmotionState {
  double r = 0;
};

/// One 1/rate_hz step: R ← λR + gain·input (input = sum of this step's messages, >= 0).
/// Returns the new R. Throws InputError (state unchanged) on NaN or negative input.
double step_emotion(const EmotionParams& p, EmotionState& s, double input);

/// emo/happy's input from the six tactile channels (each >= 0): their sum.
double happy_input(const std::vector<double>& tactile);
/// emo/sad's input: Σ joint pain δ (>= 0) + Σ fatigue discomfort (>= 0).
double sad_input(const std::vector<double>& joint_pain, const std::vector<double>& discomfort);

}  // namespace cog::pamet
