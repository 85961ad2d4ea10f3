#include "meso/experiments.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/check.hpp"

using namespace cog::meso;

namespace {
std::string scratch(const std::string& name) {
  const char* b = std::getenv("COG_BINARY_DIR");
  const std::filesystem::path dir =
      std::filesystem::path(b ? b : std::filesystem::temp_directory_path().string()) / "meso_figures";
  return (dir / name).string();
}
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(Experiments, FatigueStagesAndThesisTimes) {
  const std::string svg = scratch("fatigue.svg");
  std::filesystem::remove(svg);
  const FatigueResult r = fatigue_experiment(svg);
  std::cout << r.to_json().dump() << "\n";
  // (a) light exertion costs less than the influx and leaves the muscle unaffected.
  EXPECT_LT(r.max_power_light, r.p_avail);
  EXPECT_TRUE(r.light_unaffected);
  // (b) holding needs more than the influx; the short-term store goes first.
  EXPECT_GT(r.power_hold, r.p_avail);
  ASSERT_GT(r.t_short_empty, r.t_hold);
  ASSERT_GT(r.t_exhausted, r.t_short_empty);
  // Thesis: exhausted after about two robot-minutes, full recovery in about fifteen.
  EXPECT_GT(r.exhaustion_s, 90.0);
  EXPECT_LT(r.exhaustion_s, 150.0);
  EXPECT_GT(r.recovery_s, 12 * 60.0);
  EXPECT_LT(r.recovery_s, 18 * 60.0);
  // While S_S lasts, the muscle is unaffected; as S_L falls, efficiency drops and the
  // produced force falls behind the required force; exhausted, it produces nothing.
  bool diverged = false;
  for (const auto& x : r.trace) {
    if (x.t < r.t_short_empty) {
      EXPECT_DOUBLE_EQ(x.efficiency, 1.0);
    }
    if (x.t > r.t_short_empty + 30 && x.t < r.t_exhausted) {
      EXPECT_LT(x.efficiency, 1.0);
      EXPECT_NEAR(x.discomfort, 1 - x.s_l / thesis_fatigue_params().s_l0, 1e-9);
      if (std::abs(x.force) < 0.95 * std::abs(x.force_required)) diverged = true;
    }
    if (x.t > r.t_exhausted && x.t < r.t_relax) {
      EXPECT_DOUBLE_EQ(x.force, 0.0);
    }
  }
  EXPECT_TRUE(diverged);
  // During recovery S_S refills before S_L moves.
  for (std::size_t i = 1; i < r.trace.size(); ++i) {
    const auto& a = r.trace[i - 1];
    const auto& b = r.trace[i];
    if (a.t > r.t_relax + 5 && b.s_l > a.s_l) {
      EXPECT_DOUBLE_EQ(b.s_s, thesis_fatigue_params().s_s0);
    }
    if (a.t > r.t_relax + 5 && b.s_s < thesis_fatigue_params().s_s0) {
      EXPECT_EQ(b.s_l, a.s_l);
    }
  }
  EXPECT_TRUE(r.to_json().contains("exhaustion_s"));
  EXPECT_TRUE(r.to_json().contains("recovery_s"));
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
}

TEST(Experiments, FatigueScalesWithCapacity) {
  // Half the capacity: roughly half the time to exhaust (the model is not hard-coded).
  FatigueExperimentConfig cfg;
  cfg.fatigue.s_s0 /= 2;
  cfg.fatigue.s_l0 /= 2;
  cfg.max_recovery_s = 1;  // only the exhaustion matters here
  const FatigueResult half = fatigue_experiment("", cfg);
  const FatigueResult full = fatigue_experiment("", FatigueExperimentConfig{});
  EXPECT_NEAR(half.exhaustion_s / full.exhaustion_s, 0.5, 0.1);
}

TEST(Experiments, JointPainFigure310) {
  const std::string svg = scratch("joint_pain.svg");
  const JointPainResult r = joint_pain_experiment(svg);
  std::cout << r.to_json().dump() << "\n";
  // The swing ends at the low limit; the high limit was last touched 2 s before and
  // has decayed toward the middle (1.3 rad) by e^(-2/7200) since.
  EXPECT_NEAR(r.learned_low, 0.0, 1e-12);
  // (1e-6: the low limit's own decay and re-touching shift the middle very slightly.)
  EXPECT_NEAR(r.learned_high, 1.3 + 1.3 * std::exp(-2.0 / 7200.0), 1e-6);
  const double range = r.learned_high - r.learned_low;
  EXPECT_NEAR(r.pain_low_boundary, 0.15 * range, 1e-12);
  EXPECT_NEAR(r.pain_high_boundary, r.learned_high - 0.15 * range, 1e-12);
  EXPECT_NEAR(r.pain_at_low, 1.0, 1e-9);
  EXPECT_NEAR(r.pain_at_high, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.pain_at_middle, 0.0);
  EXPECT_NEAR(r.pain_half_band, 0.25, 1e-9);
  // Two hours at τ = 2 h shrink the range around its middle by about e^-1 (the small
  // motions keep it from shrinking below ±0.2 rad).
  EXPECT_GT(r.decayed_low, 0.7);
  EXPECT_LT(r.decayed_high, 1.9);
  EXPECT_NEAR(r.restored_high, 2.6, 1e-12);
  EXPECT_TRUE(r.blob_roundtrip);
  ASSERT_EQ(r.curve.size(), 261u);
  for (const auto& [x, d] : r.curve) {
    EXPECT_GE(d, 0.0);
    EXPECT_LE(d, 1.0);
    if (x > r.pain_low_boundary && x < r.pain_high_boundary) {
      EXPECT_DOUBLE_EQ(d, 0.0);
    }
  }
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
}

TEST(Experiments, CouplingComplexReversesSimpleDoesNot) {
  const std::string svg = scratch("coupling.svg");
  const CouplingResult r = coupling_experiment(svg);
  std::cout << r.to_json().dump() << "\n";
  EXPECT_TRUE(r.complex_reverses);
  EXPECT_FALSE(r.simple_reverses);
  EXPECT_GT(r.reversal_angle_rad, 0.5);
  EXPECT_LT(r.reversal_angle_rad, 2.6);
  // Simple: constant torque F·r = -1·0.5. Complex: same at home (units matched there).
  for (double t : r.tau_simple) EXPECT_NEAR(t, -0.5, 1e-12);
  EXPECT_NEAR(r.tau_complex.front(), -0.5, 1e-9);
  EXPECT_GT(r.tau_complex.back(), 0.0);
  const auto j = r.to_json();
  EXPECT_TRUE(j.contains("complex_reverses") && j.contains("simple_reverses"));
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
  EXPECT_THROW(coupling_experiment("", 1), cog::InputError);
}

TEST(Experiments, StiffnessPolyarticulateMakesEllipseIsotropic) {
  const std::string svg = scratch("stiffness.svg");
  const StiffnessResult r = stiffness_experiment(svg);
  std::cout << r.to_json().dump() << "\n";
  EXPECT_GT(r.anisotropy_mono, 1.5);
  EXPECT_TRUE(r.poly_exact);
  EXPECT_NEAR(r.anisotropy_poly, 1.0, 1e-6);
  EXPECT_GT(r.k_bi_poly, 0.0);
  const auto j = r.to_json();
  EXPECT_TRUE(j.contains("anisotropy_mono") && j.contains("anisotropy_poly"));
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
  EXPECT_THROW(stiffness_experiment("", 0.5, 0.0), cog::InputError);  // straight arm: singular
  EXPECT_THROW(stiffness_experiment("", NAN, 1.0), cog::InputError);
}

TEST(Experiments, StiffnessMonoHandComputed) {
  // At elbow 90° and shoulder 0 with equal joint stiffness k: J = [[l1, 0], [l2, l2]]
  // (columns d/dθ_sh, d/dθ_el), K_x = k·(J Jᵀ)^-1, whose eigenvalue ratio is the
  // ratio of the eigenvalues of J Jᵀ. The experiment's best ratio can only be better.
  const double l1 = 0.28, l2 = 0.34;
  Eigen::Matrix2d J;
  J << l1, 0, l2, l2;  // rows x, z (x forward, z up) at θ_sh = 0, θ_el = π/2
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(J * J.transpose());
  const double equal_k = es.eigenvalues()[1] / es.eigenvalues()[0];
  const StiffnessResult r = stiffness_experiment("", 0.0, M_PI / 2);
  EXPECT_LE(r.anisotropy_mono, equal_k + 1e-9);
  EXPECT_GT(r.anisotropy_mono, 1.2);
}

TEST(Experiments, ByName) {
  EXPECT_EQ(experiment_names().size(), 4u);
  const auto j = run_experiment("coupling", "");
  EXPECT_EQ(j.at("complex_reverses"), true);
  EXPECT_EQ(run_experiment("stiffness", "").count("anisotropy_poly"), 1u);
  EXPECT_THROW(run_experiment("nonsense", ""), cog::InputError);
}
