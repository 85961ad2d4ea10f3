#pragma once
// `cog experiment reach` (thesis §5.3.5, §7.4: "it can almost move its arm to where it is
// looking"): on the simulated Cog (devices/ CogSim, no actors), the arm babbles with the
// head and eyes still; what the eyes report is the point they fixate, in the eye's frame
// (m: right, up, forward — what vergence on a target gives; a single eye's pixels do not
// place the hand in depth), on the hand a share of the time and on junk (other places
// the eyes lock onto) the rest, with no label. The transform EM (what a _XFMMod/ runs,
// tight kinematic approximator) learns x → y; then the trainer holds the ball at random
// places within the arm's reach, 20 showings, the eyes fixate it, and the transformer's
// controller (velocity_toward, the least-norm joint velocity through J's SVD) brings the
// hand there. Scored against the simulation's ground truth (the palm's centre to the
// ball). The baseline in the same run: the same approximator fitted to the tracking pairs
// only (labelled data).
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "common/experiment.hpp"
#include "pamet/eye_arm_recording.hpp"
#include "pamet/transform_controller.hpp"
#include "pamet/transform_em.hpp"

namespace cog::pamet {

/// Constants of a reach run.
struct ReachParams {
  EyeArmParams recording;          // the babble (eye_point = true)
  double junk_share = 0.5;         // share of the pairs on junk, in [0, 0.95]
  double junk_hold_s = 0.5;        // mean time the eyes hold one junk target (s), > 0
  std::size_t showings = 20;       // ball placements, ≥ 1
  double reach_s = 4;              // time allowed per showing (s), > 0
  double rest_s = 1;               // the arm rests at the middle of its ranges before each showing (s), ≥ 0
  double success_m = 0.05;         // hand within this of the ball: a success (m), > 0
  double control_hz = 50;          // the controller's rate (Hz), > 0
  double inner = 0.15;             // the ball's poses avoid this share of each joint's range at each end, [0, 0.5)
  TransformEmParams em;
  TransformControlParams control;
  std::vector<std::uint64_t> seeds;  // the seeds converged_seeds counts over (the first is the reach run's)
  std::vector<double> more_junk;     // further junk shares run the same way, reported under "at_junk" (full: 0.8)
};
/// Throws cog::InputError unless usable.
void validate(const ReachParams& p);
/// Full: 3000 pairs at 15 Hz, seeds 1–5, and again at 80 % junk; fast: 900 pairs at 15 Hz,
/// the one seed, 50 % junk only.
ReachParams reach_params(bool fast, std::uint64_t seed);
/// Runs it; a figure under out_dir/reach/, lines on `progress` (if given). The JSON.
nlohmann::json run_reach(const ReachParams& p, const std::string& out_dir, std::ostream* progress = nullptr);
/// The registered experiment (ctx: seed, fast, out_dir).
nlohmann::json reach_experiment(const ExperimentContext& ctx);

}  // namespace cog::pamet
