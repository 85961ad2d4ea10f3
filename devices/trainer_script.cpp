#include "devices/trainer_script.hpp"

#include <string>

#include "common/check.hpp"

namespace cog::devices {
namespace {

using nlohmann::json;

double number(const json& a, const char* key, std::size_t i) {
  COG_REQUIRE(a.contains(key) && a[key].is_number(), "trainer script action " << i << ": '" << key << "' must be a number");
  return a[key].get<double>();
}

std::string text(const json& a, const char* key, std::size_t i) {
  COG_REQUIRE(a.contains(key) && a[key].is_string(), "trainer script action " << i << ": '" << key << "' must be a string");
  return a[key].get<std::string>();
}

void apply_one(Trainer& tr, const CogSim& sim, const json& a, std::size_t i) {
  COG_REQUIRE(a.is_object(), "trainer script action " << i << " is not an object");
  const std::string type = text(a, "type", i);
  if (type == "squeeze" && a.contains("thumb_channel")) {
    squeeze(tr, sim, text(a, "channel", i), text(a, "thumb_channel", i), number(a, "t", i), number(a, "force", i),
            number(a, "duration", i));
  } else if (type == "squeeze") {
    squeeze(tr, sim, text(a, "channel", i), number(a, "t", i), number(a, "force", i), number(a, "duration", i));
  } else if (type == "tap") {
    tap(tr, sim, text(a, "channel", i), number(a, "t", i), number(a, "force", i));
  } else if (type == "grab_arm") {
    COG_REQUIRE(a.contains("posture") && a["posture"].is_array() && a["posture"].size() == 6,
                "trainer script action " << i << ": 'posture' must be an array of 6 angles");
    std::array<double, 6> posture{};
    for (std::size_t j = 0; j < 6; ++j) {
      COG_REQUIRE(a["posture"][j].is_number(), "trainer script action " << i << ": posture[" << j << "] is not a number");
      posture[j] = a["posture"][j].get<double>();
    }
    grab_arm(tr, sim, text(a, "arm", i), number(a, "t", i), posture, number(a, "move", i), number(a, "hold", i));
  } else if (type == "present") {
    present_object(tr, sim, text(a, "object", i), number(a, "t", i), number(a, "pan", i), number(a, "tilt", i),
                   number(a, "distance", i), number(a, "move", i), number(a, "hold", i));
  } else if (type == "walk") {
    COG_REQUIRE(a.contains("path") && a["path"].is_array(), "trainer script action " << i << ": 'path' must be an array");
    std::vector<PersonWaypoint> path;
    for (const auto& w : a["path"]) {
      COG_REQUIRE(w.is_array() && w.size() == 3 && w[0].is_number() && w[1].is_number() && w[2].is_number(),
                  "trainer script action " << i << ": each path point must be [t, x, y]");
      path.push_back({w[0].get<double>(), w[1].get<double>(), w[2].get<double>()});
    }
    walk_person(tr, path);
  } else {
    COG_REQUIRE(false, "trainer script action " << i << ": unknown type '" << type
                                                << "' (squeeze, tap, grab_arm, present, walk)");
  }
}

}  // namespace

std::size_t apply_trainer_script(Trainer& tr, const CogSim& sim, const json& script) {
  COG_REQUIRE(script.is_object() && script.contains("actions") && script["actions"].is_array(),
              "trainer script must be an object with an 'actions' array");
  const auto touches = tr.touches;
  const auto grabs = tr.grabs;
  const auto presents = tr.presents;
  const auto walk = tr.walk;
  std::size_t i = 0;
  try {
    for (; i < script["actions"].size(); ++i) apply_one(tr, sim, script["actions"][i], i);
  } catch (const InputError& e) {
    tr.touches = touches;
    tr.grabs = grabs;
    tr.presents = presents;
    tr.walk = walk;
    throw InputError(std::string(e.what()) + (std::string(e.what()).find("action") == std::string::npos
                                                  ? " (trainer script action " + std::to_string(i) + ")"
                                                  : ""));
  }
  return i;
}

}  // namespace cog::devices
