#include "pamet/transform_cv.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

void validate(const JunkParams& p) {
  COG_REQUIRE(!p.lo.empty() && p.lo.size() == p.hi.size(), "junk: box bounds must have one lo and hi per axis");
  for (std::size_t j = 0; j < p.lo.size(); ++j)
    COG_REQUIRE(std::isfinite(p.lo[j]) && std::isfinite(p.hi[j]) && p.lo[j] < p.hi[j], "junk: box needs lo < hi");
  COG_REQUIRE(std::isfinite(p.fixation_s) && p.fixation_s > 0, "junk: fixation_s must be > 0");
  COG_REQUIRE(std::isfinite(p.jitter) && p.jitter >= 0, "junk: jitter must be >= 0");
}

std::vector<bool> replace_with_junk(SampleSet& s, const std::vector<double>& t, double share, const JunkParams& p,
                                    Rng& rng) {
  validate(p);
  validate(s, "junk samples");
  COG_REQUIRE(std::isfinite(share) && share >= 0 && share <= 1, "junk: share must be in [0, 1]");
  COG_REQUIRE(s.dy == p.lo.size(), "junk: box has " << p.lo.size() << " axes, samples " << s.dy);
  COG_REQUIRE(t.size() == s.size(), "junk: one time per sample");
  for (std::size_t i = 0; i < t.size(); ++i)
    COG_REQUIRE(std::isfinite(t[i]) && (i == 0 || t[i] >= t[i - 1]), "junk: times must be finite and non-decreasing");
  // Which samples: a random subset of exactly round(share·N) (a partial Fisher-Yates).
  const std::size_t n = s.size(), k = static_cast<std::size_t>(std::llround(share * static_cast<double>(n)));
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  for (std::size_t i = 0; i < k; ++i) std::swap(order[i], order[i + rng.below(n - i)]);
  std::vector<bool> tracking(n, true);
  for (std::size_t i = 0; i < k; ++i) tracking[order[i]] = false;
  // What they show: the target the distracted tracker holds at that time.
  std::vector<double> target(s.dy);
  double until = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    if (t[i] >= until) {
      for (std::size_t j = 0; j < s.dy; ++j) target[j] = rng.uniform(p.lo[j], p.hi[j]);
      until = t[i] + rng.exponential(1.0 / p.fixation_s);
    }
    if (tracking[i]) continue;
    for (std::size_t j = 0; j < s.dy; ++j) s.y[i * s.dy + j] = target[j] + p.jitter * rng.normal();
  }
  return tracking;
}

void clip_to_box(std::vector<double>& pred, const std::vector<double>& lo, const std::vector<double>& hi) {
  COG_REQUIRE(!lo.empty() && lo.size() == hi.size() && pred.size() % lo.size() == 0,
              "clip: box and predictions do not match");
  for (std::size_t i = 0; i < pred.size(); ++i) {
    const std::size_t j = i % lo.size();
    COG_REQUIRE(lo[j] <= hi[j], "clip: box needs lo <= hi");
    pred[i] = std::clamp(pred[i], lo[j], hi[j]);
  }
}

FitQuality fit_quality(const std::vector<double>& pred, const SampleSet& test) {
  validate(test, "fit quality test set");
  COG_REQUIRE(pred.size() == test.y.size(), "fit quality: " << pred.size() << " predictions for " << test.y.size() << " values");
  require_finite(pred, "fit quality predictions");
  FitQuality q;
  double se = 0;
  for (std::size_t i = 0; i < pred.size(); ++i) se += (pred[i] - test.y[i]) * (pred[i] - test.y[i]);
  q.rms = std::sqrt(se / static_cast<double>(pred.size()));
  if (test.size() >= 2) {
    for (std::size_t j = 0; j < test.dy; ++j) {
      std::vector<double> a, b;
      for (std::size_t i = 0; i < test.size(); ++i) {
        a.push_back(pred[i * test.dy + j]);
        b.push_back(test.y[i * test.dy + j]);
      }
      q.corr += correlation(a, b) / static_cast<double>(test.dy);
    }
  }
  return q;
}

MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd r;
  r.mean = mean(v);
  if (v.size() > 1) r.sd = std::sqrt(variance(v) * static_cast<double>(v.size()) / static_cast<double>(v.size() - 1));
  return r;
}

Fold make_fold(const SampleSet& all, const std::vector<std::size_t>& start, std::size_t k) {
  validate(all, "folds");
  COG_REQUIRE(start.size() >= 3 && start.front() == 0 && start.back() == all.size(),
              "folds: start must run from 0 to N over >= 2 recordings");
  for (std::size_t r = 1; r < start.size(); ++r) COG_REQUIRE(start[r] > start[r - 1], "folds: empty or unordered recording");
  COG_REQUIRE(k + 1 < start.size(), "folds: no recording " << k);
  Fold f;
  std::vector<std::size_t> test;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i >= start[k] && i < start[k + 1]) test.push_back(i);
    else f.train_index.push_back(i);
  }
  f.train = subset(all, f.train_index);
  f.test = subset(all, test);
  return f;
}

}  // namespace cog::pamet
