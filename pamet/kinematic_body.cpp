#include "pamet/kinematic_body.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {

void validate(const KinematicBodyParams& p) {
  for (double v : {p.relax, p.noise, p.gain, p.guide_rate, p.limit})
    COG_REQUIRE(std::isfinite(v), "kinematic body: non-finite parameter");
  COG_REQUIRE(p.relax >= 0 && p.noise >= 0 && p.gain >= 0, "kinematic body: relax, noise and gain must be >= 0");
  COG_REQUIRE(p.guide_rate > 0 && p.limit > 0, "kinematic body: guide_rate and limit must be > 0");
}

namespace {

bool drives(const MaskedMuscleCommand* c, int muscle) {
  return c && (c->mask >> muscle & 1u) && muscle < static_cast<int>(c->velocity.size());
}

}  // namespace

void step_kinematic_body(const KinematicBodyParams& p, KinematicBodyState& s, const MaskedMuscleCommand* command,
                         const std::vector<double>& guide, double dt, Rng& rng) {
  COG_REQUIRE(std::isfinite(dt) && dt > 0, "kinematic body: dt must be > 0");
  COG_REQUIRE(guide.empty() || guide.size() == 16, "kinematic body: a guide has 16 values, not " << guide.size());
  for (double v : guide) COG_REQUIRE(std::isfinite(v), "kinematic body: non-finite guide");
  for (int j = 0; j < 8; ++j)
    if (drives(command, kKinematicMuscleOf[j]))
      COG_REQUIRE(std::isfinite(command->velocity[kKinematicMuscleOf[j]]), "kinematic body: non-finite velocity");
  for (int j = 0; j < 8; ++j) {
    double& q = s.q[j];
    const int m = kKinematicMuscleOf[j];
    if (!guide.empty() && guide[8 + j] > 0) q += p.guide_rate * (guide[j] - q) * dt;
    else if (drives(command, m)) q += p.gain * command->velocity[m] * dt;
    else q -= p.relax * q * dt;
    q = std::clamp(q + p.noise * rng.normal(), -p.limit, p.limit);
  }
}

}  // namespace cog::pamet
