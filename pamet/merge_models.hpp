#pragma once
// The refinement rule shared by the action and trigger modellers (§6.2, §6.3): a new
// model merges into its nearest registered model when their distance (on the axes both
// claim) is below merge_sigma; otherwise it is registered under a fresh id.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/check.hpp"
#include "pamet/action_model.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

/// Distance of two Gaussians (each over its own claimed axes of the same full state, in
/// axis order) on the axes both claim: sqrt(Σ Δμ²/((σ_a²+σ_b²)/2)) in units of the
/// averaged σ; +inf when the full dimensions differ or no axis is claimed by both. An axis
/// only one model claims is one the other's reward did not depend on, so it does not
/// count against their similarity (§6.2: models "compared by their p(s|T)").
inline double shared_axes_distance(const std::vector<bool>& axes_a, const DiagGaussian& a,
                                   const std::vector<bool>& axes_b, const DiagGaussian& b) {
  if (axes_a.size() != axes_b.size()) return std::numeric_limits<double>::infinity();
  double d2 = 0;
  std::size_t ia = 0, ib = 0, shared = 0;
  for (std::size_t k = 0; k < axes_a.size(); ++k) {
    if (axes_a[k] && axes_b[k]) {
      const double dm = a.mean[ia] - b.mean[ib];
      d2 += dm * dm / (0.5 * (a.var[ia] + b.var[ib]));
      ++shared;
    }
    ia += axes_a[k] ? 1 : 0;
    ib += axes_b[k] ? 1 : 0;
  }
  return shared ? std::sqrt(d2) : std::numeric_limits<double>::infinity();
}

/// Blends model b (axes, per-axis CDF areas, Gaussians gb[i] over its claimed axes) into
/// model a (§6.2, §6.3: "averaging their parameters"): the areas are averaged and an axis
/// stays claimed when its averaged area is above area_threshold (the relevance test on
/// the blend; axes both claim always stay). On an axis both claim the means and variances
/// are averaged; on an axis one claims, that model's values are kept. Needs an axis both claim.
template <std::size_t N>
void merge_on_axes(std::vector<bool>& axes_a, std::vector<double>& area_a, std::array<DiagGaussian*, N> ga,
                   const std::vector<bool>& axes_b, const std::vector<double>& area_b,
                   std::array<const DiagGaussian*, N> gb, double area_threshold) {
  COG_REQUIRE(axes_a.size() == axes_b.size() && area_a.size() == area_b.size() && area_a.size() == axes_a.size(),
              "merge: models are not comparable");
  std::vector<bool> axes(axes_a.size(), false);
  std::array<DiagGaussian, N> out{};
  std::size_t ia = 0, ib = 0, shared = 0;
  for (std::size_t k = 0; k < axes_a.size(); ++k) {
    const double area = 0.5 * (area_a[k] + area_b[k]);
    const bool both = axes_a[k] && axes_b[k];
    shared += both ? 1 : 0;
    if (both || ((axes_a[k] || axes_b[k]) && area > area_threshold)) {
      axes[k] = true;
      for (std::size_t g = 0; g < N; ++g) {
        const double m = both ? 0.5 * (ga[g]->mean[ia] + gb[g]->mean[ib]) : axes_a[k] ? ga[g]->mean[ia] : gb[g]->mean[ib];
        const double v = both ? 0.5 * (ga[g]->var[ia] + gb[g]->var[ib]) : axes_a[k] ? ga[g]->var[ia] : gb[g]->var[ib];
        out[g].mean.push_back(m);
        out[g].var.push_back(v);
      }
    }
    area_a[k] = area;
    ia += axes_a[k] ? 1 : 0;
    ib += axes_b[k] ? 1 : 0;
  }
  COG_REQUIRE(shared > 0, "merge: the models claim no axis in common");
  axes_a = axes;
  for (std::size_t g = 0; g < N; ++g) *ga[g] = std::move(out[g]);
}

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
