#include "pamet/finger.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {

void validate(const FingerParams& p) {
  for (double v : {p.lo, p.hi, p.spring, p.rest, p.guide_rate, p.noise})
    COG_REQUIRE(std::isfinite(v), "finger: non-finite parameter");
  COG_REQUIRE(p.lo < p.rest && p.rest < p.hi, "finger: needs lo < rest < hi");
  COG_REQUIRE(p.spring > 0 && p.guide_rate > 0 && p.noise >= 0, "finger: spring, guide_rate must be > 0, noise >= 0");
}

std::vector<double> step_finger(const FingerParams& p, FingerState& s, bool driven, double velocity, double guide,
                                const std::vector<double>& touch, double dt, Rng& rng) {
  COG_REQUIRE(std::isfinite(dt) && dt > 0, "finger: dt must be > 0");
  COG_REQUIRE(!driven || std::isfinite(velocity), "finger: non-finite velocity");
  COG_REQUIRE(touch.empty() || touch.size() == 6, "finger: touch has " << touch.size() << " channels, not 6");
  for (double v : touch) COG_REQUIRE(std::isfinite(v), "finger: non-finite touch");
  if (std::isfinite(guide)) {  // the trainer's hand moves the finger; the muscle gives way
    s.theta = std::clamp(s.theta + dt * p.guide_rate * (guide - s.theta), p.lo, p.hi);
    s.x = s.theta;
  } else if (driven) {
    s.x = std::clamp(s.x + velocity * dt, p.lo - 0.1, p.hi + 0.1);
    s.theta = std::clamp(s.theta + dt * p.spring * (s.x - s.theta), p.lo, p.hi);
  } else {  // limp: the set point follows the joint
    s.x = s.theta;
  }
  std::vector<double> tactile(6);
  for (std::size_t i = 0; i < 6; ++i)
    tactile[i] = (touch.empty() ? 0.0 : std::clamp(touch[i], 0.0, 1.0)) + p.noise * rng.uniform();
  return tactile;
}

}  // namespace cog::pamet
