#include "pamet/comotion.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"

namespace cog::pamet {

void validate(const ComotionParams& p) {
  COG_REQUIRE(p.window >= 10, "comotion: window must be >= 10, got " << p.window);
  COG_REQUIRE(p.min_samples >= 10 && p.min_samples <= p.window,
              "comotion: min_samples must be in [10, window], got " << p.min_samples);
  COG_REQUIRE(p.threshold > 0 && p.threshold <= 1, "comotion: threshold must be in (0, 1], got " << p.threshold);
}

void add_value(const ComotionParams& p, SpeedTrace& s, const std::vector<double>& v) {
  COG_REQUIRE(!v.empty(), "comotion: an empty value");
  for (double x : v) COG_REQUIRE(std::isfinite(x), "comotion: a non-finite value");
  COG_REQUIRE(s.last.empty() || s.last.size() == v.size(),
              "comotion: a value of " << v.size() << " axes after " << s.last.size());
  if (!s.last.empty()) {
    double d2 = 0;
    for (std::size_t i = 0; i < v.size(); ++i) d2 += (v[i] - s.last[i]) * (v[i] - s.last[i]);
    s.speeds.push_back(std::sqrt(d2));
    while (s.speeds.size() > p.window) s.speeds.pop_front();
  }
  s.last = v;
}

namespace {
// Moving indicators of the newest n speeds: above their median.
std::vector<bool> moving(const std::deque<double>& s, std::size_t n) {
  std::vector<double> v(s.end() - static_cast<std::ptrdiff_t>(n), s.end());
  auto sorted = v;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n / 2), sorted.end());
  const double median = sorted[n / 2];
  std::vector<bool> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = v[i] > median;
  return out;
}
}  // namespace

double comotion(const SpeedTrace& a, const SpeedTrace& b) {
  const std::size_t n = std::min(a.speeds.size(), b.speeds.size());
  if (n < 2) return 0;
  const auto ma = moving(a.speeds, n), mb = moving(b.speeds, n);
  double n11 = 0, n10 = 0, n01 = 0, n00 = 0;
  for (std::size_t i = 0; i < n; ++i) (ma[i] ? (mb[i] ? n11 : n10) : (mb[i] ? n01 : n00)) += 1;
  const double den = (n11 + n10) * (n01 + n00) * (n11 + n01) * (n10 + n00);
  return den > 0 ? (n11 * n00 - n10 * n01) / std::sqrt(den) : 0.0;
}

bool related(const ComotionParams& p, const SpeedTrace& a, const SpeedTrace& b) {
  return std::min(a.speeds.size(), b.speeds.size()) >= p.min_samples && comotion(a, b) >= p.threshold;
}

}  // namespace cog::pamet
