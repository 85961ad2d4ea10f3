#include "pamet/action_model.hpp"

#include <cmath>
#include <limits>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "pamet/merge_models.hpp"

namespace cog::pamet {

std::vector<std::size_t> claimed_axes(const std::vector<bool>& axes) {
  std::vector<std::size_t> k;
  for (std::size_t i = 0; i < axes.size(); ++i)
    if (axes[i]) k.push_back(i);
  return k;
}

void validate(const ActionModel& m) {
  COG_REQUIRE(m.kind == ActionKind::kPositionConstant || m.kind == ActionKind::kPositionParameter,
              "action model: unknown kind");
  COG_REQUIRE(!m.axes.empty() && m.area.size() == m.axes.size(), "action model: axes and areas differ in size");
  const auto k = claimed_axes(m.axes);
  COG_REQUIRE(!k.empty(), "action model: no claimed axis");
  validate(m.rewarded, "action model rewarded Gaussian");
  validate(m.unrewarded, "action model unrewarded Gaussian");
  COG_REQUIRE(m.rewarded.mean.size() == k.size() && m.unrewarded.mean.size() == k.size(),
              "action model: Gaussians do not match the claimed axes");
  for (double a : m.area) COG_REQUIRE(std::isfinite(a) && a >= 0 && a <= 1 + 1e-12, "action model: area outside [0, 1]");
}

void validate(const ActionModellerParams& p) {
  validate(p.reward);
  COG_REQUIRE(std::isfinite(p.window_s) && p.window_s > 0, "action modeller: window_s must be > 0");
  COG_REQUIRE(std::isfinite(p.area_threshold) && p.area_threshold >= 0 && p.area_threshold < 1,
              "action modeller: area_threshold must be in [0, 1)");
  COG_REQUIRE(std::isfinite(p.var_floor) && p.var_floor > 0, "action modeller: var_floor must be > 0");
  COG_REQUIRE(std::isfinite(p.merge_sigma) && p.merge_sigma > 0, "action modeller: merge_sigma must be > 0");
  COG_REQUIRE(std::isfinite(p.chance_z) && p.chance_z >= 0, "action modeller: chance_z must be >= 0");
  COG_REQUIRE(std::isfinite(p.max_batch_s) && p.max_batch_s >= p.batch_s,
              "action modeller: max_batch_s must be >= batch_s");
  COG_REQUIRE(std::isfinite(p.chance_sd_floor) && p.chance_sd_floor >= 0, "action modeller: chance_sd_floor must be >= 0");
  COG_REQUIRE(std::isfinite(p.refine_z) && p.refine_z >= 0, "action modeller: refine_z must be >= 0");
}

namespace {

void check_rows(const std::vector<std::vector<double>>& s, std::size_t n, const char* what) {
  COG_REQUIRE(s.size() == n, what << ": " << s.size() << " samples but " << n << " rewards");
  COG_REQUIRE(!s.empty(), what << ": empty batch");
  const std::size_t d = s.front().size();
  COG_REQUIRE(d > 0, what << ": zero-dimensional samples");
  for (const auto& r : s) {
    COG_REQUIRE(r.size() == d, what << ": ragged samples");
    require_finite(r, what);
  }
}

std::vector<std::vector<double>> select(const std::vector<std::vector<double>>& s, const std::vector<bool>& take,
                                        bool want, const std::vector<std::size_t>& axes) {
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (take[i] != want) continue;
    std::vector<double> row;
    for (std::size_t k : axes) row.push_back(s[i][k]);
    out.push_back(std::move(row));
  }
  return out;
}

// Marks the analysis by_chance unless the claimed axes' mean area beats chance by chance_z σ.
void apply_chance_test(const ActionModellerParams& p, const std::vector<std::vector<double>>& s, std::size_t w,
                       ActionAnalysis& a) {
  const auto claimed = claimed_axes(a.relevance.relevant);
  const auto mean_of = [&claimed](const std::vector<double>& area) {
    double m = 0;
    for (std::size_t k : claimed) m += area[k];
    return m / static_cast<double>(claimed.size());
  };
  a.claimed_area = mean_of(a.relevance.area);
  const auto draws = chance_areas(s, a.rewarded, a.events.size(), w, p.chance_draws, p.min_t_samples);
  if (draws.size() < 2) return;  // no room for chance windows: the area test alone
  std::vector<double> x;
  for (const auto& row : draws) x.push_back(mean_of(row));
  double m = 0, v = 0;
  for (double xi : x) m += xi;
  m /= static_cast<double>(x.size());
  for (double xi : x) v += (xi - m) * (xi - m);
  a.chance_mean = m;
  a.chance_sd = std::sqrt(v / static_cast<double>(x.size() - 1));
  const double sd = std::max(a.chance_sd, p.chance_sd_floor);
  a.by_chance = a.claimed_area <= m + p.chance_z * sd;
  a.below_refine = a.claimed_area <= m + p.refine_z * sd;
}

ActionAnalysis analyse(const ActionModellerParams& p, const std::vector<std::vector<double>>& s,
                       const std::vector<double>& r, ActionKind kind, const std::string& state,
                       const std::string& goal_state) {
  ActionAnalysis a;
  a.events = reward_events(p.reward, r);
  const std::size_t n = s.size();
  a.rewarded.assign(n, false);
  const auto w = static_cast<std::size_t>(std::lround(p.window_s / p.reward.dt));
  std::size_t nt = 0;
  for (std::size_t e : a.events) {
    const std::size_t lo = e >= w ? e - w : 0;
    for (std::size_t i = lo; i < e && i < n; ++i) a.rewarded[i] = true;
  }
  for (bool b : a.rewarded) nt += b ? 1 : 0;
  if (nt < p.min_t_samples || nt == n) return a;
  const std::size_t d = s.front().size();
  std::vector<std::size_t> all(d);
  for (std::size_t k = 0; k < d; ++k) all[k] = k;
  const auto t_rows = select(s, a.rewarded, true, all);
  const auto f_rows = select(s, a.rewarded, false, all);
  a.relevance = axis_relevance(t_rows, f_rows, p.area_threshold);
  if (a.relevance.any() && p.chance_draws > 0) apply_chance_test(p, s, w, a);
  if (!a.relevance.any()) return a;
  ActionModel m;
  m.kind = kind;
  m.state = state;
  m.goal_state = goal_state;
  m.axes = a.relevance.relevant;
  m.area = a.relevance.area;
  const auto k = claimed_axes(m.axes);
  m.rewarded = fit_gaussian(select(s, a.rewarded, true, k), p.var_floor);
  m.unrewarded = fit_gaussian(select(s, a.rewarded, false, k), p.var_floor);
  a.model = std::move(m);
  return a;
}

}  // namespace

ActionAnalysis analyse_position_constant(const ActionModellerParams& p, const std::vector<std::vector<double>>& s,
                                         const std::vector<double>& r, const std::string& state) {
  validate(p);
  check_rows(s, r.size(), "position-constant batch");
  require_finite(r, "position-constant reward");
  return analyse(p, s, r, ActionKind::kPositionConstant, state, "");
}

ActionAnalysis analyse_position_parameter(const ActionModellerParams& p, const std::vector<std::vector<double>>& sc,
                                          const std::vector<std::vector<double>>& sg, const std::vector<double>& r,
                                          const std::string& state, const std::string& goal_state) {
  validate(p);
  check_rows(sc, r.size(), "position-parameter batch (s_c)");
  check_rows(sg, r.size(), "position-parameter batch (s_g)");
  COG_REQUIRE(sc.front().size() == sg.front().size(), "position-parameter batch: s_c and s_g dimensions differ");
  require_finite(r, "position-parameter reward");
  std::vector<std::vector<double>> e(sc.size());
  for (std::size_t i = 0; i < sc.size(); ++i) {
    e[i].resize(sc[i].size());
    for (std::size_t k = 0; k < sc[i].size(); ++k) e[i][k] = sc[i][k] - sg[i][k];
  }
  return analyse(p, e, r, ActionKind::kPositionParameter, state, goal_state);
}

std::vector<std::vector<double>> chance_areas(const std::vector<std::vector<double>>& s,
                                              const std::vector<bool>& rewarded, std::size_t n_events,
                                              std::size_t w, std::size_t draws, std::size_t min_t) {
  COG_REQUIRE(s.size() == rewarded.size(), "chance_areas: " << s.size() << " samples but " << rewarded.size() << " flags");
  std::vector<std::vector<double>> out;
  const std::size_t n = s.size();
  if (n == 0 || w == 0 || n_events == 0 || n <= w) return out;
  const std::size_t dim = s.front().size();
  Rng rng(0x5eed0000ULL + n * 131 + n_events);
  for (std::size_t k = 0; k < draws; ++k) {
    std::vector<char> in(n, 0);
    for (std::size_t e = 0; e < n_events; ++e) {
      const std::size_t end = w + rng.below(n - w + 1);  // window [end - w, end)
      for (std::size_t i = end - w; i < end; ++i) in[i] = 1;
    }
    std::vector<std::vector<double>> t(dim), f(dim);
    for (std::size_t i = 0; i < n; ++i) {
      if (rewarded[i]) continue;
      for (std::size_t j = 0; j < dim; ++j) (in[i] ? t : f)[j].push_back(s[i][j]);
    }
    if (t[0].size() < min_t || f[0].empty()) continue;
    std::vector<double> row(dim);
    for (std::size_t j = 0; j < dim; ++j) row[j] = cdf_area(t[j], f[j]);
    out.push_back(std::move(row));
  }
  return out;
}

double model_distance(const ActionModel& a, const ActionModel& b) {
  if (a.kind != b.kind || a.state != b.state || a.goal_state != b.goal_state)
    return std::numeric_limits<double>::infinity();
  return shared_axes_distance(a.axes, a.rewarded, b.axes, b.rewarded);
}

void merge_into(ActionModel& a, const ActionModel& b, double area_threshold) {
  COG_REQUIRE(std::isfinite(model_distance(a, b)), "merge: models are not comparable");
  merge_on_axes<2>(a.axes, a.area, {&a.rewarded, &a.unrewarded}, b.axes, b.area, {&b.rewarded, &b.unrewarded},
                   area_threshold);
  a.merges += 1;
}

bool would_merge(const ActionModellerParams& p, const ActionModellerState& st, const ActionModel& m) {
  for (const auto& e : st.models)
    if (model_distance(e, m) < p.merge_sigma) return true;
  return false;
}

MergeDecision incorporate(const ActionModellerParams& p, ActionModellerState& st, const ActionModel& m) {
  validate(p);
  validate(m);
  return merge_or_register(st.models, st.ids, st.next_id, m, p.merge_sigma,
                           [](const auto& a, const auto& b) { return model_distance(a, b); },
                           [&p](auto& into, const auto& from) { merge_into(into, from, p.area_threshold); });
}

bool record_action_sample(const ActionModellerParams& p, ActionBatch& b, const std::vector<double>& s,
                          const std::vector<double>& g, double r) {
  validate(p);
  COG_REQUIRE(!s.empty(), "action batch: empty state sample");
  require_finite(s, "action batch state");
  require_finite(g, "action batch goal");
  COG_REQUIRE(std::isfinite(r), "action batch: non-finite reward");
  COG_REQUIRE(g.empty() || g.size() == s.size(), "action batch: goal and state dimensions differ");
  if (!b.s.empty()) {
    COG_REQUIRE(s.size() == b.s.front().size(), "action batch: state dimension changed");
    COG_REQUIRE(g.empty() == b.g.empty(), "action batch: goal present in some samples only");
  }
  b.s.push_back(s);
  if (!g.empty()) b.g.push_back(g);
  b.r.push_back(r);
  const double span = static_cast<double>(b.r.size()) * p.reward.dt;
  if (span < p.batch_s) return false;
  if (p.min_events == 0 || span >= p.max_batch_s) return true;
  const auto per_s = static_cast<std::size_t>(std::max(1.0, std::round(1.0 / p.reward.dt)));
  return b.r.size() % per_s == 0 && reward_events(p.reward, b.r).size() >= p.min_events;
}

std::vector<double> goal_offset(const ActionModel& m) {
  validate(m);
  std::vector<double> g(m.axes.size(), 0.0);
  const auto k = claimed_axes(m.axes);
  for (std::size_t j = 0; j < k.size(); ++j) g[k[j]] = m.rewarded.mean[j];
  return g;
}

}  // namespace cog::pamet
