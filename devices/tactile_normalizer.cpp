#include "devices/tactile_normalizer.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::devices {
namespace {
void require_params(const TactileNormalizerParams& p) {
  COG_REQUIRE(std::isfinite(p.sample_rate_hz) && p.sample_rate_hz > 0, "tactile sample rate must be > 0 Hz");
  COG_REQUIRE(std::isfinite(p.min_rise_tau_s) && p.min_rise_tau_s > 0, "tactile minimum time constant must be > 0 s");
  COG_REQUIRE(std::isfinite(p.filter_tau_s) && p.filter_tau_s >= 0, "tactile filter time constant must be >= 0 s");
}
}  // namespace

double tactile_normalize(const TactileNormalizerParams& p, TactileChannelState& s, double sample) {
  require_params(p);
  COG_REQUIRE(std::isfinite(sample), "tactile sample is not finite");
  const double dt = 1.0 / p.sample_rate_hz;
  if (!s.started) {
    s = {true, sample, sample, sample};
    return 0.0;
  }
  s.filtered = p.filter_tau_s > 0 ? s.filtered + (1.0 - std::exp(-dt / p.filter_tau_s)) * (sample - s.filtered) : sample;
  s.maximum = std::max(s.maximum, s.filtered);
  if (s.filtered < s.minimum)
    s.minimum = s.filtered;  // no delay on falling
  else
    s.minimum += (1.0 - std::exp(-dt / p.min_rise_tau_s)) * (s.filtered - s.minimum);
  const double span = s.maximum - s.minimum;
  if (!(span > 0)) return 0.0;
  return std::clamp((s.filtered - s.minimum) / span, 0.0, 1.0);
}

std::array<double, 6> tactile_normalize(const TactileNormalizerParams& p, TactileState& s,
                                        const std::array<double, 6>& samples) {
  require_params(p);
  for (double v : samples) COG_REQUIRE(std::isfinite(v), "tactile sample is not finite");
  std::array<double, 6> out;
  for (std::size_t c = 0; c < 6; ++c) out[c] = tactile_normalize(p, s[c], samples[c]);
  return out;
}

}  // namespace cog::devices
