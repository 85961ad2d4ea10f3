#pragma once
// Joint pain, the thesis' motor/jlimits (§3.5.1): joint limits learned from the
// extremes of observed joint angles, shrinking slowly so the robot adapts to sensor
// drift, and a pain signal δ = ((θ − θ_L0)/(θ_L1 − θ_L0))² inside the pain band next
// to each limit (0 outside). Angles in radians, time in seconds.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace cog::meso {

/// Constants of joint pain for n joints.
struct JlimitsParams {
  int num_joints = 0;
  Eigen::VectorXd band_low;   // fraction of the range that hurts next to the low limit (thesis ~0.15)
  Eigen::VectorXd band_high;  // same next to the high limit
  double decay_tau_s = 7200;  // s, time constant with which the learned range shrinks
  double min_range_rad = 0.05;  // rad, a joint whose learned range is smaller gives no pain
};

/// Learned limits. A joint is `known` once it has been observed (or loaded).
struct JlimitsState {
  Eigen::VectorXd lo, hi;  // rad, learned low / high limits
  std::vector<bool> known;
};

/// Params for n joints with a 15% pain band at each end (the thesis' "roughly 15%").
JlimitsParams jlimits_params(int num_joints, double band_fraction = 0.15);
/// Throws cog::InputError if sizes disagree or a fraction is outside [0, 0.5] or non-finite.
void validate(const JlimitsParams& p);
/// A state that knows no limits yet.
JlimitsState jlimits_init(const JlimitsParams& p);

/// One observation of θ after dt seconds: the known range shrinks toward its middle by
/// the factor exp(−dt/τ), then widens to include θ. Throws cog::InputError (state
/// unchanged) on a wrong size, a non-finite angle or dt < 0.
void jlimits_update(const JlimitsParams& p, JlimitsState& s, const Eigen::VectorXd& theta, double dt);

/// Pain boundaries θ_L0 (low side) and θ_H0 (high side) of joint j (rad).
double pain_boundary_low(const JlimitsParams& p, const JlimitsState& s, int j);
double pain_boundary_high(const JlimitsParams& p, const JlimitsState& s, int j);

/// Pain δ of joint j at angle θ: ((θ − θ_L0)/(θ_L1 − θ_L0))² between a pain boundary and
/// its limit, 0 in between and for unknown or too-small ranges; in [0, 1].
double joint_pain(const JlimitsParams& p, const JlimitsState& s, int j, double theta);
/// Pain of every joint (throws cog::InputError on a wrong size or non-finite angle).
Eigen::VectorXd joint_pain(const JlimitsParams& p, const JlimitsState& s, const Eigen::VectorXd& theta);

/// The learned limits as bytes (magic, count, limits, checksum) for parameter memory.
std::string jlimits_save(const JlimitsState& s);
/// Restores limits from jlimits_save's bytes. A blob that is truncated, has a wrong
/// magic, count or checksum, or holds non-finite or inverted limits is refused with
/// cog::InputError and the state is left unchanged.
void jlimits_load(const JlimitsParams& p, JlimitsState& s, const std::string& blob);

}  // namespace cog::meso
