#include "perception/touch.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::perception {

const std::array<const char*, kTactileChannels> kTactileChannelNames = {
    "thumb_inner", "thumb_outer", "finger_inner", "finger_outer", "paddle_inner", "paddle_outer"};

void validate(const TouchParams& p) {
  COG_REQUIRE(std::isfinite(p.sample_rate_hz) && p.sample_rate_hz > 0,
              "TouchParams.sample_rate_hz must be > 0, got " << p.sample_rate_hz);
  COG_REQUIRE(std::isfinite(p.lowpass_tau_s) && p.lowpass_tau_s >= 0,
              "TouchParams.lowpass_tau_s must be >= 0, got " << p.lowpass_tau_s);
  COG_REQUIRE(std::isfinite(p.min_rise_tau_s) && p.min_rise_tau_s > 0,
              "TouchParams.min_rise_tau_s must be > 0, got " << p.min_rise_tau_s);
  COG_REQUIRE(std::isfinite(p.min_span) && p.min_span > 0, "TouchParams.min_span must be > 0, got " << p.min_span);
}

TouchSample touch_step(const TouchParams& p, TouchState& s, const TouchSample& raw) {
  validate(p);
  for (std::size_t i = 0; i < kTactileChannels; ++i)
    COG_REQUIRE(std::isfinite(raw[i]), "touch sample for " << kTactileChannelNames[i] << " is not finite");
  const double dt = 1.0 / p.sample_rate_hz;
  // Exact discretisation of first-order lags: fraction of the gap closed per sample.
  const double a_filter = p.lowpass_tau_s > 0 ? 1.0 - std::exp(-dt / p.lowpass_tau_s) : 1.0;
  const double a_min = 1.0 - std::exp(-dt / p.min_rise_tau_s);
  for (std::size_t i = 0; i < kTactileChannels; ++i) {
    double& f = s.filtered[i];
    double& lo = s.minimum[i];
    double& hi = s.max_excursion[i];
    if (!s.initialised) {
      f = lo = raw[i];
      hi = 0.0;
    } else {
      f += a_filter * (raw[i] - f);
      if (f < lo)
        lo = f;  // falling: follow at once
      else
        lo += a_min * (f - lo);  // rising: one-second lag, so a steady touch habituates
      hi = std::max(hi, f - lo);
    }
    s.output[i] = hi < p.min_span ? 0.0 : std::clamp((f - lo) / hi, 0.0, 1.0);
  }
  s.initialised = true;
  ++s.samples;
  return s.output;
}

}  // namespace cog::perception
