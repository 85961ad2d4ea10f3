#include "scenarios/runner.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "common/check.hpp"
#include "common/svg_plot.hpp"
#include "pamet/figures.hpp"
#include "pamet/modules/kinds.hpp"
#include "pamet/modules/services.hpp"
#include "pamet/mover.hpp"
#include "pamet/serialize.hpp"
#include "persistence/checkpoint_store.hpp"
#include "scenarios/scenario_body.hpp"
#include "scenarios/trainer.hpp"
#include "devices/modules/devices_kinds.hpp"
#include "perception/modules/perception_kinds.hpp"

namespace cog::pamet {
namespace {

using scenario::Scenario;

}  // namespace

std::string scenarios_dir() {
  if (const char* d = std::getenv("COG_SOURCE_DIR")) return std::string(d) + "/scenarios";
  return COG_SCENARIOS_DIR;
}

namespace {

struct Run {
  const Scenario& s;
  const ScenarioOptions& o;
  std::map<std::string, std::string> params;  // merged "<module>.<param>"
  std::shared_ptr<ModelRegistry> reg = std::make_shared<ModelRegistry>();
  std::shared_ptr<SpawnService> spawns = std::make_shared<SpawnService>();
  std::shared_ptr<ScenarioTrainer> trainer;
  std::vector<std::pair<double, double>> phase_spans;  // [start, end) per phase
  std::string body;                                    // kCogBody | kKinematicBody
  std::string arm_port, hand_port;                     // the body's STATE.arm / STATE.hand outports
  double tick_s = 0.005;                               // the body's Runtime tick (s)
  const std::string& state_port(const std::string& group) const { return group == "hand" ? hand_port : arm_port; }

  std::map<std::string, std::string> module_params(const std::string& module,
                                                   std::map<std::string, std::string> base) const {
    for (const auto& [k, v] : params) {
      const auto dot = k.find('.');
      const auto mod = k.substr(0, dot);
      if (mod == module || (mod == "movers" && module.rfind("movers/", 0) == 0)) base[k.substr(dot + 1)] = v;
    }
    return base;
  }
};

}  // namespace

const actors::KindRegistry& scenario_kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    actors::register_generic_kinds(r);
    register_pamet_kinds(r);
    devices::register_body_kinds(r);
    perception::register_perception_kinds(r);
    return r;
  }();
  return reg;
}

namespace {

std::string body_kind(const Scenario& s, const ScenarioOptions& o) {
  if (!o.body.empty()) return o.body;
  return s.body().empty() ? kCogBody : s.body();
}

bool until_met(const std::string& u, const ModelRegistry& reg) {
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
  std::size_t have = 0;
  if (what == "controllers") have = reg.controllers.size();
  else if (what == "actors") have = reg.actors.size();
  else if (what == "triggers") have = reg.triggers.size();
  else if (what == "mover_models") have = reg.movers.size();
  else COG_REQUIRE(false, "unknown until '" << u << "'");
  return static_cast<long>(have) >= n;
}

int state_dim(const std::string& g) { return g == "arm" ? 6 : 2; }

// Posture entries (not-near → near) in the 10 Hz log within [t0, t1).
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

bool stimulus_match(const std::string& kind, const std::string& stim) {
  return kind == "present:" + stim || (stim == "tap" && kind == "tap");
}

double measure(const Run& run, const scenario::Measurement& m, nlohmann::json& extra) {
  const auto& tr = *run.trainer;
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
  const auto& reg = *run.reg;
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
    // precision / recall against Table 7.1
    int right = 0, expected = 0;
    for (const auto& g : scenario_groups(run.s)) {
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
    const ScenarioTrainer::Goal* first = nullptr;
    const ScenarioTrainer::Goal* newest = nullptr;
    // first: the earliest-created actor of the group (map order is by name; use first.last_t order)
    double first_t = 1e300;
    for (const auto& [n, g] : tr.goals) {
      if (g.group != m.goal_shift().group() || g.first.empty()) continue;
      if (!newest || g.last_t > newest->last_t) newest = &g;
    }
    for (const auto& e : reg.events)
      if (e.what == "action-model" && tr.goals.count(e.name) && tr.goals.at(e.name).group == m.goal_shift().group() &&
          e.t < first_t) {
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

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

void write_report(const Run& run, const nlohmann::json& result, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path html(path);
  const auto fig_dir = html.parent_path() / (html.stem().string() + "_figures");
  fs::create_directories(fig_dir);
  std::vector<std::pair<std::string, std::string>> figs;  // file, caption
  auto add = [&](const SvgChart& c, const std::string& file, const std::string& caption) {
    c.write((fig_dir / file).string());
    figs.emplace_back(fig_dir.filename().string() + "/" + file, caption);
  };
  const auto& reg = *run.reg;
  // Joint traces (the arm over the whole run) with phase markers.
  {
    SvgChart c("arm joints over robot time", "robot time (s)", "joint (rad)");
    static const char* names[] = {"ShA", "ShB", "ShC", "El", "WrA", "WrB"};
    static const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
    const std::size_t stride = std::max<std::size_t>(1, run.trainer->samples.size() / 3000);
    for (int j = 0; j < 6; ++j) {
      SvgSeries s;
      s.label = names[j];
      s.color = colors[j];
      for (std::size_t i = 0; i < run.trainer->samples.size(); i += stride) {
        const auto& x = run.trainer->samples[i];
        if (x.arm.size() == 6) s.points.emplace_back(x.t, x.arm[static_cast<std::size_t>(j)]);
      }
      c.add(s);
    }
    for (int i = 0; i < run.s.phases_size(); ++i) c.marker(run.phase_spans[i].first, run.s.phases(i).name());
    add(c, "joints.svg", "Arm joint angles; markers at phase starts.");
  }
  // Fig. 7-4: mover fits of the elbow movers (or the first model found).
  int fits = 0;
  for (const auto& [n, d] : reg.mover_diag) {
    if (!d.found || d.episodes.empty() || fits >= 3) continue;
    if (d.mover != "E+" && d.mover != "pinch" && d.mover != "Sa+") continue;
    const auto& m = reg.movers.at(n).model;
    std::vector<std::size_t> axes;
    std::vector<std::string> names;
    for (std::size_t a = 0; a < m.axes.size(); ++a) {
      axes.push_back(a);
      names.push_back("axis " + std::to_string(a));
    }
    add(mover_fit_figure(MoverModellerParams{}, d.episodes, m, axes, names), "mover_fit_" + std::to_string(fits) + ".svg",
        "Fig. 7-4: velocity vs activation, mover " + d.mover + " on " + d.state_ref);
    ++fits;
  }
  // Fig. 7-7: action models on their first two claimed axes.
  {
    std::map<std::pair<std::size_t, std::size_t>, std::vector<ActionModel>> by_axes;
    for (const auto& [n, a] : reg.actors) {
      const auto ax = claimed_axes(a.model.axes);
      if (ax.size() >= 2) by_axes[{ax[0], ax[1]}].push_back(a.model);
    }
    int k = 0;
    for (const auto& [ax, models] : by_axes) {
      add(action_models_figure(models, ax.first, ax.second, "joint " + std::to_string(ax.first),
                               "joint " + std::to_string(ax.second)),
          "action_models_" + std::to_string(k++) + ".svg", "Fig. 7-7: action models (rewarded means, 1-sigma ellipses)");
    }
  }
  // Fig. 7-11: each trigger's densities on its first claimed axis.
  int k = 0;
  for (const auto& [n, t] : reg.triggers) {
    const auto ax = claimed_axes(t.model.axes);
    if (ax.empty()) continue;
    add(trigger_figure(t.model, ax[0], -0.2, 1.2, "stimulus axis " + std::to_string(ax[0]), t.bounded),
        "trigger_" + std::to_string(k++) + ".svg", "Fig. 7-11: trigger " + n + " (" + t.model.stimulus + ")");
  }
  std::ofstream f(path);
  COG_REQUIRE(f, "cannot write report " << path);
  f << "<!doctype html><html><head><meta charset='utf-8'><title>" << html_escape(run.s.name())
    << "</title></head><body style='font-family:sans-serif'>\n<h1>scenario " << html_escape(run.s.name()) << "</h1>\n<p>"
    << html_escape(run.s.description()) << "</p>\n<p>seed " << run.o.seed << (run.o.fast ? ", fast variant" : "")
    << ", body: " << (run.body == kCogBody ? "the simulated Cog (MuJoCo, meso, touch, vision)" : "kinematic stand-in") << ", robot time " << result["robot_time_s"].get<double>() << " s</p>\n<h2>measurements</h2><table border=1>";
  for (auto it = result["measurements"].begin(); it != result["measurements"].end(); ++it)
    f << "<tr><td>" << html_escape(it.key()) << "</td><td>" << it->dump() << "</td></tr>";
  f << "</table>\n<h2>figures</h2>\n";
  for (const auto& [file, cap] : figs) f << "<figure><img src='" << file << "'><figcaption>" << html_escape(cap) << "</figcaption></figure>\n";
  f << "<h2>learning events</h2><table border=1><tr><th>t (s)</th><th>what</th><th>module</th><th>detail</th></tr>";
  for (const auto& e : reg.events)
    f << "<tr><td>" << e.t << "</td><td>" << e.what << "</td><td>" << html_escape(e.name) << "</td><td>" << html_escape(e.detail) << "</td></tr>";
  f << "</table></body></html>\n";
}

// $COG_SCENARIO_RECORD=DIR: the body's arm, hand and tactile channels (what emo/happy
// sums), emo/happy's reward, the visual features and the body's other streams (Cog: the
// torso's encoders, eye/vision's tracker) as CSV (time, values), one file each, for plots.
void record_streams(actors::Runtime& rt, const ScenarioBody& body, const std::string& dir) {
  auto must = [](const msg::ControlReply& r, const std::string& what) { actors::require_ok(r, "scenario: recording " + what); };
  std::map<std::string, std::string> streams = body.streams;
  streams["arm"] = body.arm;
  streams["hand"] = body.hand;
  streams["tactile"] = body.tactile;
  streams["happy"] = "emo/happy:STATE.reward";
  if (!body.visual.empty()) streams["features"] = body.visual;
  for (const auto& [name, port] : streams) {
    const std::string rec = "record/" + name, file = dir + "/" + name + ".csv";
    std::filesystem::remove(file);  // the recorder appends; a run's files hold that run
    must(rt.spawn("recorder", rec, {{"file", file}}), rec);
    must(rt.connect(port, rec + ":STATE.in"), rec);
  }
}

void save_db(actors::Runtime& rt, const Run& run, const std::string& dir, nlohmann::json& result) {
  msg::ControlRequest req;
  req.set_op(msg::ControlRequest::DUMP);
  req.set_db(std::filesystem::absolute(dir).lexically_normal().string());
  const auto reply = rt.control(req);
  if (reply.ok()) {
    result["db"] = {{"dir", dir}, {"checkpoint_id", reply.checkpoint_id()}, {"via", "runtime DUMP"}};
    return;
  }
  // Fallback: the model registry straight into a CheckpointStore.
  auto store = persistence::CheckpointStore::open(dir);
  persistence::CheckpointBuilder b(rt.now(), 0, 0.0, "scenario " + run.s.name());
  for (const auto& [n, m] : run.reg->movers) b.add_model(n, to_bytes(m.model));
  for (const auto& [n, a] : run.reg->actors) b.add_model(n, to_bytes(a.model));
  for (const auto& [n, t] : run.reg->triggers) b.add_model(n, to_bytes(t.model));
  const auto id = store.commit(b);
  result["db"] = {{"dir", dir}, {"checkpoint_id", id}, {"via", "CheckpointStore (registry only): " + reply.error()}};
}

}  // namespace

nlohmann::json run_scenario(const Scenario& file, const ScenarioOptions& o) {
  validate(file);
  const Scenario s = for_body(file, body_kind(file, o));
  Run run{s, o};
  for (const auto& [k, v] : s.params()) run.params[k] = v;
  if (o.fast)
    for (const auto& [k, v] : s.fast_params()) run.params[k] = v;
  if (body_kind(s, o) == kCogBody)
    for (const auto& [k, v] : s.cog_params()) run.params[k] = v;
  actors::RuntimeOptions ro;
  ro.node_name = "cog";
  ro.seed = o.seed;
  ro.deterministic = true;
  actors::Runtime rt(ro, scenario_kinds());
  run.trainer = std::make_shared<ScenarioTrainer>(o.seed * 7919 + 17, run.reg);
  rt.services().put(kRegistryService, run.reg);
  rt.services().put(kSpawnService, run.spawns);
  rt.services().put<TrainerHook>(kTrainerService, run.trainer);

  auto must = [&](const msg::ControlReply& r, const std::string& what) {
    actors::require_ok(r, "scenario " + s.name() + ": " + what);
  };
  const auto groups = scenario_groups(s);
  must(rt.spawn("age", "age", run.module_params("age", {{"rate", std::to_string(s.age_rate() > 0 ? s.age_rate() : 1.0)}})), "age");
  bool visual = false;
  for (const auto& st : s.stimuli()) visual = visual || st == "visual";
  if (body_kind(s, o) == kCogBody)
    for (const auto& p : s.phases())
      for (const auto& r : p.rules())
        COG_REQUIRE(!r.has_guide() || r.guide().posture().group() == "arm",
                    "scenario " << s.name() << ": phase '" << p.name() << "': the trainer can guide only the arm of the cog body");
  const ScenarioBody body = boot_scenario_body(rt, body_kind(s, o), visual, run.module_params("body", {}));
  if (body.effector) run.trainer->set_effector(body.effector);
  run.body = body.name;
  run.arm_port = body.arm;
  run.tick_s = body.tick_s;
  run.hand_port = body.hand;
  must(rt.spawn("emo/happy", "emo/happy"), "emo/happy");
  std::string movers_csv, states_csv;
  for (const auto& g : groups) {
    const auto mod = "movers/" + g;
    auto mp = body.mover_params;
    mp["group"] = g == "arm" ? "right_arm" : "hand";
    must(rt.spawn("pamet/movers", mod, run.module_params(mod, mp)), mod);
    must(rt.connect(mod + ":CMD.muscles", body.muscles), "connect " + mod);
    must(rt.connect("trainer:CTL.rate_scale", mod + ":CTL.rate_scale"), "connect " + mod);
    movers_csv += (movers_csv.empty() ? "" : ",") + mod + ":" + (g == "arm" ? "right_arm" : "hand");
    states_csv += (states_csv.empty() ? "" : ",") + (g == "arm" ? body.arm : body.hand);
  }
  std::string stimuli;
  for (const auto& st : s.stimuli()) stimuli += (stimuli.empty() ? "" : ",") + (st == "visual" ? body.visual : body.tactile);
  must(rt.spawn("pamet/proto-mover-modeller", "proto-mover-modeller",
                run.module_params("proto-mover-modeller", {{"movers", movers_csv}, {"states", states_csv}})), "proto-mover-modeller");
  must(rt.spawn("pamet/proto-controller", "proto-controller", run.module_params("proto-controller", {})), "proto-controller");
  std::map<std::string, std::string> reward;  // the body's reward conditioning, for the modellers they spawn
  for (const auto& [k, v] : body.reward_params) reward["child." + k] = v;
  must(rt.spawn("pamet/proto-action-modeller", "proto-action-modeller", run.module_params("proto-action-modeller", reward)),
       "proto-action-modeller");
  reward["stimuli"] = stimuli;
  if (!stimuli.empty())
    must(rt.spawn("pamet/proto-trigger-modeller", "proto-trigger-modeller",
                  run.module_params("proto-trigger-modeller", reward)), "proto-trigger-modeller");
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {body.arm, "trainer:STATE.arm"}, {body.hand, "trainer:STATE.hand"}, {body.tactile, "emo/happy:STATE.tactile"},
           {"age:STATE.age", "proto-mover-modeller:STATE.age"}, {"age:STATE.age", "proto-controller:STATE.age"},
           {"age:STATE.age", "proto-action-modeller:STATE.age"}})
    must(rt.connect(a, b), "connect " + a + " -> " + b);
  if (!stimuli.empty()) must(rt.connect("age:STATE.age", "proto-trigger-modeller:STATE.age"), "connect age");
  if (const char* dir = std::getenv("COG_SCENARIO_RECORD")) record_streams(rt, body, dir);

  double total = 0;
  for (const auto& p : s.phases()) total += o.fast && p.fast_duration_s() > 0 ? p.fast_duration_s() : p.duration_s();
  nlohmann::json phases = nlohmann::json::array();
  double next_progress = 0;
  // On Cog the eyes open with the first phase that shows the robot something (rendering
  // is most of a visual run's time, and nothing looks before then).
  int first_shown = s.phases_size();
  for (int i = 0; i < s.phases_size() && first_shown == s.phases_size(); ++i)
    for (const auto& r : s.phases(i).rules())
      if (r.has_present()) first_shown = i;
  for (int i = 0; i < s.phases_size(); ++i) {
    const auto& p = s.phases(i);
    if (body.world) {
      auto lock = body.world->lock();
      body.world->set_cameras_on(i >= first_shown);
    }
    const double dur = o.fast && p.fast_duration_s() > 0 ? p.fast_duration_s() : p.duration_s();
    const double t0 = rt.now();
    run.trainer->begin_phase(i, p, t0, dur);
    constexpr double kChunk = 0.5;
    bool ended_early = false;
    for (double d = 0; d < dur - 1e-9; d += kChunk) {
      advance_with_spawns(rt, *run.spawns, std::min(kChunk, dur - d), std::min(kChunk, dur - d), run.tick_s);
      if (o.progress && rt.now() >= next_progress) {
        *o.progress << "\r[" << s.name() << "] robot time " << static_cast<long>(rt.now()) << " s, phase " << p.name()
                    << ", learned " << run.reg->movers.size() << " mover models, " << run.reg->controllers.size()
                    << " controllers, " << run.reg->actors.size() << " actors, " << run.reg->triggers.size() << " triggers   "
                    << std::flush;
        next_progress = rt.now() + total / 20;
      }
      if (until_met(p.until(), *run.reg)) {
        ended_early = true;
        break;
      }
    }
    run.phase_spans.emplace_back(t0, rt.now());
    phases.push_back({{"name", p.name()}, {"start_s", t0}, {"end_s", rt.now()}, {"ended_early", ended_early}});
  }
  if (o.progress) *o.progress << "\n";

  nlohmann::json result;
  result["scenario"] = s.name();
  result["body"] = run.body;
  result["seed"] = o.seed;
  result["fast"] = o.fast;
  result["robot_time_s"] = rt.now();
  result["phases"] = phases;
  nlohmann::json meas = nlohmann::json::object(), extra = nlohmann::json::object();
  for (const auto& m : s.measurements()) {
    const double v = measure(run, m, extra);
    meas[m.name()] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  }
  result["measurements"] = meas;
  result["counts"] = extra;
  int rewards = 0;
  for (const auto& e : run.trainer->events) rewards += e.kind == "reward";
  result["learned"] = {{"mover_models", run.reg->movers.size()},
                       {"controllers", run.reg->controllers.size()},
                       {"actors", run.reg->actors.size()},
                       {"triggers", run.reg->triggers.size()},
                       {"rewards", rewards}};
  nlohmann::json actors = nlohmann::json::array();
  for (const auto& [n, a] : run.reg->actors) {
    std::vector<std::size_t> ax = claimed_axes(a.model.axes);
    actors.push_back({{"name", n}, {"state", a.state_ref}, {"axes", ax}, {"goal", goal_offset(a.model)},
                      {"merges", a.model.merges}, {"activations", a.activations}, {"expired", a.expired}});
  }
  result["actors"] = actors;
  nlohmann::json triggers = nlohmann::json::array();
  for (const auto& [n, t] : run.reg->triggers)
    triggers.push_back({{"name", n}, {"actor", t.actor}, {"stimulus", t.stimulus_ref}, {"axes", claimed_axes(t.model.axes)},
                        {"lag_s", t.model.lag_s}, {"firings", t.firings}, {"p_t", t.model.p_t},
                        {"stimulus_mean", t.model.stimulus_g.mean}, {"stimulus_var", t.model.stimulus_g.var},
                        {"background_mean", t.model.background_g.mean}, {"background_var", t.model.background_g.var},
                        {"merges", t.model.merges}});
  result["triggers"] = triggers;
  nlohmann::json modellers = nlohmann::json::array();
  for (const auto& [n, d] : run.reg->mover_diag)
    modellers.push_back({{"name", n}, {"mover", d.mover}, {"state", d.state_ref}, {"batches", d.batches},
                         {"found", d.found}, {"gave_up", d.gave_up}, {"r2", d.r2}});
  result["mover_modellers"] = modellers;
  nlohmann::json range = nlohmann::json::object();  // each joint's [min, max] over the run (rad)
  for (const char* g : {"arm", "hand"}) {
    nlohmann::json lo_hi = nlohmann::json::array();
    for (std::size_t j = 0; j < (g[0] == 'a' ? 6u : 2u); ++j) {
      double lo = 1e9, hi = -1e9;
      for (const auto& smp : run.trainer->samples) {
        const auto& q = g[0] == 'a' ? smp.arm : smp.hand;
        if (j < q.size()) lo = std::min(lo, q[j]), hi = std::max(hi, q[j]);
      }
      lo_hi.push_back({lo, hi});
    }
    range[g] = lo_hi;
  }
  result["joint_range"] = range;
  if (std::getenv("COG_SCENARIO_SAMPLES")) {  // the trainer's 10 Hz log of the joints, for plots
    nlohmann::json smp = nlohmann::json::array();
    for (const auto& x : run.trainer->samples) smp.push_back({x.t, x.arm, x.hand, x.acting});
    result["samples"] = smp;
  }
  nlohmann::json statuses = nlohmann::json::object();  // each module's status line at the end
  const auto listing = rt.ls();
  for (const auto& m : listing.modules()) statuses[m.spec().name()] = m.status();
  result["module_status"] = statuses;
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : run.trainer->events) ev.push_back({{"t", e.t}, {"what", e.kind}, {"phase", s.phases(std::max(0, e.phase)).name()}});
  result["trainer_events"] = ev;
  result["spawn_errors"] = run.spawns->errors;
  if (!o.db.empty()) save_db(rt, run, o.db, result);
  if (!o.report_html.empty()) {
    write_report(run, result, o.report_html);
    result["report"] = o.report_html;
  }
  return result;
}

}  // namespace cog::pamet
