#include "scenarios/measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "common/check.hpp"
#include "pamet/mover.hpp"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {

bool until_met(const std::string& u, const ModelRegistry& reg, const ModelRegistry& before) {
  if (u.empty()) return false;
  if (u == "mover_modellers_done") {
    if (reg.mover_diag.empty()) return false;
    for (const auto& [n, d] : reg.mover_diag)
      if (!d.found && !d.gave_up) return false;
    return true;
  }
  const auto ge = u.find(">=");
  const auto what = u.substr(0, ge);
  const long n = std::strtol(u.c_str() + ge + 2, nullptr, 10);
  auto added = [](const auto& now, const auto& then) {
    std::size_t k = 0;
    for (const auto& [name, x] : now) k += then.count(name) ? 0 : 1;
    return k;
  };
  std::size_t have = 0;
  if (what == "controllers") have = added(reg.controllers, before.controllers);
  else if (what == "actors") have = added(reg.actors, before.actors);
  else if (what == "triggers") have = added(reg.triggers, before.triggers);
  else if (what == "mover_models") have = added(reg.movers, before.movers);
  else if (what == "transformers") have = added(reg.transformers, before.transformers);
  else COG_REQUIRE(false, "unknown until '" << u << "'");
  return static_cast<long>(have) >= n;
}

namespace {

// Times the group enters posture p in [t0, t1) (with acting_only: while an actor is active).
std::vector<double> entries(const ScenarioTrainer& tr, const scenario::Posture& p, double t0, double t1,
                            bool acting_only = false) {
  std::vector<double> out;
  bool prev = true;  // an entry needs a not-near sample first
  for (const auto& s : tr.samples) {
    if (s.t < t0 || s.t >= t1) continue;
    const bool n = near_posture(p, p.group() == "hand" ? s.hand : s.arm);
    if (n && !prev && (!acting_only || s.acting)) out.push_back(s.t);
    prev = n;
  }
  return out;
}

// Reach: the showings of the object in the phase held at a Place, scored by the palm's
// last logged distance from the toy (NaN without any logged: the stand-in).
double measure_reach(const ScenarioTrainer& tr, const scenario::Measurement& m, int phase, nlohmann::json& extra) {
  const double within = m.reach().within_m() > 0 ? m.reach().within_m() : 0.05;
  int n = 0, ok = 0;
  std::vector<double> times, misses;
  for (const auto& r : tr.reaches) {
    if (r.object != m.reach().object() || (phase >= 0 && r.phase != phase) || r.distance.empty()) continue;
    ++n;
    misses.push_back(100 * r.distance.back().second);
    if (r.distance.back().second > within) continue;
    ++ok;
    for (const auto& [t, d] : r.distance)
      if (d <= within) {
        times.push_back(t - r.from);
        break;
      }
  }
  extra[m.name() + "_n"] = n;
  extra[m.name() + "_miss_cm"] = misses;
  double tsum = 0;
  for (double t : times) tsum += t;
  extra[m.name() + "_time_s"] = times.empty() ? -1.0 : tsum / static_cast<double>(times.size());
  auto sorted = misses;
  std::sort(sorted.begin(), sorted.end());
  extra[m.name() + "_median_miss_cm"] = sorted.empty() ? -1.0 : sorted[sorted.size() / 2];
  return n ? static_cast<double>(ok) / n : std::nan("");
}

bool stimulus_match(const std::string& kind, const std::string& stim) {
  return kind == "present:" + stim || (stim == "tap" && kind == "tap");
}

}  // namespace

double measure(const LessonLog& run, const scenario::Measurement& m, nlohmann::json& extra) {
  const auto& tr = run.trainer;
  double t0 = 0, t1 = 1e300;
  int phase = -1;
  if (!m.phase().empty())
    for (int i = 0; i < run.s.phases_size(); ++i)
      if (run.s.phases(i).name() == m.phase()) {
        phase = i;
        t0 = run.phase_spans[i].first;
        t1 = run.phase_spans[i].second;
      }
  auto in_phase = [&](const TrainerEvent& e) { return phase < 0 || e.phase == phase; };
  const auto& reg = run.reg;
  if (m.has_follows()) {
    const double within = m.follows().within_s() > 0 ? m.follows().within_s() : 5.0;
    const auto& fp = m.follows().posture();
    const auto ent = entries(tr, fp, t0, t1 + within);
    int n = 0, hits = 0, already = 0;
    for (const auto& e : tr.events) {
      if (!in_phase(e) || !stimulus_match(e.kind, m.follows().stimulus())) continue;
      // A presentation while the group is already in the posture cannot be followed by an
      // entry: it is counted apart (<name>_already), not as a miss or a hit.
      const auto at = std::upper_bound(tr.samples.begin(), tr.samples.end(), e.t,
                                       [](double t, const TrainerSample& x) { return t < x.t; });
      if (at != tr.samples.begin() && near_posture(fp, fp.group() == "hand" ? std::prev(at)->hand : std::prev(at)->arm)) {
        ++already;
        continue;
      }
      ++n;
      hits += std::any_of(ent.begin(), ent.end(), [&](double x) { return x >= e.t && x <= e.t + within; });
    }
    extra[m.name() + "_n"] = n;
    extra[m.name() + "_hits"] = hits;
    extra[m.name() + "_already"] = already;
    return n ? static_cast<double>(hits) / n : 0.0;
  }
  if (m.has_pooled()) {  // validate() checked that each is a follows measurement before it
    double n = 0, hits = 0;
    for (const auto& o : m.pooled().of()) {
      n += extra.at(o + "_n").get<double>();
      hits += extra.at(o + "_hits").get<double>();
    }
    extra[m.name() + "_n"] = n;
    return n > 0 ? hits / n : 0.0;
  }
  if (m.has_onsets()) {
    const double within = m.onsets().within_s() > 0 ? m.onsets().within_s() : 5.0;
    int n = 0, hits = 0;
    for (const auto& e : tr.events) {
      if (!in_phase(e) || !stimulus_match(e.kind, m.onsets().stimulus())) continue;
      ++n;
      hits += std::any_of(tr.events.begin(), tr.events.end(), [&](const TrainerEvent& o) {
        return o.kind.rfind("onset:", 0) == 0 && o.t >= e.t && o.t <= e.t + within;
      });
    }
    extra[m.name() + "_n"] = n;
    // Baseline: the same fraction for stimulus-free windows of within_s in the phase.
    std::vector<double> stim, ons;
    for (const auto& e : tr.events) {
      if (!in_phase(e)) continue;
      if (e.kind.rfind("present:", 0) == 0 || e.kind == "tap") stim.push_back(e.t);
      if (e.kind.rfind("onset:", 0) == 0) ons.push_back(e.t);
    }
    int windows = 0, with_onset = 0;
    for (double w = t0; w + within <= std::min(t1, run.phase_spans.back().second); w += within) {
      if (std::any_of(stim.begin(), stim.end(), [&](double x) { return x >= w - 2 * within && x < w + within; })) continue;
      ++windows;
      with_onset += std::any_of(ons.begin(), ons.end(), [&](double x) { return x >= w && x < w + within; });
    }
    extra[m.name() + "_baseline"] = windows ? static_cast<double>(with_onset) / windows : 0.0;
    return n ? static_cast<double>(hits) / n : 0.0;
  }
  if (m.has_spontaneous()) {
    const auto& sp = m.spontaneous();
    const double win = sp.window_s() > 0 ? sp.window_s() : 10.0, within = sp.within_s() > 0 ? sp.within_s() : 5.0;
    const auto any = entries(tr, sp.posture(), t0, t1);
    const auto ent = sp.actions_only() ? entries(tr, sp.posture(), t0, t1, true) : any;
    std::vector<double> stim;
    for (const auto& e : tr.events)
      if (in_phase(e) && (e.kind.rfind("present:", 0) == 0 || e.kind == "tap")) stim.push_back(e.t);
    const double end = std::min(t1, run.phase_spans.back().second);
    int windows = 0, responses = 0, any_responses = 0;
    auto in_window = [](const std::vector<double>& v, double w, double win) {
      return std::any_of(v.begin(), v.end(), [&](double x) { return x >= w && x < w + win; });
    };
    for (double w = t0; w + win <= end; w += win) {
      // a window is stimulus-free when no stimulus falls in [w − within, w + win)
      if (std::any_of(stim.begin(), stim.end(), [&](double x) { return x >= w - within && x < w + win; })) continue;
      ++windows;
      responses += in_window(ent, w, win);
      any_responses += in_window(any, w, win);
    }
    extra[m.name() + "_windows"] = windows;
    if (sp.actions_only()) extra[m.name() + "_any"] = windows ? static_cast<double>(any_responses) / windows : 0.0;
    return windows ? static_cast<double>(responses) / windows : 0.0;
  }
  if (m.has_reach()) return measure_reach(tr, m, phase, extra);
  if (m.has_count()) {
    const auto& w = m.count().what();
    if (w == "rewards" || w == "presentations") {
      int n = 0;
      std::vector<int> per_phase(static_cast<std::size_t>(run.s.phases_size()), 0);
      for (const auto& e : tr.events)
        if (in_phase(e) && (w == "rewards" ? e.kind == "reward" : e.kind.rfind("present:", 0) == 0)) {
          ++n;
          if (e.phase >= 0 && e.phase < run.s.phases_size()) ++per_phase[static_cast<std::size_t>(e.phase)];
        }
      if (phase < 0)  // over the whole run: also per phase, as <name>_<phase>
        for (int i = 0; i < run.s.phases_size(); ++i)
          if (per_phase[static_cast<std::size_t>(i)] > 0) extra[m.name() + "_" + run.s.phases(i).name()] = per_phase[static_cast<std::size_t>(i)];
      return n;
    }
    if (w == "controllers") return static_cast<double>(reg.controllers.size());
    if (w == "actors") {
      int n = 0;
      for (const auto& [k, a] : reg.actors) n += !a.expired;
      return n;
    }
    if (w == "triggers") return static_cast<double>(reg.triggers.size());
    if (w == "trigger_firings") {
      int n = 0;
      for (const auto& [k, t] : reg.triggers) n += t.firings;
      return n;
    }
    if (w == "mover_models") return static_cast<double>(reg.movers.size());
    if (w == "transformers") return static_cast<double>(reg.transformers.size());
    // precision / recall against Table 7.1
    int right = 0, expected = 0;
    for (const auto& g : groups_of(run.s)) {
      const auto& movers = g == "arm" ? right_arm_movers() : hand_movers();
      expected += static_cast<int>(movers.size());
      for (const auto& [k, rm] : reg.movers) {
        if (rm.state_ref != run.state_port(g)) continue;
        for (const auto& mv : movers)
          if (mv.name == rm.model.mover && rm.mover_module == "movers/" + g) {
            std::vector<bool> want;
            for (double v : mv.velocity) want.push_back(v != 0);
            right += want == rm.model.axes;
          }
      }
    }
    const int found = static_cast<int>(reg.movers.size());
    extra[m.name() + "_right"] = right;
    return w == "mover_precision" ? (found ? static_cast<double>(right) / found : 0.0)
                                  : (expected ? static_cast<double>(right) / expected : 0.0);
  }
  if (m.has_mover_r2()) {
    for (const auto& [k, d] : reg.mover_diag)
      if (d.mover == m.mover_r2().mover() && d.state_ref == run.state_port(m.mover_r2().state()) &&
          m.mover_r2().axis() < d.r2.size())
        return d.r2[m.mover_r2().axis()];
    return std::nan("");
  }
  if (m.has_goal_shift()) {
    // The actors it looks at: those born in this lesson (what a restored robot had before,
    // e.g. a life's postures, is not what this lesson shaped), or, when the lesson made
    // none (a retention test), all the group's.
    const auto& group = m.goal_shift().group();
    const double lesson_start = run.phase_spans.empty() ? -1e300 : run.phase_spans.front().first;
    std::set<std::string> born_here;
    for (const auto& e : reg.events)
      if (e.what == "action-model" && e.t >= lesson_start) born_here.insert(e.name);
    auto counts = [&](const std::string& n) {
      return tr.goals.count(n) && tr.goals.at(n).group == group && (born_here.empty() || born_here.count(n));
    };
    const ScenarioTrainer::Goal* first = nullptr;
    const ScenarioTrainer::Goal* newest = nullptr;
    for (const auto& [n, g] : tr.goals) {
      if (!counts(n) || g.first.empty()) continue;
      if (!newest || g.last_t > newest->last_t) newest = &g;
    }
    double first_t = 1e300;
    for (const auto& e : reg.events)
      if (e.what == "action-model" && counts(e.name) && e.t < first_t) {
        first_t = e.t;
        first = &tr.goals.at(e.name);
      }
    const auto j = m.goal_shift().joint();
    if (!first || !newest || j >= first->first.size()) return 0.0;
    return newest->last[j] - first->first[j];
  }
  if (m.has_actors_near()) {
    int n = 0;
    const auto& p = m.actors_near().posture();
    for (const auto& [k, a] : reg.actors) {
      if (a.expired || a.model.axes.empty()) continue;
      if (a.state_ref != run.state_port(p.group())) continue;
      const auto goal = goal_offset(a.model);
      scenario::Posture q = p;
      q.clear_axes();
      for (std::size_t ax = 0; ax < a.model.axes.size(); ++ax)
        if (a.model.axes[ax]) {
          for (auto pa : p.axes())
            if (pa == ax) q.add_axes(static_cast<std::uint32_t>(ax));
          if (p.axes_size() == 0) q.add_axes(static_cast<std::uint32_t>(ax));
        }
      if (q.axes_size() == 0) continue;
      n += near_posture(q, goal);
    }
    return n;
  }
  return std::nan("");
}

}  // namespace cog::pamet
