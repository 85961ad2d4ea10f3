#pragma once
// The refinement rule shared by the action and trigger modellers (§6.2, §6.3): a new
// model merges into its nearest registered model when their distance is below
// merge_sigma; otherwise it is registered under a fresh id.
#include <cstdint>
#include <limits>
#include <vector>

#include "common/check.hpp"
#include "pamet/action_model.hpp"

namespace cog::pamet {

/// `distance(a, b)` and `merge(into, from)` are the model kind's own; ids and models
/// stay in step. Returns what happened (merged into index/id, or the new index/id).
template <class Model, class Distance, class Merge>
MergeDecision merge_or_register(std::vector<Model>& models, std::vector<std::uint32_t>& ids,
                                std::uint32_t& next_id, const Model& m, double merge_sigma, Distance distance,
                                Merge merge) {
  COG_CHECK(models.size() == ids.size(), "modeller: ids out of step with models");
  double best = std::numeric_limits<double>::infinity();
  std::size_t bi = 0;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const double d = distance(models[i], m);
    if (d < best) {
      best = d;
      bi = i;
    }
  }
  MergeDecision dec;
  if (best < merge_sigma) {
    merge(models[bi], m);
    dec.merged = true;
    dec.index = bi;
    dec.id = ids[bi];
    return dec;
  }
  models.push_back(m);
  ids.push_back(next_id++);
  dec.index = models.size() - 1;
  dec.id = ids.back();
  return dec;
}

}  // namespace cog::pamet
