#include "pamet/trigger_model.hpp"

#include <cmath>
#include <limits>

#include "common/check.hpp"
#include "pamet/merge_models.hpp"

namespace cog::pamet {

void validate(const TriggerModel& m) {
  COG_REQUIRE(m.basis == TriggerBasis::kActionOnset || m.basis == TriggerBasis::kRewardCoincident,
              "trigger model: unknown basis");
  COG_REQUIRE(!m.axes.empty() && m.area.size() == m.axes.size(), "trigger model: axes and areas differ in size");
  const auto k = claimed_axes(m.axes);
  COG_REQUIRE(!k.empty(), "trigger model: no claimed axis");
  validate(m.stimulus_g, "trigger model stimulus Gaussian");
  validate(m.background_g, "trigger model background Gaussian");
  COG_REQUIRE(m.stimulus_g.mean.size() == k.size() && m.background_g.mean.size() == k.size(),
              "trigger model: Gaussians do not match the claimed axes");
  COG_REQUIRE(std::isfinite(m.p_t) && m.p_t > 0 && m.p_t < 1, "trigger model: P(T) must be in (0, 1)");
  COG_REQUIRE(std::isfinite(m.lag_s), "trigger model: non-finite lag");
  for (double a : m.area) COG_REQUIRE(std::isfinite(a) && a >= 0 && a <= 1 + 1e-12, "trigger model: area outside [0, 1]");
}

TriggerModellerParams default_trigger_params(TriggerBasis basis) {
  TriggerModellerParams p;
  p.basis = basis;
  if (basis == TriggerBasis::kRewardCoincident) {
    p.lag_min_s = -2.0;
    p.lag_max_s = 0.5;
  }
  return p;
}

void validate(const TriggerModellerParams& p) {
  validate(p.reward);
  COG_REQUIRE(p.basis == TriggerBasis::kActionOnset || p.basis == TriggerBasis::kRewardCoincident,
              "trigger modeller: unknown basis");
  COG_REQUIRE(std::isfinite(p.window_s) && p.window_s > 0, "trigger modeller: window_s must be > 0");
  COG_REQUIRE(std::isfinite(p.lag_min_s) && std::isfinite(p.lag_max_s) && p.lag_max_s >= p.lag_min_s,
              "trigger modeller: need lag_min_s <= lag_max_s");
  COG_REQUIRE(std::isfinite(p.assoc_offset_s) && std::isfinite(p.assoc_length_s) && p.assoc_length_s > 0,
              "trigger modeller: bad reward association window");
  COG_REQUIRE(std::isfinite(p.area_threshold) && p.area_threshold >= 0 && p.area_threshold < 1,
              "trigger modeller: area_threshold must be in [0, 1)");
  COG_REQUIRE(std::isfinite(p.min_separation) && p.min_separation >= 0, "trigger modeller: min_separation must be >= 0");
  COG_REQUIRE(std::isfinite(p.var_floor) && p.var_floor > 0, "trigger modeller: var_floor must be > 0");
  COG_REQUIRE(std::isfinite(p.merge_sigma) && p.merge_sigma > 0, "trigger modeller: merge_sigma must be > 0");
  COG_REQUIRE(std::isfinite(p.batch_s) && p.batch_s > 0, "trigger modeller: batch_s must be > 0");
}

std::vector<ActionInterval> action_intervals(const std::vector<bool>& active) {
  std::vector<ActionInterval> out;
  for (std::size_t i = 0; i < active.size(); ++i) {
    if (active[i] && (i == 0 || !active[i - 1])) out.push_back({i, i});
    if (active[i]) out.back().end = i + 1;
  }
  return out;
}

namespace {
void mark(std::vector<bool>& m, double from_sample, double len_samples) {
  const double n = static_cast<double>(m.size());
  const double a = std::max(0.0, std::ceil(from_sample - 1e-9));
  const double b = std::min(n, from_sample + len_samples);
  for (double i = a; i < b; i += 1.0) m[static_cast<std::size_t>(i)] = true;
}
}  // namespace

std::vector<bool> stimulus_mask(const TriggerModellerParams& p, std::size_t n, const std::vector<std::size_t>& events,
                                const std::vector<ActionInterval>& actions, const std::vector<int>& reward_action,
                                double t_avg_s, double lag_s) {
  const double dt = p.reward.dt, lag = lag_s / dt, len = p.window_s / dt;
  std::vector<bool> out(n, false);
  if (p.basis == TriggerBasis::kRewardCoincident) {
    for (std::size_t e = 0; e < events.size(); ++e)
      if (reward_action[e] >= 0) mark(out, static_cast<double>(events[e]) + lag, len);
    return out;
  }
  // A cue precedes its reward: each reward window ends at the (first) reward event it
  // belongs to, so the trainer's squeeze is never taken for the cue of the action it rewards.
  std::vector<bool> sa(n, false), sr(n, false);
  std::vector<double> reward_at(actions.size(), std::numeric_limits<double>::infinity());
  for (std::size_t e = 0; e < events.size(); ++e)
    if (reward_action[e] >= 0) {
      auto& r = reward_at[static_cast<std::size_t>(reward_action[e])];
      r = std::min(r, static_cast<double>(events[e]));
    }
  auto mark_before = [&](double from, double until) { mark(sr, from, std::min(len, until - from)); };
  for (std::size_t i = 0; i < actions.size(); ++i) {
    mark(sa, static_cast<double>(actions[i].onset) + lag, len);
    if (std::isfinite(reward_at[i])) mark_before(static_cast<double>(actions[i].onset) + lag, reward_at[i]);
  }
  for (std::size_t e = 0; e < events.size(); ++e)
    if (reward_action[e] < 0)
      mark_before(static_cast<double>(events[e]) - t_avg_s / dt + lag, static_cast<double>(events[e]));
  for (std::size_t i = 0; i < n; ++i) out[i] = sa[i] && sr[i];
  return out;
}

TriggerAnalysis analyse_trigger(const TriggerModellerParams& p, const std::vector<std::vector<double>>& s,
                                const std::vector<bool>& active, const std::vector<double>& r,
                                const std::string& stimulus, const std::string& actor) {
  validate(p);
  const std::size_t n = s.size();
  COG_REQUIRE(n > 0, "trigger batch: empty");
  COG_REQUIRE(active.size() == n && r.size() == n,
              "trigger batch: " << n << " states, " << active.size() << " activations, " << r.size() << " rewards");
  const std::size_t d = s.front().size();
  COG_REQUIRE(d > 0, "trigger batch: zero-dimensional stimulus");
  for (const auto& row : s) {
    COG_REQUIRE(row.size() == d, "trigger batch: ragged stimulus samples");
    require_finite(row, "trigger batch stimulus");
  }
  require_finite(r, "trigger batch reward");

  TriggerAnalysis a;
  a.events = reward_events(p.reward, r);
  a.actions = action_intervals(active);
  const double dt = p.reward.dt;
  a.reward_action.assign(a.events.size(), -1);
  double delay_sum = 0;
  std::vector<bool> rewarded(a.actions.size(), false);
  for (std::size_t e = 0; e < a.events.size(); ++e) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a.actions.size(); ++i) {
      const double since_end = (static_cast<double>(a.events[e]) - static_cast<double>(a.actions[i].end)) * dt;
      if (since_end > p.assoc_offset_s && since_end < p.assoc_offset_s + p.assoc_length_s && since_end < best) {
        best = since_end;
        a.reward_action[e] = static_cast<int>(i);
      }
    }
    if (a.reward_action[e] >= 0) {
      const auto i = static_cast<std::size_t>(a.reward_action[e]);
      delay_sum += (static_cast<double>(a.events[e]) - static_cast<double>(a.actions[i].onset)) * dt;
      rewarded[i] = true;
    }
  }
  std::size_t n_assoc = 0;
  for (int x : a.reward_action) n_assoc += x >= 0 ? 1 : 0;
  for (bool b : rewarded) a.rewarded_actions += b ? 1 : 0;
  if (n_assoc == 0) return a;  // nothing rewarded the action: discard the batch
  a.t_avg_s = delay_sum / static_cast<double>(n_assoc);

  // Low-pass s per axis.
  std::vector<std::vector<double>> cols(d);
  for (std::size_t k = 0; k < d; ++k) cols[k] = low_pass_same(column(s, k), p.smooth_half);
  auto rows_of = [&](const std::vector<bool>& mask, bool want, const std::vector<std::size_t>& axes) {
    std::vector<std::vector<double>> out;
    for (std::size_t i = 0; i < n; ++i) {
      if (mask[i] != want) continue;
      std::vector<double> row;
      for (std::size_t k : axes) row.push_back(cols[k][i]);
      out.push_back(std::move(row));
    }
    return out;
  };
  std::vector<std::size_t> all(d);
  for (std::size_t k = 0; k < d; ++k) all[k] = k;

  const double step = p.window_s / 2;
  double best_score = 0, best_lag = 0;
  AxisRelevance best_rel;
  std::vector<bool> best_mask;
  for (double lag = p.lag_min_s; lag <= p.lag_max_s + 1e-9; lag += step) {
    const auto mask = stimulus_mask(p, n, a.events, a.actions, a.reward_action, a.t_avg_s, lag);
    std::size_t nt = 0;
    for (bool b : mask) nt += b ? 1 : 0;
    double score = 0;
    AxisRelevance rel;
    if (nt >= p.min_t_samples && nt < n) {
      rel = axis_relevance(rows_of(mask, true, all), rows_of(mask, false, all), p.area_threshold);
      for (std::size_t k = 0; k < d; ++k)
        if (rel.relevant[k]) score += rel.area[k];
    }
    a.lag_scores.push_back(score);
    if (score > best_score) {
      best_score = score;
      best_lag = lag;
      best_rel = rel;
      best_mask = mask;
    }
  }
  if (best_score <= 0) return a;
  a.stimulus = best_mask;
  TriggerModel m;
  m.basis = p.basis;
  m.stimulus = stimulus;
  m.actor = actor;
  m.axes = best_rel.relevant;
  m.area = best_rel.area;
  // Axes whose stimulus mean lies within min_separation background σ of the background's
  // are left out: their area came from a few windows' noise, not from a stimulus.
  for (std::size_t ax : claimed_axes(m.axes)) {
    const auto t = fit_gaussian(rows_of(best_mask, true, {ax}), p.var_floor);
    const auto f = fit_gaussian(rows_of(best_mask, false, {ax}), p.var_floor);
    if (std::fabs(t.mean[0] - f.mean[0]) < p.min_separation * std::sqrt(f.var[0])) m.axes[ax] = false;
  }
  const auto k = claimed_axes(m.axes);
  if (k.empty()) return a;
  const auto t_rows = rows_of(best_mask, true, k), f_rows = rows_of(best_mask, false, k);
  m.stimulus_g = fit_gaussian(t_rows, p.var_floor);
  m.background_g = fit_gaussian(f_rows, p.var_floor);
  m.p_t = static_cast<double>(t_rows.size()) / static_cast<double>(n);
  m.lag_s = best_lag;
  a.model = std::move(m);
  return a;
}

bool record_trigger_sample(const TriggerModellerParams& p, TriggerBatch& b, const std::vector<double>& s, bool active,
                           double r) {
  validate(p);
  COG_REQUIRE(!s.empty(), "trigger batch: empty stimulus sample");
  require_finite(s, "trigger batch stimulus");
  COG_REQUIRE(std::isfinite(r), "trigger batch: non-finite reward");
  COG_REQUIRE(b.s.empty() || s.size() == b.s.front().size(), "trigger batch: stimulus dimension changed");
  b.s.push_back(s);
  b.active.push_back(active);
  b.r.push_back(r);
  return static_cast<double>(b.r.size()) * p.reward.dt >= p.batch_s;
}

double model_distance(const TriggerModel& a, const TriggerModel& b) {
  // Same claimed axes only: a trigger keeps its own background over its model's axes
  // (TriggerState), so a refinement must not change them.
  if (a.basis != b.basis || a.stimulus != b.stimulus || a.actor != b.actor || a.axes != b.axes)
    return std::numeric_limits<double>::infinity();
  return shared_axes_distance(a.axes, a.stimulus_g, b.axes, b.stimulus_g);
}

void merge_into(TriggerModel& a, const TriggerModel& b) {
  COG_REQUIRE(std::isfinite(model_distance(a, b)), "merge: trigger models are not comparable");
  merge_on_axes<2>(a.axes, a.area, {&a.stimulus_g, &a.background_g}, b.axes, b.area, {&b.stimulus_g, &b.background_g},
                   0.0);
  a.p_t = 0.5 * (a.p_t + b.p_t);
  a.merges += 1;
}

MergeDecision incorporate(const TriggerModellerParams& p, TriggerModellerState& st, const TriggerModel& m) {
  validate(p);
  validate(m);
  return merge_or_register(st.models, st.ids, st.next_id, m, p.merge_sigma,
                           [](const auto& a, const auto& b) { return model_distance(a, b); },
                           [](auto& into, const auto& from) { merge_into(into, from); });
}

void validate(const TriggerParams& p) {
  COG_REQUIRE(std::isfinite(p.lambda), "trigger: non-finite lambda");
  COG_REQUIRE(std::isfinite(p.half_life_s) && p.half_life_s > 0, "trigger: half_life_s must be > 0");
  COG_REQUIRE(std::isfinite(p.var_floor) && p.var_floor > 0, "trigger: var_floor must be > 0");
}

TriggerState init_trigger(const TriggerModel& m) {
  validate(m);
  return TriggerState{m.background_g};
}

namespace {
std::vector<double> claimed(const TriggerModel& m, const std::vector<double>& s) {
  COG_REQUIRE(s.size() == m.axes.size(), "trigger: stimulus has " << s.size() << " axes, model " << m.axes.size());
  require_finite(s, "trigger stimulus");
  std::vector<double> x;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (m.axes[k]) x.push_back(s[k]);
  return x;
}
}  // namespace

DiagGaussian effective_background(const TriggerModel& m, const DiagGaussian& bg, bool bounded) {
  COG_REQUIRE(bg.mean.size() == m.stimulus_g.mean.size() && bg.var.size() == bg.mean.size(),
              "trigger: background does not match the model");
  DiagGaussian out = bg;
  if (bounded)
    for (std::size_t k = 0; k < out.var.size(); ++k) out.var[k] = std::max(out.var[k], m.stimulus_g.var[k]);
  return out;
}

double trigger_log_ratio(const TriggerModel& m, const DiagGaussian& bg, const std::vector<double>& x) {
  return log_pdf(m.stimulus_g, x) + std::log(m.p_t) - log_pdf(bg, x) - std::log(1.0 - m.p_t);
}

TriggerEval evaluate_trigger(const TriggerParams& p, const TriggerModel& m, const DiagGaussian& bg,
                             const std::vector<double>& s) {
  validate(p);
  const auto x = claimed(m, s);
  COG_REQUIRE(bg.mean.size() == x.size(), "trigger: background does not match the model");
  TriggerEval e;
  e.log_ratio = trigger_log_ratio(m, effective_background(m, bg, p.bounded), x);
  e.p_t = 1.0 / (1.0 + std::exp(-e.log_ratio));
  e.fire = e.log_ratio > p.lambda;
  return e;
}

TriggerEval step_trigger(const TriggerParams& p, const TriggerModel& m, TriggerState& st, const std::vector<double>& s,
                         double dt) {
  COG_REQUIRE(std::isfinite(dt) && dt > 0, "trigger: dt must be > 0");
  const TriggerEval e = evaluate_trigger(p, m, st.background, s);
  const auto x = claimed(m, s);
  const double w = 1.0 - std::exp2(-dt / p.half_life_s);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double d = x[k] - st.background.mean[k];
    st.background.mean[k] += w * d;
    st.background.var[k] = std::max(p.var_floor, (1.0 - w) * (st.background.var[k] + w * d * d));
  }
  return e;
}

}  // namespace cog::pamet
