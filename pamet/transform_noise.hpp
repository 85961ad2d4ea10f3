#pragma once
// `cog experiment transform-noise` (thesis §7.4, Figs. 7-21 and 7-22): how well each
// transform approximator learns the eye-hand-arm transform when a share (0–90 %) of the
// training samples are the tracker's junk. Data from the simulated Cog
// (eye_arm_recording.hpp): x the four shoulder/elbow angles, y the hand in the fixed eye's
// 128×128 image, as in the thesis' contrived scenario (head and eyes fixed, raw retinotopic
// coordinates). Ten recordings, 10-fold cross-validation, tested on the clean held-out
// recording. Each approximator is trained two ways: the unsupervised transform EM
// (transform_em.hpp, what the modeller does) and plain regression on every sample (the
// thesis' figures).
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/experiment.hpp"
#include "pamet/eye_arm_recording.hpp"
#include "pamet/kinematic_approximator.hpp"
#include "pamet/loose_approximator.hpp"
#include "pamet/transform_cv.hpp"
#include "pamet/transform_em.hpp"

namespace cog::pamet {

/// Constants of a transform-noise run.
struct TransformNoiseParams {
  EyeArmParams recording;
  std::vector<double> junk_shares;       // must hold 0 and 0.8
  std::size_t folds_evaluated = 0;       // test on the first this many recordings (0: all, full 10-fold)
  JunkParams junk;                       // the image box and the junk targets' hold
  TransformEmParams em;                  // the learner's EM (its defaults)
  std::vector<double> memory_sigmas;     // kernel widths (rad) tried once, by leave-one-out on clean data
  LooseParams loose;
  KinematicParams kinematic;             // axes filled from the recording's body plan
};
/// The full run (10 recordings × 2000 pairs at 15 Hz, junk 0–90 % in steps of 10, all ten
/// folds) or the fast one for the test suite (10 × 150 pairs at 10 Hz, junk 0 and 80 %,
/// the first four folds), for a seed.
TransformNoiseParams transform_noise_params(bool fast, std::uint64_t seed);
/// Runs it; figures under out_dir/transform-noise/, a line per junk share on `progress` (if
/// given). Returns the JSON of the experiment.
nlohmann::json run_transform_noise(const TransformNoiseParams& p, const std::string& out_dir,
                                   std::ostream* progress = nullptr);
/// The registered experiment (ctx: seed, fast, out_dir).
nlohmann::json transform_noise_experiment(const ExperimentContext& ctx);
/// Adds `transform-noise` and `reach` (reach.hpp) to the registry.
void register_transform_experiments(ExperimentRegistry& reg);

}  // namespace cog::pamet
