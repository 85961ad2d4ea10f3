#include "meso/muscle.hpp"

#include <cmath>

namespace cog::meso {

bool muscle_active(const MuscleTiming& timing, double last_cmd_t, double t) {
  return last_cmd_t >= 0 && t - last_cmd_t <= timing.silence_s;
}

double ramp_stiffness(double k, double target, double tau, double dt) {
  return k + (target - k) * (1.0 - std::exp(-dt / tau));
}

}  // namespace cog::meso
