#include "devices/sensors.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::devices {

double fsr_voltage(const FsrParams& p, double force_n) {
  COG_REQUIRE(!std::isnan(force_n), "FSR force is NaN");
  COG_REQUIRE(p.v_max > 0 && p.half_force_n > 0, "FSR parameters must be positive");
  const double f = std::max(0.0, force_n);
  if (std::isinf(f)) return p.v_max;
  return p.v_max * f / (f + p.half_force_n);
}

std::array<double, 2> inclination(const double* m) {
  // Row-major: element (r, c) is m[3r + c]; column c is axis c in world coordinates.
  const double xz = m[6], yz = m[7], zz = m[8];
  return {std::asin(std::clamp(xz, -1.0, 1.0)), std::atan2(yz, zz)};
}

}  // namespace cog::devices
