#include "pamet/mover_modeller.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

void validate(const MoverModel& m) {
  COG_REQUIRE(!m.m.empty(), "mover model: empty");
  COG_REQUIRE(m.m.size() == m.r2.size() && m.m.size() == m.axes.size(), "mover model: sizes differ");
  COG_REQUIRE(std::find(m.axes.begin(), m.axes.end(), true) != m.axes.end(), "mover model: no claimed axis");
  for (std::size_t k = 0; k < m.m.size(); ++k) {
    COG_REQUIRE(std::isfinite(m.m[k]), "mover model: non-finite m");
    COG_REQUIRE(std::isfinite(m.r2[k]) && m.r2[k] >= 0 && m.r2[k] <= 1 + 1e-12, "mover model: R² outside [0, 1]");
  }
}

void validate(const MoverModellerParams& p) {
  COG_REQUIRE(std::isfinite(p.dt) && p.dt > 0, "mover modeller: dt must be > 0");
  COG_REQUIRE(p.r2_threshold >= 0 && p.r2_threshold < 1, "mover modeller: r2_threshold must be in [0, 1)");
  COG_REQUIRE(p.r2_relative >= 0 && p.r2_relative <= 1, "mover modeller: r2_relative must be in [0, 1]");
  COG_REQUIRE(std::isfinite(p.batch_s) && p.batch_s > 0, "mover modeller: batch_s must be > 0");
  COG_REQUIRE(p.max_batches >= 1, "mover modeller: max_batches must be >= 1");
  COG_REQUIRE(p.saturation_margin >= 0 && p.saturation_margin < 0.5,
              "mover modeller: saturation_margin must be in [0, 0.5), got " << p.saturation_margin);
}

void episode_pairs(const MoverModellerParams& p, const MoverEpisode& e,
                   std::vector<std::vector<double>>& v_rows, std::vector<double>& a,
                   std::vector<std::vector<double>>* s_rows) {
  const std::size_t n = e.state.size();
  COG_REQUIRE(e.activation.size() == n, "mover episode: " << n << " states but " << e.activation.size() << " activations");
  if (n == 0) return;
  const std::size_t d = e.state.front().size();
  COG_REQUIRE(d > 0, "mover episode: zero-dimensional state");
  for (const auto& r : e.state) COG_REQUIRE(r.size() == d, "mover episode: ragged state rows");
  require_finite(e.activation, "mover episode activation");
  const std::size_t h = p.smooth_half;
  // Filtered index j ↔ input index j + h; velocity index j ↔ input index j + h + 1.
  std::vector<std::vector<double>> vel(d);
  for (std::size_t k = 0; k < d; ++k) vel[k] = difference(low_pass_valid(column(e.state, k), h), p.dt);
  const std::size_t nv = vel[0].size();
  if (nv <= 2 * p.drop_tail) return;
  for (std::size_t j = p.drop_tail; j < nv - p.drop_tail; ++j) {
    std::vector<double> row(d);
    for (std::size_t k = 0; k < d; ++k) row[k] = vel[k][j];
    v_rows.push_back(std::move(row));
    a.push_back(e.activation[j + h + 1]);
    if (s_rows) s_rows->push_back(e.state[j + h + 1]);
  }
}

namespace {

/// Per axis: true for the pairs whose state is within `margin` × the axis' observed range
/// of its minimum or maximum over the batch.
std::vector<std::vector<bool>> saturated_pairs(double margin, const std::vector<std::vector<double>>& s, std::size_t d) {
  std::vector<std::vector<bool>> out(d, std::vector<bool>(s.size(), false));
  if (!(margin > 0) || s.empty()) return out;
  for (std::size_t k = 0; k < d; ++k) {
    double lo = s.front()[k], hi = lo;
    for (const auto& r : s) lo = std::min(lo, r[k]), hi = std::max(hi, r[k]);
    const double band = margin * (hi - lo);
    for (std::size_t i = 0; i < s.size(); ++i) out[k][i] = s[i][k] <= lo + band || s[i][k] >= hi - band;
  }
  return out;
}

}  // namespace

MoverRegression regress_mover(const MoverModellerParams& p, const std::vector<MoverEpisode>& episodes) {
  validate(p);
  std::vector<std::vector<double>> v, s;
  std::vector<double> a;
  for (const auto& e : episodes) episode_pairs(p, e, v, a, &s);
  MoverRegression r;
  r.pairs = a.size();
  if (a.empty()) return r;
  const std::size_t d = v.front().size();
  for (const auto& row : v) COG_REQUIRE(row.size() == d, "mover episodes: state dimension differs between episodes");
  const auto saturated = saturated_pairs(p.saturation_margin, s, d);
  r.m.assign(d, 0.0);
  r.r2.assign(d, 0.0);
  for (std::size_t k = 0; k < d; ++k) {
    double sva = 0, svv = 0, saa = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (saturated[k][i]) continue;
      sva += v[i][k] * a[i];
      svv += v[i][k] * v[i][k];
      saa += a[i] * a[i];
    }
    r.m[k] = saa > 0 ? sva / saa : 0.0;
    r.r2[k] = (saa > 0 && svv > 0) ? std::min(1.0, sva * sva / (svv * saa)) : 0.0;
  }
  return r;
}

std::optional<MoverModel> analyse_mover(const MoverModellerParams& p, const std::vector<MoverEpisode>& episodes,
                                        const std::string& mover, const std::string& state) {
  const MoverRegression r = regress_mover(p, episodes);
  if (r.pairs < p.min_pairs || r.pairs == 0) return std::nullopt;
  const double r2max = *std::max_element(r.r2.begin(), r.r2.end());
  if (!(r2max > p.r2_threshold)) return std::nullopt;
  MoverModel m{mover, state, r.m, r.r2, std::vector<bool>(r.m.size(), false)};
  for (std::size_t k = 0; k < r.m.size(); ++k) {
    m.axes[k] = r.r2[k] > p.r2_threshold && r.r2[k] > p.r2_relative * r2max;
    if (!m.axes[k]) m.m[k] = 0.0;
  }
  return m;
}

bool record_mover_sample(const MoverModellerParams& p, MoverModellerState& st, std::optional<double> a,
                         const std::vector<double>& s) {
  COG_REQUIRE(!s.empty(), "mover modeller: empty state sample");
  require_finite(s, "mover modeller state");
  if (a) COG_REQUIRE(std::isfinite(*a), "mover modeller: non-finite activation");
  COG_REQUIRE(st.state_dim == 0 || s.size() == st.state_dim,
              "mover modeller: state dimension " << s.size() << " != " << st.state_dim);
  st.state_dim = s.size();
  if (a) {
    st.current_a.push_back(*a);
    st.current_s.push_back(s);
  } else if (!st.current_a.empty()) {
    st.collected_s += static_cast<double>(st.current_a.size()) * p.dt;
    st.episodes.push_back(MoverEpisode{std::move(st.current_s), std::move(st.current_a)});
    st.current_s.clear();
    st.current_a.clear();
  }
  return st.collected_s >= p.batch_s;
}

MoverBatchResult analyse_mover_batch(const MoverModellerParams& p, MoverModellerState& st, const std::string& mover,
                                     const std::string& state) {
  MoverBatchResult r;
  r.model = analyse_mover(p, st.episodes, mover, state);  // throws before anything changes
  st.episodes.clear();
  st.collected_s = 0;
  if (!r.model) ++st.batches_tried;
  r.give_up = !r.model && st.batches_tried >= p.max_batches;
  return r;
}

}  // namespace cog::pamet
