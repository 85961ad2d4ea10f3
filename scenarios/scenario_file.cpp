#include "scenarios/scenario_file.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "common/check.hpp"
#include "devices/vocabulary.hpp"

namespace cog::pamet {
namespace {

using scenario::Scenario;

void validate_posture(const scenario::Posture& p, const std::string& where) {
  COG_REQUIRE(p.group() == "arm" || p.group() == "hand", where << ": posture group must be arm or hand, got '" << p.group() << "'");
  const int n = p.group() == "arm" ? 6 : 2;
  COG_REQUIRE(p.joints_size() == n, where << ": a " << p.group() << " posture has " << n << " joints, got " << p.joints_size());
  for (double q : p.joints()) COG_REQUIRE(std::isfinite(q) && std::fabs(q) <= 1.2, where << ": joint targets must be in [-1.2, 1.2] rad");
  for (auto a : p.axes()) COG_REQUIRE(static_cast<int>(a) < n, where << ": axis " << a << " out of range");
  COG_REQUIRE(p.tolerance() >= 0, where << ": tolerance must be >= 0");
  COG_REQUIRE(p.cog_joints_size() == 0 || p.cog_joints_size() == n,
              where << ": a " << p.group() << " posture's cog_joints has " << n << " joints, got " << p.cog_joints_size());
  for (double q : p.cog_joints())
    COG_REQUIRE(std::isfinite(q) && std::fabs(q) <= 1.5, where << ": cog_joints must be in [-1.5, 1.5] rad (Cog's reach)");
}

// Every Posture in m (at any depth) with cog_joints takes them as its joints.
void use_cog_joints(google::protobuf::Message& m) {
  if (m.GetDescriptor() == scenario::Posture::descriptor()) {
    auto& p = static_cast<scenario::Posture&>(m);
    if (p.cog_joints_size() > 0) *p.mutable_joints() = p.cog_joints();
    return;
  }
  const auto* r = m.GetReflection();
  std::vector<const google::protobuf::FieldDescriptor*> fields;
  r->ListFields(m, &fields);
  for (const auto* f : fields) {
    if (f->cpp_type() != google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE || f->is_map()) continue;
    if (f->is_repeated())
      for (int i = 0; i < r->FieldSize(m, f); ++i) use_cog_joints(*r->MutableRepeatedMessage(&m, f, i));
    else
      use_cog_joints(*r->MutableMessage(&m, f));
  }
}

const char* kModules[] = {"movers", "movers/arm", "movers/hand", "body", "proto-mover-modeller", "proto-controller",
                          "proto-action-modeller", "proto-trigger-modeller", "proto-transform-modeller", "age"};

}  // namespace

std::vector<std::string> groups_of(const Scenario& s) {
  std::vector<std::string> g(s.groups().begin(), s.groups().end());
  if (g.empty()) g = {"arm", "hand"};
  return g;
}

int touch_cue_channel(const std::string& object) {
  if (object.rfind("tap:", 0) != 0) return -1;
  try {
    return static_cast<int>(devices::tactile_channel_index(object.substr(4)));
  } catch (const InputError&) {
    COG_REQUIRE(false, "unknown touch cue '" << object << "' (tap:thumb_inner ... tap:paddle_outer)");
  }
  return -1;
}

std::vector<double> object_features(const std::string& object) {
  if (object == "none" || object.empty() || touch_cue_channel(object) >= 0) return {0, 0, 0, 0};
  if (object == "red_ball") return {0.9, 0.1, 0.1, 0.5};
  if (object == "green_tube") return {0.1, 0.9, 0.8, 0.4};
  if (object == "yellow_block") return {0.8, 0.8, 0.3, 0.45};
  if (object == "purple_cube") return {0.6, 0.1, 0.1, 0.4};
  COG_REQUIRE(false, "unknown object '" << object
                                        << "' (red_ball, green_tube, yellow_block, purple_cube, tap:<channel>, none)");
  return {};
}

void validate_place(const scenario::Place& p, const std::string& where) {
  if (p.in_reach()) return;
  COG_REQUIRE(std::isfinite(p.pan()) && std::fabs(p.pan()) <= M_PI, where << ": place pan must be in [-pi, pi] rad");
  COG_REQUIRE(std::isfinite(p.tilt()) && std::fabs(p.tilt()) <= M_PI / 2, where << ": place tilt must be in [-pi/2, pi/2] rad");
  COG_REQUIRE(std::isfinite(p.distance_m()) && p.distance_m() >= 0.1 && p.distance_m() <= 3,
              where << ": place distance_m must be in [0.1, 3] m, got " << p.distance_m());
  // head_center's frame: x forward, y left, z up; the right shoulder at rest (cog.xml).
  const double d = p.distance_m(), x = d * std::cos(p.tilt()) * std::cos(p.pan()),
               y = d * std::cos(p.tilt()) * std::sin(p.pan()), z = d * std::sin(p.tilt());
  const double from_shoulder = std::sqrt(std::pow(x + 0.10, 2) + std::pow(y + 0.22, 2) + std::pow(z + 0.22, 2));
  COG_REQUIRE(from_shoulder <= kArmReachM, where << ": place (pan " << p.pan() << ", tilt " << p.tilt() << ", "
                                                 << d << " m) is out of the right arm's reach (" << from_shoulder
                                                 << " m from the shoulder, reach " << kArmReachM << " m)");
}

void validate(const Scenario& s) {
  COG_REQUIRE(!s.name().empty(), "scenario: needs a name");
  for (const auto& g : groups_of(s)) COG_REQUIRE(g == "arm" || g == "hand", "scenario: unknown group '" << g << "' (arm, hand)");
  for (const auto& st : s.stimuli())
    COG_REQUIRE(st == "visual" || st == "tactile", "scenario: unknown stimulus '" << st << "' (visual, tactile)");
  COG_REQUIRE(s.age_rate() >= 0, "scenario: age_rate must be >= 0");
  COG_REQUIRE(s.body().empty() || s.body() == kCogBody || s.body() == kKinematicBody,
              "scenario: unknown body '" << s.body() << "' (cog, kinematic)");
  for (const auto* m : {&s.params(), &s.fast_params(), &s.cog_params()})
    for (const auto& [k, v] : *m) {
      const auto dot = k.find('.');
      bool known = false;
      for (const char* mod : kModules) known = known || k.substr(0, dot) == mod;
      COG_REQUIRE(dot != std::string::npos && known, "scenario: parameter '" << k << "' is not <module>.<param> of a known module");
    }
  COG_REQUIRE(s.phases_size() > 0, "scenario: needs at least one phase");
  std::set<std::string> phases;
  for (const auto& p : s.phases()) {
    const std::string where = "phase '" + p.name() + "'";
    COG_REQUIRE(!p.name().empty() && phases.insert(p.name()).second, "scenario: phases need distinct names ('" << p.name() << "')");
    COG_REQUIRE(p.duration_s() > 0 && p.fast_duration_s() >= 0, where << ": duration_s must be > 0");
    COG_REQUIRE(!p.has_mover_rate_scale() || (p.mover_rate_scale() >= 0 && p.mover_rate_scale() <= 1),
                where << ": mover_rate_scale must be in [0, 1]");
    if (!p.until().empty()) {
      const auto& u = p.until();
      COG_REQUIRE(u == "mover_modellers_done" || u.find(">=") != std::string::npos, where << ": unknown until '" << u << "'");
    }
    for (const auto& r : p.rules()) {
      if (r.has_reward_at_posture()) {
        validate_posture(r.reward_at_posture().posture(), where);
        if (r.reward_at_posture().has_posture_end()) validate_posture(r.reward_at_posture().posture_end(), where);
        if (!r.reward_at_posture().only_after().empty()) object_features(r.reward_at_posture().only_after());
        COG_REQUIRE(r.reward_at_posture().dwell_s() >= 0 && std::isfinite(r.reward_at_posture().dwell_s()),
                    where << ": dwell_s must be >= 0");
      } else if (r.has_guide()) {
        validate_posture(r.guide().posture(), where);
        if (r.guide().has_posture_end()) validate_posture(r.guide().posture_end(), where);
        if (!r.guide().only_after().empty()) object_features(r.guide().only_after());
        COG_REQUIRE((r.guide().only_after().empty() && !r.guide().ended_near()) || r.guide().after_action(),
                    where << ": only_after and ended_near need after_action");
        COG_REQUIRE(std::isfinite(r.guide().stretch_rad()) && r.guide().stretch_rad() >= 0, where << ": stretch_rad must be >= 0");
        COG_REQUIRE(r.guide().stretch_rad() == 0 || (r.guide().after_action() && r.guide().has_posture_end()),
                    where << ": stretch_rad needs after_action and posture_end");
      } else if (r.has_present()) {
        object_features(r.present().object());
        if (r.present().has_place()) {
          COG_REQUIRE(touch_cue_channel(r.present().object()) < 0, where << ": a touch cue has no place");
          validate_place(r.present().place(), where);
        }
        COG_REQUIRE(r.present().when() != scenario::PresentObject::PERIODIC || r.present().period_s() > 0,
                    where << ": a periodic presentation needs period_s > 0");
      } else if (r.has_periodic_touch()) {
        COG_REQUIRE(r.periodic_touch().period_s() > 0, where << ": periodic_touch needs period_s > 0");
        COG_REQUIRE(r.periodic_touch().touch().channel() < 6, where << ": tactile channels are 0..5");
      } else {
        COG_REQUIRE(false, where << ": an empty rule");
      }
    }
  }
  std::set<std::string> names, follows;
  for (const auto& m : s.measurements()) {
    COG_REQUIRE(!m.name().empty() && names.insert(m.name()).second, "scenario: measurements need distinct names ('" << m.name() << "')");
    COG_REQUIRE(m.phase().empty() || phases.count(m.phase()), "measurement " << m.name() << ": unknown phase '" << m.phase() << "'");
    if (m.has_follows()) {
      validate_posture(m.follows().posture(), "measurement " + m.name());
      follows.insert(m.name());
    } else if (m.has_spontaneous()) validate_posture(m.spontaneous().posture(), "measurement " + m.name());
    else if (m.has_actors_near()) validate_posture(m.actors_near().posture(), "measurement " + m.name());
    else if (m.has_count()) {
      static const std::set<std::string> ok{"rewards", "presentations", "controllers", "actors", "triggers",
                                            "trigger_firings", "mover_models", "mover_precision", "mover_recall",
                                            "transformers"};
      COG_REQUIRE(ok.count(m.count().what()), "measurement " << m.name() << ": unknown count '" << m.count().what() << "'");
    } else if (m.has_mover_r2()) {
      COG_REQUIRE(m.mover_r2().state() == "arm" || m.mover_r2().state() == "hand", "measurement " << m.name() << ": state arm or hand");
    } else if (m.has_pooled()) {
      COG_REQUIRE(m.pooled().of_size() > 0, "measurement " << m.name() << ": pooled needs of");
      for (const auto& o : m.pooled().of())
        COG_REQUIRE(follows.count(o), "measurement " << m.name() << ": pooled's '" << o
                                                       << "' is not a follows measurement named before it");
    } else if (m.has_reach()) {
      object_features(m.reach().object());
      COG_REQUIRE(!m.reach().object().empty() && m.reach().object() != "none" && touch_cue_channel(m.reach().object()) < 0,
                  "measurement " << m.name() << ": reach needs a toy");
      COG_REQUIRE(std::isfinite(m.reach().within_m()) && m.reach().within_m() >= 0,
                  "measurement " << m.name() << ": within_m must be >= 0");
    } else if (!m.has_goal_shift() && !m.has_onsets()) {
      COG_REQUIRE(false, "measurement " << m.name() << ": no kind");
    }
  }
}

Scenario for_body(const Scenario& s, const std::string& body) {
  Scenario out = s;
  if (body == kCogBody) use_cog_joints(out);
  return out;
}

Scenario parse_scenario(const std::string& text, const std::string& origin) {
  Scenario s;
  struct Collector : google::protobuf::io::ErrorCollector {
    std::string first;
    void AddError(int line, int col, const std::string& m) override {
      if (first.empty()) first = "line " + std::to_string(line + 1) + ":" + std::to_string(col + 1) + ": " + m;
    }
  } errors;
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  COG_REQUIRE(parser.ParseFromString(text, &s), origin << ": " << errors.first);
  try {
    validate(s);
  } catch (const InputError& e) {
    COG_REQUIRE(false, origin << ": " << e.what());
  }
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream f(path);
  COG_REQUIRE(f, "cannot read scenario " << path);
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_scenario(ss.str(), path);
}

std::string scenarios_dir() {
  if (const char* d = std::getenv("COG_SOURCE_DIR")) return std::string(d) + "/scenarios";
  return COG_SCENARIOS_DIR;
}

std::string body_kind(const Scenario& s, const std::string& asked) {
  if (!asked.empty()) return asked;
  return s.body().empty() ? kCogBody : s.body();
}

double phase_duration(const scenario::Phase& p, bool fast) {
  return fast && p.fast_duration_s() > 0 ? p.fast_duration_s() : p.duration_s();
}

double total_duration(const Scenario& s, bool fast) {
  double total = 0;
  for (const auto& p : s.phases()) total += phase_duration(p, fast);
  return total;
}

}  // namespace cog::pamet
