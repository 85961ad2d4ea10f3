#include "scenarios/experiments.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pamet/reach.hpp"
#include "scenarios/runner.hpp"

namespace cog::pamet {
namespace {

// Runs scenarios/<name>.textproto; the JSON is the measurements at top level, plus
// "body", "robot_time_s", "learned", "criteria" (each criterion of the brief and whether it holds).
nlohmann::json run_named(const std::string& name, const ExperimentContext& ctx,
                         const std::vector<std::tuple<std::string, std::string, double>>& criteria) {
  const auto s = load_scenario(scenarios_dir() + "/" + name + ".textproto");
  ScenarioOptions o;
  o.seed = ctx.seed;
  o.fast = ctx.fast;
  o.body = ctx.body;
  o.progress = ctx.progress;
  if (!ctx.db.empty()) o.db = ctx.db + "/" + name;
  o.report_html = ctx.out_dir + "/" + name + "/report.html";
  std::filesystem::create_directories(ctx.out_dir + "/" + name);
  const auto r = run_scenario(s, o);
  nlohmann::json out = r["measurements"];
  out["body"] = r["body"];
  out["robot_time_s"] = r["robot_time_s"];
  out["learned"] = r["learned"];
  out["counts"] = r["counts"];
  out["report"] = r["report"];
  out["actors"] = r["actors"];
  out["triggers"] = r["triggers"];
  if (r.contains("module_status") && r["module_status"].contains("sim/world"))
    out["sim_status"] = r["module_status"]["sim/world"];  // says UNSTABLE if MuJoCo ever reset the sim
  if (r.contains("db")) out["db"] = r["db"];
  if (const char* trace = std::getenv("COG_SCENARIO_TRACE")) {
    std::ofstream f(std::string(trace) + "/" + name + ".json");
    f << r.dump(1);
  }
  if (!r["spawn_errors"].empty()) out["spawn_errors"] = r["spawn_errors"];
  nlohmann::json crit = nlohmann::json::object();
  for (const auto& [key, op, v] : criteria) {
    const auto& x = out[key];
    const bool ok = x.is_number() && (op == ">=" ? x.get<double>() >= v : op == "<=" ? x.get<double>() <= v : x.get<double>() > v);
    crit[key + " " + op + " " + std::to_string(v)] = ok;
  }
  out["criteria"] = crit;
  return out;
}

using Criteria = std::vector<std::tuple<std::string, std::string, double>>;

// name, description, criteria (the brief's checks, reported under "criteria").
const std::vector<std::tuple<std::string, std::string, Criteria>>& table() {
  static const std::vector<std::tuple<std::string, std::string, Criteria>> t{
      {"movers", "§7.1: mover modellers find which joints each Table 7.1 mover drives (precision, recall, R²)",
       {{"precision", ">=", 0.9}, {"recall", ">=", 0.9}, {"elbow_r2", ">=", 0.8}, {"thumb_r2", "<=", 0.1}}},
      {"pointing", "§7.2: squeezes teach the hand to point; a touch to the outer finger becomes its trigger (hit and false rates)",
       {{"hit_rate", ">=", 0.95}, {"false_rate", "<=", 0.05}, {"rewards", ">", 0}}},
      {"visual-triggers", "§7.2-7.3: a red ball triggers the action, a green tube does not",
       {{"correct_rate", ">=", 0.9}, {"wrong_rate", "<=", 0.05}}},
      {"toys", "§7.3, Figs. 7-13 to 7-18: a red ball triggers outward, a green tube forward (two postures, two triggers)",
       {{"correct_rate", ">=", 0.9}, {"wrong_rate", "<=", 0.05}}},
      {"postures", "§7.3: two guided-and-rewarded postures become two action models and actors",
       {{"actors_near_forward", ">=", 1}, {"actors_near_up", ">=", 1}}},
      {"shaping", "§7.3, Fig. 7-20: forward reshaped into forward-and-up in stages, the green tube still triggering it",
       {{"raise_rad", ">", 0.1}, {"triggered", ">=", 0.8}, {"triggered_baseline", "<=", 0.2}}},
  };
  return t;
}

}  // namespace

void register_pamet_experiments(ExperimentRegistry& reg) {
  for (const auto& [name, desc, crit] : table())
    reg.add({name, desc, [name = name, crit = crit](const ExperimentContext& c) { return run_named(name, c, crit); }});
  reg.add({"curriculum", "chapter 7 in order: movers, pointing, visual-triggers, toys, postures, shaping (each a fresh robot)",
           [](const ExperimentContext& c) {
             nlohmann::json out = nlohmann::json::object();
             for (const auto& [name, desc, crit] : table()) out[name] = run_named(name, c, crit);
             return out;
           }});
  // §5.3.5 through the modules on Cog (the model code's harness is pamet's `reach`): the
  // arm × gaze transformer found without labels drives the arm's _CTRL/ to where the eyes
  // look. The harness' labelled baseline (the same chain fitted to labelled pairs, on the
  // same body) is run beside it, as "harness".
  const Criteria reach{{"reach_success", ">=", 0.9}, {"transformers", ">=", 1}};
  reg.add({"reach-modules", "§5.3.5 on Cog through the modules: babbling, the tracker, a transformer found without labels "
                            "reaching to the ball the eyes look at",
           [reach](const ExperimentContext& c) {
             auto out = run_named("reach-modules", c, reach);
             auto h = reach_experiment(c);
             out["harness"] = {{"what", "pamet's reach: the model code on CogSim, eye-frame points from the sim, PD targets"},
                               {"reach_success", h["reach_success"]}, {"converged_seeds", h["converged_seeds"]},
                               {"baseline", h["baseline"]}};
             out["reach_success_labelled_harness"] = h["baseline"]["reach_success"];
             return out;
           }});
  // The arm variant of §7.2 (guided pointing, a red ball at the onset as its cue); not
  // part of the curriculum, whose pointing is the thesis' touch paradigm.
  const Criteria ball{{"hit_rate", ">=", 0.95}, {"false_rate", "<=", 0.05}, {"rewards", ">", 0}};
  reg.add({"pointing-ball", "§7.2 on the arm: guided pointing becomes an action; a red ball shown at its onset its trigger",
           [ball](const ExperimentContext& c) { return run_named("pointing-ball", c, ball); }});
}

}  // namespace cog::pamet
