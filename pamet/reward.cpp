#include "pamet/reward.hpp"

#include <cmath>

#include "common/check.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

void validate(const RewardParams& p) {
  COG_REQUIRE(std::isfinite(p.dt) && p.dt > 0, "reward conditioning: dt must be > 0");
  COG_REQUIRE(std::isfinite(p.rise_threshold) && p.rise_threshold > 0, "reward conditioning: rise_threshold must be > 0");
  COG_REQUIRE(std::isfinite(p.refractory_s) && p.refractory_s >= 0, "reward conditioning: refractory_s must be >= 0");
}

std::vector<double> detrend_linear(const std::vector<double>& x) {
  require_finite(x, "detrend");
  const std::size_t n = x.size();
  if (n < 2) return x;
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    st += t; sx += x[i]; stt += t * t; stx += t * x[i];
  }
  const double nn = static_cast<double>(n);
  const double slope = (nn * stx - st * sx) / (nn * stt - st * st);
  const double icpt = (sx - slope * st) / nn;
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = x[i] - (icpt + slope * static_cast<double>(i));
  return y;
}

std::vector<std::size_t> reward_events(const RewardParams& p, const std::vector<double>& r) {
  validate(p);
  require_finite(r, "reward signal");
  std::vector<std::size_t> ev;
  if (r.size() < 2) return ev;
  const std::vector<double> x = low_pass_same(p.detrend ? detrend_linear(r) : r, p.smooth_half);
  const std::vector<double> d = difference(x, p.dt);  // d[i] is the slope from i to i+1
  bool high = false;
  double last_t = -1e300;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const bool now = d[i] > p.rise_threshold;
    const double t = static_cast<double>(i) * p.dt;
    if (now && !high && t - last_t >= p.refractory_s) {
      ev.push_back(i);
      last_t = t;
    }
    high = now;
  }
  return ev;
}

}  // namespace cog::pamet
