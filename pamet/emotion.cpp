#include "pamet/emotion.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {

void validate(const EmotionParams& p) {
  COG_REQUIRE(std::isfinite(p.rate_hz) && p.rate_hz > 0, "emotion: rate_hz must be > 0");
  COG_REQUIRE(std::isfinite(p.tau_s) && p.tau_s > 0, "emotion: tau_s must be > 0");
  COG_REQUIRE(std::isfinite(p.gain) && p.gain >= 0, "emotion: gain must be >= 0");
}

double decay_factor(const EmotionParams& p) {
  validate(p);
  return std::exp(-1.0 / (p.rate_hz * p.tau_s));
}

double step_emotion(const EmotionParams& p, EmotionState& s, double input) {
  COG_REQUIRE(std::isfinite(input) && input >= 0, "emotion: input must be finite and >= 0");
  s.r = decay_factor(p) * s.r + p.gain * input;
  return s.r;
}

namespace {
double sum_nonneg(const std::vector<double>& x, const char* what) {
  double s = 0;
  for (double v : x) {
    COG_REQUIRE(std::isfinite(v) && v >= 0, what << ": values must be finite and >= 0");
    s += v;
  }
  return s;
}
}  // namespace

double happy_input(const std::vector<double>& tactile) {
  COG_REQUIRE(tactile.size() == 6, "emo/happy: expected 6 tactile channels, got " << tactile.size());
  return sum_nonneg(tactile, "emo/happy tactile");
}

double sad_input(const std::vector<double>& joint_pain, const std::vector<double>& discomfort) {
  return sum_nonneg(joint_pain, "emo/sad joint pain") + sum_nonneg(discomfort, "emo/sad discomfort");
}

}  // namespace cog::pamet
