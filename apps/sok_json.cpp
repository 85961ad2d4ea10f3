#include "apps/sok_json.hpp"

#include <iomanip>
#include <sstream>

#include <cmath>

#include "actors/body.hpp"
#include "pamet/modules/registry.hpp"

namespace cog::apps {

nlohmann::json module_json(const msg::ModuleInfo& m) {
  nlohmann::json j;
  j["name"] = m.spec().name();
  j["kind"] = m.spec().kind();
  j["node"] = m.spec().node();
  j["state"] = m.state();
  j["restarts"] = m.restarts();
  j["status"] = m.status();
  j["param_bytes"] = m.param_bytes();
  j["refused"] = m.refused();
  j["last_exit"] = m.last_exit();
  j["params"] = nlohmann::json::object();
  for (auto& [k, v] : m.spec().params()) j["params"][k] = v;
  j["ports"] = nlohmann::json::array();
  for (auto& p : m.ports())
    j["ports"].push_back({{"name", p.name()},
                          {"direction", p.inport() ? "in" : "out"},
                          {"type", actors::describe_type(p.type())},
                          {"arbitrator", p.arbitrator()}});
  j["connections"] = nlohmann::json::array();
  for (auto& c : m.connections())
    j["connections"].push_back(
        {{"src", c.src_module() + ":" + c.src_port()}, {"dst", c.dst_module() + ":" + c.dst_port()}});
  return j;
}

nlohmann::json registry_json(const msg::ControlReply& find_reply) {
  std::vector<std::string> problems;
  const auto reg = pamet::registry_of(find_reply, &problems);
  nlohmann::json j;
  j["movers"] = nlohmann::json::array();
  for (const auto& [n, m] : reg.movers)
    j["movers"].push_back({{"name", n}, {"mover", m.model.mover}, {"module", m.mover_module}, {"state", m.state_ref},
                           {"axes", pamet::claimed_axes(m.model.axes)}, {"m", m.model.m}, {"r2", m.model.r2}});
  j["controllers"] = nlohmann::json::array();
  for (const auto& [n, c] : reg.controllers)
    j["controllers"].push_back({{"name", n}, {"state", c.state_ref}, {"movers", c.movers}, {"axes", pamet::claimed_axes(c.axes)}});
  j["actors"] = nlohmann::json::array();
  for (const auto& [n, a] : reg.actors)
    j["actors"].push_back({{"name", n}, {"state", a.state_ref}, {"goal_state", a.goal_ref}, {"controller", a.controller},
                           {"axes", pamet::claimed_axes(a.model.axes)}, {"goal", pamet::goal_offset(a.model)},
                           {"active", a.active}, {"activations", a.activations}, {"merges", a.model.merges}});
  j["triggers"] = nlohmann::json::array();
  for (const auto& [n, t] : reg.triggers)
    j["triggers"].push_back({{"name", n}, {"stimulus", t.stimulus_ref}, {"actor", t.actor},
                             {"axes", pamet::claimed_axes(t.model.axes)}, {"lag_s", t.model.lag_s}, {"firings", t.firings}});
  j["transformers"] = nlohmann::json::array();
  for (const auto& [n, t] : reg.transformers) {
    std::vector<double> sd;
    for (double v : t.model->noise_var) sd.push_back(std::sqrt(v));
    j["transformers"].push_back({{"name", n}, {"x", t.x_ref}, {"y", t.y_ref}, {"approximator", pamet::kind_name(t.model->f)},
                                 {"share", t.model->share}, {"noise_sd", sd}, {"gain_nats", t.model->gain},
                                 {"version", t.version}, {"controller", t.controller}, {"found_t", t.found_t}});
  }
  j["problems"] = problems;
  return j;
}

nlohmann::json checkpoint_json(const msg::CheckpointMeta& m) {
  return {{"id", m.id()},           {"robot_time_s", m.robot_time_s()}, {"wall_time_unix_ms", m.wall_time_unix_ms()},
          {"modules", m.module_count()}, {"age_days", m.age_days()},   {"note", m.note()}};
}

std::string checkpoint_line(const msg::CheckpointMeta& m) {
  std::ostringstream o;
  o << m.id() << "  robot_time=" << std::fixed << std::setprecision(3) << m.robot_time_s() << "s  modules=" << m.module_count()
    << "  age_days=" << m.age_days() << "  " << m.note();
  return o.str();
}

}  // namespace cog::apps
