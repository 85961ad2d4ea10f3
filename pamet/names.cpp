#include "pamet/names.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace cog::pamet {

std::string mover_modeller_description(const std::string& mover, const std::string& state) {
  return "mover-modeller " + mover + " on " + state;
}

std::string controller_description(const std::string& state, std::string movers_csv) {
  std::vector<std::string> ids;
  std::stringstream ss(movers_csv);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) ids.push_back(item);
  std::sort(ids.begin(), ids.end());
  std::string joined;
  for (std::size_t i = 0; i < ids.size(); ++i) joined += (i ? "," : "") + ids[i];
  return "controller " + state + " of " + joined;
}

std::string action_description(const std::string& kind, const std::string& state, const std::string& goal_state,
                               unsigned model_id) {
  return kind + " " + state + (goal_state.empty() ? "" : " " + goal_state) + " #" + std::to_string(model_id);
}

std::string trigger_description(const std::string& stimulus, const std::string& actor, unsigned model_id) {
  return "trigger " + stimulus + " -> " + actor + " #" + std::to_string(model_id);
}

std::string transform_modeller_description(const std::string& x, const std::string& y) {
  return "transform-modeller " + x + " -> " + y;
}

std::string transformer_description(const std::string& x, const std::string& y) { return "transformer " + x + " -> " + y; }

}  // namespace cog::pamet
