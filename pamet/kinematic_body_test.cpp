#include "pamet/kinematic_body.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

KinematicBodyParams quiet() {
  KinematicBodyParams p;
  p.noise = 0;
  return p;
}

// By hand, one 20 ms step: a driven joint moves gain × v × dt, an uncommanded one decays
// by relax × q × dt, a guided one moves guide_rate × (target − q) × dt, and the limits hold.
TEST(KinematicBody, StepsByHand) {
  const auto p = quiet();
  KinematicBodyState s;
  s.q = {0.5, 0, 0, 0, 0, 0, 0, 1.19};
  MaskedMuscleCommand c;
  c.mask = (1u << 1) | (1u << 8);  // ShB and the thumb's muscle (slot 8)
  c.velocity.assign(9, 0.0);
  c.velocity[1] = 2.0;
  c.velocity[8] = 20.0;
  Rng rng(1);
  step_kinematic_body(p, s, &c, {}, 0.02, rng);
  EXPECT_NEAR(s.q[0], 0.5 - 0.2 * 0.5 * 0.02, 1e-12);  // relaxing
  EXPECT_NEAR(s.q[1], 0.1 * 2.0 * 0.02, 1e-12);        // driven
  EXPECT_DOUBLE_EQ(s.q[7], 1.2);                        // 1.19 + 0.04, held at the limit
  std::vector<double> guide(16, 0.0);
  guide[3] = 0.8;   // the elbow's target
  guide[11] = 1.0;  // ... held
  step_kinematic_body(p, s, &c, guide, 0.02, rng);
  EXPECT_NEAR(s.q[3], 3.0 * 0.8 * 0.02, 1e-12);
}

// The same seed gives the same noise; the noise is σ = noise per step.
TEST(KinematicBody, NoiseIsSeeded) {
  KinematicBodyParams p;
  KinematicBodyState a, b;
  Rng ra(7), rb(7);
  for (int i = 0; i < 100; ++i) {
    step_kinematic_body(p, a, nullptr, {}, 0.02, ra);
    step_kinematic_body(p, b, nullptr, {}, 0.02, rb);
  }
  EXPECT_EQ(a.q, b.q);
  EXPECT_NE(a.q[0], 0.0);
  EXPECT_LT(std::fabs(a.q[0]), 0.01);
}

TEST(KinematicBody, BadInputIsRefusedAndChangesNothing) {
  const auto p = quiet();
  KinematicBodyState s;
  s.q[2] = 0.3;
  const auto before = s.q;
  Rng rng(1);
  MaskedMuscleCommand c;
  c.mask = 1u << 2;
  c.velocity.assign(9, 0.0);
  c.velocity[2] = NAN;
  EXPECT_THROW(step_kinematic_body(p, s, &c, {}, 0.02, rng), InputError);
  EXPECT_THROW(step_kinematic_body(p, s, nullptr, std::vector<double>(3, 0.0), 0.02, rng), InputError);
  EXPECT_THROW(step_kinematic_body(p, s, nullptr, {}, 0.0, rng), InputError);
  EXPECT_EQ(s.q, before);
  c.mask = 0;  // a NaN the step does not use is no error
  EXPECT_NO_THROW(step_kinematic_body(p, s, &c, {}, 0.02, rng));
  KinematicBodyParams bad;
  bad.relax = -1;
  EXPECT_THROW(validate(bad), InputError);
  bad = KinematicBodyParams{};
  bad.limit = NAN;
  EXPECT_THROW(validate(bad), InputError);
}

}  // namespace
}  // namespace cog::pamet
