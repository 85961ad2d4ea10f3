#pragma once
// The thesis' meso experiments as pure functions: each runs deterministically, returns
// a result struct (to_json() for reports) and writes an SVG figure to svg_path (no
// figure if svg_path is empty).
//   fatigue     Figure 3-11: four stages of exertion of one muscle holding the forearm
//   joint-pain  Figure 3-10: pain through a joint's range, learned limits, decay
//   coupling    Figure 3-7: a two-joint muscle's elbow torque under both skeletal models
//   stiffness   §3.1: endpoint stiffness ellipses with and without the biarticulate muscle
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "meso/fatigue.hpp"
#include "meso/forearm.hpp"

namespace cog::meso {

// ---- fatigue -------------------------------------------------------------------------

/// Settings of the holding experiment (defaults reproduce the thesis' tuning).
struct FatigueExperimentConfig {
  ForearmParams arm;
  FatigueParams fatigue = thesis_fatigue_params();
  double light_s = 20;             // s, stage (a): light exertion before the hold
  double light_stiffness = 2;      // N·m/rad during (a)
  double hold_stiffness = 10;      // N·m/rad while holding the forearm at 90°
  double raise_s = 2;              // s to move the set point up to the hold
  double after_exhaustion_s = 10;  // s of further commands after S_L reaches 0
  double max_hold_s = 900;         // s, give up holding after this long
  double max_recovery_s = 3600;    // s, give up waiting for recovery after this long
  double sample_s = 0.5;           // s between trace samples
  double dt = 0.002;               // s, msprings step (500 Hz)
};

/// One trace sample of the holding experiment.
struct FatigueSample {
  double t, theta, s_s, s_l, discomfort, efficiency, force_required, force, power;
};

struct FatigueResult {
  double exhaustion_s = -1;   // s from the start of the hold until S_L = 0 (−1: never)
  double recovery_s = -1;     // s from relaxing until both stores are full (−1: never)
  double t_hold = 0;          // s, start of the hold: stage (b) begins (P > P_avail)
  double t_short_empty = -1;  // s, S_S = 0: stage (c) begins
  double t_exhausted = -1;    // s, S_L = 0
  double t_relax = -1;        // s, commands stop: stage (d)
  double t_recovered = -1;    // s, both stores full again
  double p_avail = 0;         // W
  double max_power_light = 0; // W, largest P during stage (a)
  double power_hold = 0;      // W, P one second into the hold
  bool light_unaffected = false;  // stores still full at the end of (a)
  std::vector<FatigueSample> trace;
  nlohmann::json to_json() const;  // exhaustion_s, recovery_s and the stage times
};

/// Holds the simulated forearm at 90° with one muscle (simple coupling, r = 1) until
/// it exhausts, then lets it go limp and recover.
FatigueResult fatigue_experiment(const std::string& svg_path, const FatigueExperimentConfig& cfg = {});

// ---- joint pain ----------------------------------------------------------------------

struct JointPainResult {
  double learned_low = 0, learned_high = 0;               // rad, after exercising
  double pain_low_boundary = 0, pain_high_boundary = 0;   // rad, θ_L0 and θ_H0
  double pain_at_low = 0, pain_at_high = 0, pain_at_middle = 0;
  double pain_half_band = 0;          // δ halfway between θ_H0 and θ_H1 (0.25 by the formula)
  double decayed_low = 0, decayed_high = 0;  // rad, after two hours without stretching
  double restored_high = 0;           // rad, after one stretch to the top
  bool blob_roundtrip = false;        // saved limits load back identically
  std::vector<std::pair<double, double>> curve;  // (θ, δ) over the joint's range
  nlohmann::json to_json() const;
};

/// Exercises r_elbow over its range, sweeps the pain response (Figure 3-10), then lets
/// the limits decay for two robot-hours of small motions and stretches once.
JointPainResult joint_pain_experiment(const std::string& svg_path);

// ---- coupling ------------------------------------------------------------------------

struct CouplingResult {
  bool complex_reverses = false;   // the complex model's torque changes sign in range
  bool simple_reverses = false;    // the simple model's torque changes sign in range
  double reversal_angle_rad = -1;  // elbow angle of the complex model's first sign change
  double force = 0;                // N·m-units applied by the muscle
  std::vector<double> elbow, tau_simple, tau_complex;  // rad, N·m
  nlohmann::json to_json() const;
};

/// Elbow torque of the Biceps (spanning r_sh_a and r_elbow) at constant force over the
/// elbow's range [0, 2.6] rad, other joints at home, under both skeletal models.
CouplingResult coupling_experiment(const std::string& svg_path, int samples = 261);

// ---- stiffness -----------------------------------------------------------------------

/// Endpoint stiffness ellipse of the hand in the sagittal plane (N/m).
struct StiffnessEllipse {
  double major = 0, minor = 0;  // N/m, eigenvalues of the endpoint stiffness
  double angle_rad = 0;         // direction of the major axis from the forward axis
};

struct StiffnessResult {
  double shoulder = 0, elbow = 0;  // rad, posture (r_sh_a, r_elbow)
  double anisotropy_mono = 0;      // major/minor with ShA and El only, at their best ratio
  double anisotropy_poly = 0;      // major/minor with the Biceps added and tuned
  bool poly_exact = false;         // isotropy solved exactly with non-negative stiffnesses
  double k_sh_mono = 0, k_el_mono = 0;                // N·m/rad
  double k_sh_poly = 0, k_el_poly = 0, k_bi_poly = 0;  // N·m/rad
  StiffnessEllipse mono, poly;
  nlohmann::json to_json() const;
};

/// Endpoint stiffness of the right arm in the sagittal plane (r_sh_a, r_elbow; simple
/// coupling; hand at the palm) at the given posture, with and without the Biceps.
StiffnessResult stiffness_experiment(const std::string& svg_path, double shoulder = 0.5, double elbow = 1.5);

// ---- by name -------------------------------------------------------------------------

/// Names of the experiments above: "fatigue", "joint-pain", "coupling", "stiffness".
std::vector<std::string> experiment_names();
/// Runs one experiment by name with its defaults, writes its figure to svg_path and
/// returns its to_json(). Throws cog::InputError for an unknown name.
nlohmann::json run_experiment(const std::string& name, const std::string& svg_path);

}  // namespace cog::meso

namespace cog {
class ExperimentRegistry;
/// Registers the meso experiments for `cog experiment`; figures go to
/// OUT/<name>/<name>.svg and the metrics gain a "figure" key with that path.
void register_meso_experiments(ExperimentRegistry& reg);
}  // namespace cog
