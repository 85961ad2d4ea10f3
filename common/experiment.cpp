#include "common/experiment.hpp"

#include "common/check.hpp"

namespace cog {

void ExperimentRegistry::add(Experiment e) {
  COG_CHECK(!items_.count(e.name), "experiment registered twice: " << e.name);
  COG_CHECK(static_cast<bool>(e.run), "experiment without a run function: " << e.name);
  auto name = e.name;
  items_.emplace(std::move(name), std::move(e));
}

const Experiment& ExperimentRegistry::get(const std::string& name) const {
  auto it = items_.find(name);
  if (it != items_.end()) return it->second;
  std::string known;
  for (auto& [k, v] : items_) known += (known.empty() ? "" : ", ") + k;
  throw InputError("unknown experiment '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
}

std::vector<std::string> ExperimentRegistry::names() const {
  std::vector<std::string> out;
  for (auto& [k, v] : items_) out.push_back(k);
  return out;
}

}  // namespace cog
