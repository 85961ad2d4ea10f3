#include "scenarios/life.hpp"

#include <google/protobuf/text_format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/check.hpp"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {
namespace {

bool known_op(const std::string& op) { return op == ">=" || op == "<=" || op == ">" || op == "<"; }

std::string fixed(double x, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << x;
  return o.str();
}

std::string value_text(const nlohmann::json& v) {
  if (!v.is_number()) return v.is_null() ? "-" : v.dump();
  const double x = v.get<double>();
  return std::floor(x) == x && std::fabs(x) < 1e9 ? std::to_string(static_cast<long long>(x)) : fixed(x, 3);
}

// Whether a measurement of s is a registry one the retention test keeps (no phase, not a
// count of what the trainer did; not goal_shift: it measures the shaping while it happens,
// and nothing is shaped in a test — a shaped posture's retention is its own test phase's
// `follows` into the shaped posture).
bool registry_measurement(const scenario::Measurement& m) {
  if (!m.phase().empty()) return false;
  if (m.has_count()) return m.count().what() != "rewards" && m.count().what() != "presentations";
  return m.has_mover_r2() || m.has_actors_near();
}

}  // namespace

LoadedLife parse_life(const std::string& text, const std::string& folder, const std::string& origin) {
  LoadedLife out;
  google::protobuf::TextFormat::Parser parser;
  COG_REQUIRE(parser.ParseFromString(text, &out.life), "life " << origin << ": not a Life in Protobuf text format");
  COG_REQUIRE(out.life.lessons_size() > 0, "life " << origin << ": no lessons");
  std::set<std::string> skills;
  for (const auto& l : out.life.lessons()) {
    COG_REQUIRE(!l.scenario().empty(), "life " << origin << ": a lesson without a scenario file");
    LifeStep st;
    st.lesson = l;
    st.path = (std::filesystem::path(folder) / l.scenario()).lexically_normal().string();
    st.scenario = load_scenario(st.path);
    st.skill = l.skill().empty() ? st.scenario.name() : l.skill();
    COG_REQUIRE(skills.insert(st.skill).second, "life " << origin << ": two lessons of skill '" << st.skill << "'");
    COG_REQUIRE(st.skill.find('/') == std::string::npos, "life " << origin << ": a skill's name has no '/': '" << st.skill << "'");
    bool found = l.test_from().empty();
    for (const auto& p : st.scenario.phases()) found = found || p.name() == l.test_from();
    COG_REQUIRE(found, "life " << origin << ": lesson " << st.skill << ": test_from '" << l.test_from() << "' is no phase of "
                               << st.path);
    for (const auto& c : l.criteria()) {
      COG_REQUIRE(known_op(c.op()), "life " << origin << ": lesson " << st.skill << ": criterion op must be >=, <=, > or <, got '"
                                            << c.op() << "'");
      bool made = false;
      for (const auto& m : st.scenario.measurements()) made = made || m.name() == c.measurement();
      COG_REQUIRE(made, "life " << origin << ": lesson " << st.skill << ": no measurement '" << c.measurement() << "' in "
                                << st.path);
    }
    out.steps.push_back(std::move(st));
  }
  for (const auto& g : out.life.groups()) COG_REQUIRE(g == "arm" || g == "hand", "life " << origin << ": unknown group '" << g << "'");
  for (const auto& s : out.life.stimuli())
    COG_REQUIRE(s == "tactile" || s == "visual", "life " << origin << ": unknown stimulus '" << s << "'");
  return out;
}

LoadedLife load_life(const std::string& path) {
  std::ifstream f(path);
  COG_REQUIRE(f.good(), "life: cannot read " << path);
  std::stringstream text;
  text << f.rdbuf();
  return parse_life(text.str(), std::filesystem::path(path).parent_path().string(), path);
}

scenario::Scenario retention_scenario(const scenario::Life& life, const std::vector<LifeStep>& learned, bool fast) {
  scenario::Scenario r;
  r.set_name("retention");
  r.set_description("a test of every skill learned so far");
  r.set_body(life.body());
  for (const auto& g : life.groups()) r.add_groups(g);
  for (const auto& s : life.stimuli()) r.add_stimuli(s);
  for (const auto& st : learned) {
    const auto pre = st.skill + "/";
    const bool f = fast || st.lesson.fast();
    std::set<std::string> phases;
    bool on = false;
    for (const auto& p : st.scenario.phases()) {
      on = on || (!st.lesson.test_from().empty() && p.name() == st.lesson.test_from());
      if (!on) continue;
      auto q = p;
      q.set_name(pre + p.name());
      q.set_duration_s(phase_duration(p, f));
      q.clear_fast_duration_s();
      q.clear_until();
      phases.insert(p.name());
      *r.add_phases() = q;
    }
    std::set<std::string> kept;
    for (const auto& m : st.scenario.measurements()) {
      auto q = m;
      if (m.has_pooled()) {
        bool all = true;
        for (const auto& o : m.pooled().of()) all = all && kept.count(o);
        if (!all) continue;
        q.mutable_pooled()->clear_of();
        for (const auto& o : m.pooled().of()) q.mutable_pooled()->add_of(pre + o);
      } else if (!(phases.count(m.phase()) || registry_measurement(m))) {
        continue;
      }
      if (!m.phase().empty()) q.set_phase(pre + m.phase());
      q.set_name(pre + m.name());
      kept.insert(m.name());
      *r.add_measurements() = q;
    }
  }
  if (r.phases_size() == 0) {  // only registry measurements: a moment to read the registry
    auto* p = r.add_phases();
    p->set_name("look");
    p->set_duration_s(5);
  }
  validate(r);
  return r;
}

bool criterion_met(const scenario::Criterion& c, const nlohmann::json& value) {
  if (!value.is_number()) return false;
  const double x = value.get<double>(), v = c.value();
  if (c.op() == ">=") return x >= v;
  if (c.op() == "<=") return x <= v;
  if (c.op() == ">") return x > v;
  return x < v;
}

nlohmann::json skill_row(const LifeStep& step, const nlohmann::json& measurements, const std::string& prefix) {
  nlohmann::json row{{"skill", step.skill}, {"measurements", nlohmann::json::object()}, {"criteria", nlohmann::json::object()}};
  bool pass = true;
  for (auto it = measurements.begin(); it != measurements.end(); ++it)
    if (it.key().rfind(prefix, 0) == 0 && (prefix.empty() || it.key().find('/', prefix.size()) == std::string::npos))
      row["measurements"][it.key().substr(prefix.size())] = *it;
  for (const auto& c : step.lesson.criteria()) {
    if (!row["measurements"].contains(c.measurement())) continue;
    // A retest without a value (a mover modeller that gave up has left, its R² with it).
    if (!prefix.empty() && row["measurements"][c.measurement()].is_null()) continue;
    const bool ok = criterion_met(c, row["measurements"][c.measurement()]);
    row["criteria"][c.measurement() + " " + c.op() + " " + value_text(c.value())] = ok;
    pass = pass && ok;
  }
  row["pass"] = pass;
  return row;
}

std::string life_table(const nlohmann::json& life) {
  std::ostringstream o;
  o << "life " << life.value("name", std::string()) << " (seed " << life.value("seed", 0) << ", body "
    << life.value("body", std::string()) << ")\n";
  for (const auto& l : life["lessons"]) {
    o << "lesson " << l["index"].get<int>() + 1 << " " << l["skill"].get<std::string>() << ": robot time "
      << fixed(l["robot_time_s"].get<double>(), 0) << " s (" << fixed(l["lesson_s"].get<double>(), 0) << " s), rewards "
      << value_text(l["rewards"]) << ", learned " << l["learned"].dump() << "\n";
    const auto& own = l["lesson"];
    o << "  lesson's own test  " << (own["pass"].get<bool>() ? "pass" : "FAIL") << "  ";
    for (auto it = own["measurements"].begin(); it != own["measurements"].end(); ++it)
      o << it.key() << " " << value_text(*it) << "  ";
    o << "\n";
    for (const auto& row : l["retention"]) {
      o << "  retention " << row["skill"].get<std::string>() << "  " << (row["pass"].get<bool>() ? "pass" : "FAIL") << "  ";
      for (auto it = row["measurements"].begin(); it != row["measurements"].end(); ++it)
        o << it.key() << " " << value_text(*it) << "  ";
      o << "\n";
    }
  }
  o << "every skill passing at every test: " << (life.value("pass", false) ? "yes" : "no") << "\n";
  return o.str();
}

}  // namespace cog::pamet
