#pragma once
// What thesis §7.4 measured of a transform model (Figs. 7-21, 7-22): a share of the
// training samples replaced by the tracker's junk, k-fold cross-validation over separate
// recordings, and on the clean held-out recording the RMS error and the correlation of
// the estimates with the measured y.
#include <cstddef>
#include <vector>

#include "common/rng.hpp"
#include "pamet/samples.hpp"

namespace cog::pamet {

/// The tracker's junk: "spurious synthetic data, tailored to act like the acquisition of
/// random visual targets" — a tracker that holds a random place of the image for a while
/// (exponential, mean fixation_s), then jumps to another.
struct JunkParams {
  std::vector<double> lo{0, 0}, hi{128, 128};  // the image box junk targets fall in (units of y)
  double fixation_s = 0.5;                      // mean hold of one junk target (s), > 0
  double jitter = 0.5;                          // s.d. about the held target (units of y), ≥ 0
};
/// Throws cog::InputError unless usable.
void validate(const JunkParams& p);

/// Replaces the y of exactly round(share·N) samples, chosen at random, by junk (the
/// junk targets run on through the times t, one per sample, non-decreasing, s); returns for
/// each sample whether it is still tracking. share in [0, 1].
std::vector<bool> replace_with_junk(SampleSet& s, const std::vector<double>& t, double share, const JunkParams& p,
                                    Rng& rng);

/// Prediction quality on a test set.
struct FitQuality {
  double rms = 0;   // √(mean over samples and axes of (ŷ − y)²) (units of y)
  double corr = 0;  // mean over axes of Pearson r(ŷ, y)
};
/// Clips predictions (N·dy, row-major) into the box lo..hi per axis: an estimate off the
/// image is scored at its nearest edge (a chain passing near the camera can put it at 10⁷ px).
void clip_to_box(std::vector<double>& pred, const std::vector<double>& lo, const std::vector<double>& hi);
/// Quality of predictions `pred` (N·dy, row-major) against the test set's y.
FitQuality fit_quality(const std::vector<double>& pred, const SampleSet& test);

/// Mean and sample standard deviation (n − 1; 0 for one value) of a series.
struct MeanSd {
  double mean = 0, sd = 0;
};
MeanSd mean_sd(const std::vector<double>& v);

/// The samples of fold k (its recording [start[k], start[k+1])) and of all the others.
struct Fold {
  SampleSet train, test;
  std::vector<std::size_t> train_index;  // index in the whole set of each training sample
};
Fold make_fold(const SampleSet& all, const std::vector<std::size_t>& start, std::size_t k);

}  // namespace cog::pamet
