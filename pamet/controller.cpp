#include "pamet/controller.hpp"

#include <cmath>
#include <numeric>

#include "common/check.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

std::vector<std::vector<std::size_t>> group_mover_models(const std::vector<MoverModel>& models) {
  const std::size_t n = models.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i) {
    validate(models[i]);
    for (std::size_t j = 0; j < i; ++j) {
      if (models[i].state != models[j].state) continue;
      const std::size_t d = std::min(models[i].axes.size(), models[j].axes.size());
      bool overlap = false;
      for (std::size_t k = 0; k < d && !overlap; ++k) overlap = models[i].axes[k] && models[j].axes[k];
      if (overlap) parent[find(i)] = find(j);
    }
  }
  std::vector<std::vector<std::size_t>> groups;
  std::vector<int> slot(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = find(i);
    if (slot[r] < 0) {
      slot[r] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(slot[r])].push_back(i);
  }
  return groups;
}

ControllerParams make_controller(const std::vector<MoverModel>& models) {
  COG_REQUIRE(!models.empty(), "controller: no mover models");
  ControllerParams p;
  p.state = models.front().state;
  const std::size_t d = models.front().m.size();
  p.axes.assign(d, false);
  for (const auto& m : models) {
    validate(m);
    COG_REQUIRE(m.state == p.state, "controller: models on different states '" << m.state << "' and '" << p.state << "'");
    COG_REQUIRE(m.m.size() == d, "controller: models of different dimensions");
    for (std::size_t k = 0; k < d; ++k) p.axes[k] = p.axes[k] || m.axes[k];
  }
  p.models = models;
  return p;
}

ControllerChoice control(const ControllerParams& p, const std::vector<double>& v) {
  COG_REQUIRE(!p.models.empty(), "controller: no models");
  COG_REQUIRE(v.size() == p.axes.size(), "controller: velocity has " << v.size() << " axes, state has " << p.axes.size());
  require_finite(v, "controller velocity");
  std::vector<double> vc(v.size(), 0.0);
  double vn2 = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (p.axes[k]) { vc[k] = v[k]; vn2 += v[k] * v[k]; }
  ControllerChoice best;
  if (std::sqrt(vn2) < p.min_speed) return best;
  double best_score = -2.0;
  for (std::size_t i = 0; i < p.models.size(); ++i) {
    const auto& m = p.models[i].m;
    double dot = 0, mn2 = 0;
    for (std::size_t k = 0; k < m.size(); ++k) {
      dot += vc[k] * m[k];
      mn2 += m[k] * m[k];
    }
    if (mn2 <= 0) continue;
    const double cosine = dot / std::sqrt(vn2 * mn2);
    const double score = p.bidirectional ? std::fabs(cosine) : cosine;
    if (score > best_score) {
      best_score = score;
      best.mover = static_cast<int>(i);
      best.activation = dot / mn2;
      best.cosine = cosine;
    }
  }
  if (best.mover >= 0 && !p.bidirectional && best.cosine <= 0) return ControllerChoice{};
  return best;
}

}  // namespace cog::pamet
