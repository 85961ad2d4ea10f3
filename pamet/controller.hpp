#pragma once
// Controller (thesis §5.3.2): multiplexes the movers whose models share a state space.
// Given a commanded state velocity V it activates the single mover whose model velocity
// V_m has the largest cosine with V, with activation V·V_m/|V_m|².
#include <cstddef>
#include <string>
#include <vector>

#include "pamet/mover_modeller.hpp"

namespace cog::pamet {

/// Partitions mover models into groups of overlapping influence: two models are in the
/// same group when they are on the same state and their claimed axes intersect
/// (transitively). Returns groups of indices into `models`, each sorted, ordered by
/// their first index.
std::vector<std::vector<std::size_t>> group_mover_models(const std::vector<MoverModel>& models);

/// Constants of one controller.
struct ControllerParams {
  std::string state;               // the controlled state parameter
  std::vector<MoverModel> models;  // its movers' models (same state, same dimension)
  std::vector<bool> axes;          // union of the models' claimed axes (controllable axes)
  bool bidirectional = true;       // movers take signed activation: compare |cos| (see notes)
  double min_speed = 1e-9;         // |V| below this: no mover is activated (state units/s)
};
/// Builds a controller over a group of models (throws cog::InputError when empty, on
/// different states or dimensions, or on an invalid model).
ControllerParams make_controller(const std::vector<MoverModel>& models);

/// The controller's decision for one velocity command.
struct ControllerChoice {
  int mover = -1;           // index into params.models, −1 when nothing is sent
  double activation = 0.0;  // V·V_m/|V_m|² (dimensionless)
  double cosine = 0.0;      // cos(V, V_m) of the chosen mover
};

/// Chooses the mover for commanded velocity V (state units/s, full state dimension;
/// components off the controlled axes are ignored). With bidirectional, the arg max is
/// over |cos| and the activation may be negative; otherwise over signed cos, and a best
/// cosine <= 0 sends nothing. Throws InputError on a size mismatch or NaN.
ControllerChoice control(const ControllerParams& p, const std::vector<double>& v);

}  // namespace cog::pamet
