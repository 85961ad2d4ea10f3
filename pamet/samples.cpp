#include "pamet/samples.hpp"

#include <cmath>

#include "common/check.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

void add_sample(SampleSet& s, const std::vector<double>& x, const std::vector<double>& y) {
  COG_REQUIRE(!x.empty() && !y.empty(), "samples: empty x or y");
  require_finite(x, "sample x");
  require_finite(y, "sample y");
  if (s.dx != 0)
    COG_REQUIRE(x.size() == s.dx && y.size() == s.dy, "samples: a " << x.size() << "→" << y.size()
                                                                    << " pair among " << s.dx << "→" << s.dy
                                                                    << " samples");
  s.dx = x.size();
  s.dy = y.size();
  s.x.insert(s.x.end(), x.begin(), x.end());
  s.y.insert(s.y.end(), y.begin(), y.end());
}

void validate(const SampleSet& s, const char* what) {
  COG_REQUIRE(s.dx > 0 && s.dy > 0 && !s.x.empty(), what << ": no samples");
  COG_REQUIRE(s.x.size() % s.dx == 0 && s.y.size() == s.size() * s.dy,
              what << ": sample arrays do not hold whole " << s.dx << "→" << s.dy << " pairs");
  require_finite(s.x, what);
  require_finite(s.y, what);
}

void validate_weights(const SampleSet& s, const std::vector<double>& w, const char* what) {
  COG_REQUIRE(w.size() == s.size(), what << ": " << w.size() << " weights for " << s.size() << " samples");
  double sum = 0;
  for (double v : w) {
    COG_REQUIRE(std::isfinite(v) && v >= 0, what << ": weights must be finite and >= 0");
    sum += v;
  }
  COG_REQUIRE(sum > 0, what << ": weights sum to 0");
}

std::vector<double> y_column(const SampleSet& s, std::size_t j) {
  COG_REQUIRE(j < s.dy, "samples: no output axis " << j);
  std::vector<double> c(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) c[i] = s.y_row(i)[j];
  return c;
}

SampleSet subset(const SampleSet& s, const std::vector<std::size_t>& indices) {
  SampleSet out;
  out.dx = s.dx;
  out.dy = s.dy;
  out.x.reserve(indices.size() * s.dx);
  out.y.reserve(indices.size() * s.dy);
  for (std::size_t i : indices) {
    COG_REQUIRE(i < s.size(), "samples: index " << i << " out of " << s.size());
    out.x.insert(out.x.end(), s.x_row(i), s.x_row(i) + s.dx);
    out.y.insert(out.y.end(), s.y_row(i), s.y_row(i) + s.dy);
  }
  return out;
}

}  // namespace cog::pamet
