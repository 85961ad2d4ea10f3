#include "devices/sea.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::devices {

double sea_time_constant(const SeaParams& p) {
  COG_REQUIRE(std::isfinite(p.bandwidth_hz) && p.bandwidth_hz > 0,
              "SEA bandwidth must be a positive number of Hz, got " << p.bandwidth_hz);
  return 1.0 / (2.0 * M_PI * p.bandwidth_hz);
}

double sea_step(const SeaParams& p, double delivered_nm, double commanded_nm, double dt) {
  COG_REQUIRE(std::isfinite(dt) && dt >= 0, "SEA step needs dt >= 0, got " << dt);
  COG_REQUIRE(std::isfinite(commanded_nm) && std::isfinite(delivered_nm),
              "SEA torques must be finite");
  const double a = 1.0 - std::exp(-dt / sea_time_constant(p));
  return delivered_nm + a * (commanded_nm - delivered_nm);
}

}  // namespace cog::devices
