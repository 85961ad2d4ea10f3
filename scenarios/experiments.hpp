#pragma once
// Chapter 7's experiments as `cog experiment NAME`, each backed by scenarios/NAME.textproto
// (fast variant: the file's fast_duration_s / fast_params): movers (§7.1), pointing (§7.2),
// postures (§7.3), visual-triggers (§7.2-7.3), shaping (§7.3, Fig. 7-20).
#include "common/experiment.hpp"

namespace cog::pamet {

/// Registers the five experiments.
void register_pamet_experiments(ExperimentRegistry& reg);

}  // namespace cog::pamet
