#pragma once
// A lesson's HTML report: its measurements, the arm's joints over robot time with the
// phases, the figures of what was learned (Fig. 7-4 mover fits, Fig. 7-7 action models,
// Fig. 7-11 trigger densities) and the learning events.
#include <string>

#include <nlohmann/json.hpp>

#include "pamet/modules/registry.hpp"
#include "scenarios/scenario.pb.h"

namespace cog::pamet {

/// Writes the report of a lesson's `result` (Lesson::result) to path, its figures to
/// <path stem>_figures/; `reg` is the registry read from sok space at the end. Throws
/// cog::InputError when a file cannot be written.
void write_report(const scenario::Scenario& s, const ModelRegistry& reg, const nlohmann::json& result,
                  const std::string& path);

}  // namespace cog::pamet
