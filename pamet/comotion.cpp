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
// Ranks (1-based, ties their mean) of v.
std::vector<double> ranks(const std::vector<double>& v) {
  const std::size_t n = v.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t k = i;
    while (k + 1 < n && v[order[k + 1]] == v[order[i]]) ++k;
    for (std::size_t m = i; m <= k; ++m) r[order[m]] = 0.5 * static_cast<double>(i + k) + 1;
    i = k + 1;
  }
  return r;
}
}  // namespace

double comotion(const SpeedTrace& a, const SpeedTrace& b) {
  const std::size_t n = std::min(a.speeds.size(), b.speeds.size());
  std::vector<double> sa, sb;  // the common newest instants where both moved
  for (std::size_t i = 0; i < n; ++i) {
    const double x = a.speeds[a.speeds.size() - n + i], y = b.speeds[b.speeds.size() - n + i];
    if (x > 0 && y > 0) {
      sa.push_back(x);
      sb.push_back(y);
    }
  }
  const std::size_t m = sa.size();
  if (m < 2) return 0;
  const auto ra = ranks(sa), rb = ranks(sb);
  const double mean = 0.5 * static_cast<double>(m + 1);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < m; ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

std::size_t moved_together(const SpeedTrace& a, const SpeedTrace& b) {
  const std::size_t n = std::min(a.speeds.size(), b.speeds.size());
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i)
    m += a.speeds[a.speeds.size() - n + i] > 0 && b.speeds[b.speeds.size() - n + i] > 0;
  return m;
}

bool related(const ComotionParams& p, const SpeedTrace& a, const SpeedTrace& b) {
  if (std::min(a.speeds.size(), b.speeds.size()) < p.min_samples) return false;
  return moved_together(a, b) >= p.min_samples / 4 && comotion(a, b) >= p.threshold;
}

}  // namespace cog::pamet
