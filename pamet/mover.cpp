#include "pamet/mover.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {

const std::vector<std::string>& right_arm_muscles() {
  static const std::vector<std::string> m{"ShA", "ShB", "ShC", "El", "WrA", "WrB"};
  return m;
}

const std::vector<std::string>& hand_muscles() {
  static const std::vector<std::string> m{"Paddle", "Thumb"};
  return m;
}

const std::vector<MoverSpec>& right_arm_movers() {
  static const std::vector<MoverSpec> t{
      {"Sb+Sc-", {0, 2, -2, 0, 0, 0}}, {"Sb+Sc+", {0, 2, 2, 0, 0, 0}},
      {"Sc+", {0, 0, 3, 0, 0, 0}},     {"Sa+E+", {3, 0, 0, 2, 0, 0}},
      {"Sa+E-", {3, 0, 0, -2, 0, 0}},  {"Sa+", {2, 0, 0, 0, 0, 0}},
      {"Sb+E+", {0, 2, 0, 3, 0, 0}},   {"Sb+E-", {0, 2, 0, -3, 0, 0}},
      {"E+", {0, 0, 0, 3, 0, 0}},      {"E+Wa+", {0, 0, 0, 3, 2, 0}},
      {"Wa+", {0, 0, 0, 0, 2, 0}},     {"Wb+", {0, 0, 0, 0, 0, 2}},
      {"Wa+Wb+", {0, 0, 0, 0, 2, 2}}};
  return t;
}

const std::vector<MoverSpec>& hand_movers() {
  static const std::vector<MoverSpec> t{{"pinch", {-1, 1}}, {"point", {-1, -1}}};
  return t;
}

void validate(const MoverGroupParams& p) {
  COG_REQUIRE(!p.muscles.empty() && p.muscles.size() <= 64, "mover group '" << p.group << "': needs 1..64 muscles");
  COG_REQUIRE(!p.movers.empty(), "mover group '" << p.group << "': no movers");
  for (const auto& m : p.movers) {
    COG_REQUIRE(m.velocity.size() == p.muscles.size(),
                "mover '" << m.name << "': " << m.velocity.size() << " velocities for " << p.muscles.size() << " muscles");
    for (double v : m.velocity) COG_REQUIRE(std::isfinite(v), "mover '" << m.name << "': non-finite velocity");
  }
  COG_REQUIRE(std::isfinite(p.stiffness) && p.stiffness >= 0, "mover group: stiffness must be >= 0");
  COG_REQUIRE(std::isfinite(p.velocity_scale) && p.velocity_scale > 0, "mover group: velocity_scale must be > 0");
  COG_REQUIRE(std::isfinite(p.base_rate) && p.base_rate >= 0, "mover group: base_rate must be >= 0");
  COG_REQUIRE(std::isfinite(p.rate_halving_s) && p.rate_halving_s > 0, "mover group: rate_halving_s must be > 0");
  COG_REQUIRE(p.min_duration_s > 0 && p.max_duration_s >= p.min_duration_s && std::isfinite(p.max_duration_s),
              "mover group: need 0 < min_duration_s <= max_duration_s");
  COG_REQUIRE(p.min_level >= 0 && p.max_level >= p.min_level && std::isfinite(p.max_level),
              "mover group: need 0 <= min_level <= max_level");
}

MoverGroupParams make_mover_group(std::string group, std::vector<std::string> muscles,
                                  std::vector<MoverSpec> movers) {
  MoverGroupParams p;
  p.group = std::move(group);
  p.muscles = std::move(muscles);
  p.movers = std::move(movers);
  validate(p);
  return p;
}

// Fixed stiffnesses within meso's per-muscle limits (motor/msprings refuses more): the
// arm's wrist muscles take at most 8 N·m/rad, the hand's at most 3.
MoverGroupParams right_arm_group() {
  auto p = make_mover_group("right_arm", right_arm_muscles(), right_arm_movers());
  p.stiffness = 6.0;
  return p;
}

MoverGroupParams hand_group() {
  auto p = make_mover_group("hand", hand_muscles(), hand_movers());
  p.stiffness = 2.0;
  return p;
}

MoverGroupState init_mover_group(const MoverGroupParams& p) {
  MoverGroupState s;
  s.external_s.assign(p.movers.size(), 0.0);
  return s;
}

double spontaneous_rate(const MoverGroupParams& p, const MoverGroupState& s, std::size_t i) {
  COG_REQUIRE(i < p.movers.size() && i < s.external_s.size(), "spontaneous_rate: mover index out of range");
  return p.base_rate * s.rate_scale / (1.0 + s.external_s[i] / p.rate_halving_s);
}

MaskedMuscleCommand mover_command(const MoverGroupParams& p, std::size_t i, double a) {
  COG_REQUIRE(i < p.movers.size(), "mover_command: mover index out of range");
  COG_REQUIRE(std::isfinite(a), "mover_command: non-finite activation");
  MaskedMuscleCommand c;
  c.velocity.assign(p.muscles.size(), 0.0);
  c.stiffness.assign(p.muscles.size(), 0.0);
  for (std::size_t j = 0; j < p.muscles.size(); ++j) {
    const double v = p.movers[i].velocity[j] * p.velocity_scale;
    if (v != 0.0) {
      c.mask |= std::uint64_t{1} << j;
      c.velocity[j] = v * a;
      c.stiffness[j] = p.stiffness;
    }
  }
  return c;
}

MoverGroupOutput step_mover_group(const MoverGroupParams& p, MoverGroupState& s,
                                  const std::vector<std::optional<double>>& external, double dt,
                                  Rng& rng) {
  COG_REQUIRE(std::isfinite(dt) && dt > 0, "step_mover_group: dt must be > 0");
  COG_REQUIRE(external.size() == p.movers.size(),
              "step_mover_group: " << external.size() << " external inputs for " << p.movers.size() << " movers");
  COG_REQUIRE(s.external_s.size() == p.movers.size(), "step_mover_group: state does not match params");
  COG_REQUIRE(s.active >= -1 && s.active < static_cast<int>(p.movers.size()), "step_mover_group: active index out of range");
  COG_REQUIRE(std::isfinite(s.rate_scale) && s.rate_scale >= 0 && s.rate_scale <= 1,
              "step_mover_group: rate_scale must be in [0, 1]");
  for (const auto& e : external)
    if (e) COG_REQUIRE(std::isfinite(*e), "step_mover_group: non-finite external activation");

  MoverGroupOutput out;
  // External drive: the active mover keeps the group if still driven, else lowest index.
  int ext = -1;
  if (s.active >= 0 && !s.spontaneous && external[static_cast<std::size_t>(s.active)]) ext = s.active;
  for (std::size_t i = 0; ext < 0 && i < external.size(); ++i)
    if (external[i]) ext = static_cast<int>(i);
  if (ext >= 0) {
    const auto i = static_cast<std::size_t>(ext);
    s.external_s[i] += dt;
    s.active = ext;
    s.spontaneous = false;
    s.remaining_s = 0;
    out.active = ext;
    out.activation = *external[i];
    out.command = mover_command(p, i, out.activation);
    return out;
  }
  if (s.active >= 0 && !s.spontaneous) s.active = -1;  // external drive stopped
  if (s.active >= 0 && s.spontaneous) {
    s.remaining_s -= dt;
    if (s.remaining_s <= 0) { s.active = -1; s.spontaneous = false; }
  }
  if (s.active < 0) {
    for (std::size_t i = 0; i < p.movers.size(); ++i) {
      const double prob = 1.0 - std::exp(-spontaneous_rate(p, s, i) * dt);
      if (rng.uniform() < prob) {
        s.active = static_cast<int>(i);
        s.spontaneous = true;
        s.remaining_s = rng.uniform(p.min_duration_s, p.max_duration_s + 1e-12);
        const double mag = rng.uniform(p.min_level, p.max_level + 1e-12);
        s.level = rng.uniform() < 0.5 ? -mag : mag;
        break;
      }
    }
  }
  if (s.active >= 0) {
    out.active = s.active;
    out.activation = s.level;
    out.spontaneous = true;
    out.command = mover_command(p, static_cast<std::size_t>(s.active), s.level);
  } else {
    out.command.velocity.assign(p.muscles.size(), 0.0);
    out.command.stiffness.assign(p.muscles.size(), 0.0);
  }
  return out;
}

}  // namespace cog::pamet
