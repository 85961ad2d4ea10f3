#include "meso/fatigue.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::meso {

// Tuning (checked by experiments_test). Holding the simulated forearm (forearm.hpp:
// 1.6 kg, centre of mass 0.17 m, 2.7 N·m of gravity torque) at 90° with K = 10 N·m/rad
// costs P = β|F| + γK ≈ 2.7 + 2 W at first and more as the weakening arm sags and the
// spring stretches (about 6 W on average). Recovery refills S_S0 + S_L0 at P_avail when
// the muscle is limp (P ≈ 0), so S_S0 + S_L0 = 900 s · P_avail gives fifteen minutes;
// and S/(P̄ − P_avail) = 120 s gives the two minutes: P_avail ≈ 0.72 W, S ≈ 646 J.
// Light exertion (K = 2 N·m/rad, no load) costs γK = 0.4 W < P_avail: no fatigue.
FatigueParams thesis_fatigue_params() {
  FatigueParams p;
  p.s_l0 = 100.0 * p.s_s0;
  return p;
}

FatigueState fatigue_full(const FatigueParams& p) { return FatigueState{p.s_s0, p.s_l0}; }

void validate(const FatigueParams& p) {
  auto ok = [](double x) { return std::isfinite(x) && x >= 0; };
  COG_REQUIRE(ok(p.alpha) && ok(p.beta) && ok(p.gamma) && ok(p.p_avail),
              "fatigue params: alpha, beta, gamma and p_avail must be finite and >= 0");
  COG_REQUIRE(std::isfinite(p.s_s0) && p.s_s0 > 0 && std::isfinite(p.s_l0) && p.s_l0 > 0,
              "fatigue params: store capacities s_s0 and s_l0 must be finite and > 0");
}

double fatigue_power(const FatigueParams& p, double force, double velocity, double stiffness) {
  return p.alpha * std::abs(force * velocity) + p.beta * std::abs(force) + p.gamma * std::abs(stiffness);
}

double fatigue_efficiency(const FatigueParams& p, const FatigueState& s) {
  return std::sqrt(std::clamp(s.s_l / p.s_l0, 0.0, 1.0));
}

double fatigue_discomfort(const FatigueParams& p, const FatigueState& s) {
  return 1.0 - std::clamp(s.s_l / p.s_l0, 0.0, 1.0);
}

FatigueOutput fatigue_step(const FatigueParams& p, FatigueState& s, double force, double velocity,
                           double stiffness, double dt) {
  COG_REQUIRE(std::isfinite(force) && std::isfinite(velocity) && std::isfinite(stiffness),
              "fatigue_step: force, velocity and stiffness must be finite");
  COG_REQUIRE(std::isfinite(dt) && dt > 0, "fatigue_step: dt must be finite and > 0, got " << dt);
  FatigueOutput out;
  out.power = fatigue_power(p, force, velocity, stiffness);
  double s_req = out.power * dt;
  double s_avail = p.p_avail * dt;
  // Deplete the influx first.
  double use = std::min(s_req, s_avail);
  s_req -= use;
  s_avail -= use;
  // Then the short-term store, then the long-term store.
  if (s_req > 0) {
    use = std::min(s_req, s.s_s);
    s.s_s -= use;
    s_req -= use;
  }
  if (s_req > 0) {
    use = std::min(s_req, s.s_l);
    s.s_l -= use;
    s_req -= use;
  }
  // Leftover influx refills the short-term store first, then the long-term store.
  if (s_avail > 0) {
    use = std::min(s_avail, p.s_s0 - s.s_s);
    s.s_s += use;
    s_avail -= use;
  }
  if (s_avail > 0) {
    use = std::min(s_avail, p.s_l0 - s.s_l);
    s.s_l += use;
    s_avail -= use;
  }
  s.s_s = std::clamp(s.s_s, 0.0, p.s_s0);
  s.s_l = std::clamp(s.s_l, 0.0, p.s_l0);
  out.efficiency = fatigue_efficiency(p, s);
  out.discomfort = fatigue_discomfort(p, s);
  return out;
}

}  // namespace cog::meso
