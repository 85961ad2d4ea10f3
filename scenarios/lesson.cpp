#include "scenarios/lesson.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"
#include "pamet/approximator.hpp"
#include "scenarios/measure.hpp"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {
namespace {

constexpr double kHeard = 0.03;  // an actor is active while its 50 Hz AOUT.active was heard this recently (s)

// The first phase that shows the robot something or opens its cameras (its number of
// phases: none does).
int first_showing(const scenario::Scenario& s) {
  for (int i = 0; i < s.phases_size(); ++i) {
    if (s.phases(i).cameras()) return i;
    for (const auto& r : s.phases(i).rules())
      if (r.has_present()) return i;
  }
  return s.phases_size();
}

}  // namespace

nlohmann::json transformers_json(const ModelRegistry& reg) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [n, t] : reg.transformers) {
    std::vector<double> sd;
    for (double v : t.model->noise_var) sd.push_back(std::sqrt(v));
    nlohmann::json j{{"name", n}, {"x", t.x_ref}, {"y", t.y_ref}, {"approximator", kind_name(t.model->f)},
                     {"share", t.model->share}, {"noise_sd", sd}, {"gain_nats", t.model->gain},
                     {"iterations", t.model->iterations}, {"version", t.version}, {"controller", t.controller},
                     {"found_t", t.found_t}};
    for (const auto& [mn, d] : reg.transform_diag)
      if (d.transformer == n) j["held_out_gain_nats"] = d.held_out_gain, j["batches"] = d.batches;
    out.push_back(j);
  }
  for (const auto& [mn, d] : reg.transform_diag)  // modellers without a transformer (yet, or gave up)
    if (d.transformer.empty() || !reg.transformers.count(d.transformer))
      out.push_back({{"modeller", mn}, {"x", d.x_ref}, {"y", d.y_ref}, {"batches", d.batches}, {"found", d.found},
                     {"gave_up", d.gave_up}, {"share", d.share}, {"held_out_gain_nats", d.held_out_gain}});
  return out;
}

Lesson::Lesson(const scenario::Scenario& s, const std::string& body, bool fast, std::uint64_t seed, std::string arm_port,
               std::string hand_port)
    : s_(for_body(s, body)), body_(body), fast_(fast), seed_(seed), arm_port_(std::move(arm_port)),
      hand_port_(std::move(hand_port)), trainer_(seed, reg_), first_shown_(first_showing(s_)) {
  validate(s_);
}

void Lesson::begin(int index, double t) {
  phase_ = index;
  phase_start_ = t;
  ended_early_ = false;
  const auto& p = s_.phases(index);
  trainer_.begin_phase(index, p, t, phase_duration(p, fast_));
}

TrainerOutput Lesson::step(const TrainerInput& in) {
  if (done_) return TrainerOutput{};
  if (phase_ < 0) begin(0, in.t);
  const auto& p = s_.phases(phase_);
  if (ended_early_ || in.t - phase_start_ >= phase_duration(p, fast_) - 1e-9) {
    spans_.emplace_back(phase_start_, in.t);
    phases_.push_back({{"name", p.name()}, {"start_s", phase_start_}, {"end_s", in.t}, {"ended_early", ended_early_}});
    if (phase_ + 1 >= s_.phases_size()) {
      done_ = true;
      return TrainerOutput{};
    }
    begin(phase_ + 1, in.t);
  }
  for (auto& [name, a] : reg_->actors) {
    const auto h = heard_.find(name);
    a.active = !a.expired && h != heard_.end() && in.t - h->second <= kHeard;
  }
  return trainer_.step(in);
}

void Lesson::observe(const ModelRegistry& now, double t) {
  if (!before_) before_ = now;  // the robot as this lesson found it
  pamet::observe(*reg_, now, t);
  if (phase_ >= 0 && !done_ && until_met(s_.phases(phase_).until(), *reg_, *before_)) ended_early_ = true;
}

nlohmann::json Lesson::progress(double t) const {
  return {{"scenario", s_.name()},
          {"phase", phase_},
          {"phase_name", phase_ >= 0 && phase_ < s_.phases_size() ? s_.phases(phase_).name() : ""},
          {"phases", s_.phases_size()},
          {"done", done_},
          {"robot_time_s", t},
          {"learned",
           {{"mover_models", reg_->movers.size()},
            {"controllers", reg_->controllers.size()},
            {"actors", reg_->actors.size()},
            {"triggers", reg_->triggers.size()},
            {"transformers", reg_->transformers.size()}}}};
}

nlohmann::json Lesson::result(double t) const {
  const auto& reg = *reg_;
  nlohmann::json result;
  result["scenario"] = s_.name();
  result["body"] = body_;
  result["seed"] = seed_;
  result["fast"] = fast_;
  result["robot_time_s"] = t;
  result["phases"] = phases_;
  LessonLog log{s_, trainer_, reg, spans_, arm_port_, hand_port_};
  nlohmann::json meas = nlohmann::json::object(), extra = nlohmann::json::object();
  if (!spans_.empty())
    for (const auto& m : s_.measurements()) {
      const double v = measure(log, m, extra);
      meas[m.name()] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }
  result["measurements"] = meas;
  result["counts"] = extra;
  int rewards = 0;
  for (const auto& e : trainer_.events) rewards += e.kind == "reward";
  result["learned"] = {{"mover_models", reg.movers.size()},
                       {"controllers", reg.controllers.size()},
                       {"actors", reg.actors.size()},
                       {"triggers", reg.triggers.size()},
                       {"transformers", reg.transformers.size()},
                       {"rewards", rewards}};
  result["transformers"] = transformers_json(reg);
  nlohmann::json actors = nlohmann::json::array();
  for (const auto& [n, a] : reg.actors)
    actors.push_back({{"name", n}, {"state", a.state_ref}, {"axes", claimed_axes(a.model.axes)}, {"goal", goal_offset(a.model)},
                      {"merges", a.model.merges}, {"activations", a.activations}, {"expired", a.expired}});
  result["actors"] = actors;
  nlohmann::json triggers = nlohmann::json::array();
  for (const auto& [n, tr] : reg.triggers)
    triggers.push_back({{"name", n}, {"actor", tr.actor}, {"stimulus", tr.stimulus_ref}, {"axes", claimed_axes(tr.model.axes)},
                        {"lag_s", tr.model.lag_s}, {"firings", tr.firings}, {"p_t", tr.model.p_t},
                        {"stimulus_mean", tr.model.stimulus_g.mean}, {"stimulus_var", tr.model.stimulus_g.var},
                        {"background_mean", tr.model.background_g.mean}, {"background_var", tr.model.background_g.var},
                        {"merges", tr.model.merges}, {"bounded", tr.bounded}});
  result["triggers"] = triggers;
  nlohmann::json modellers = nlohmann::json::array();
  for (const auto& [n, d] : reg.mover_diag)
    modellers.push_back({{"name", n}, {"mover", d.mover}, {"state", d.state_ref}, {"batches", d.batches},
                         {"found", d.found}, {"gave_up", d.gave_up}, {"r2", d.r2}});
  result["mover_modellers"] = modellers;
  const auto& samples = trainer_.samples;
  nlohmann::json range = nlohmann::json::object();  // each joint's [min, max] over the lesson (rad)
  for (const char* g : {"arm", "hand"}) {
    nlohmann::json lo_hi = nlohmann::json::array();
    for (std::size_t j = 0; j < (g[0] == 'a' ? 6u : 2u); ++j) {
      double lo = 1e9, hi = -1e9;
      for (const auto& smp : samples) {
        const auto& q = g[0] == 'a' ? smp.arm : smp.hand;
        if (j < q.size()) lo = std::min(lo, q[j]), hi = std::max(hi, q[j]);
      }
      lo_hi.push_back({lo, hi});
    }
    range[g] = lo_hi;
  }
  result["joint_range"] = range;
  nlohmann::json trace = nlohmann::json::array();  // the joints for the report's figure: t, arm, hand, acting
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / 3000);
  for (std::size_t i = 0; i < samples.size(); i += stride)
    trace.push_back({samples[i].t, samples[i].arm, samples[i].hand, samples[i].acting});
  result["samples"] = trace;
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : trainer_.events)
    ev.push_back({{"t", e.t}, {"what", e.kind}, {"phase", s_.phases(std::max(0, e.phase)).name()}});
  result["trainer_events"] = ev;
  nlohmann::json learning = nlohmann::json::array();
  for (const auto& e : reg.events) learning.push_back({{"t", e.t}, {"what", e.what}, {"name", e.name}, {"detail", e.detail}});
  result["events"] = learning;
  return result;
}

}  // namespace cog::pamet
