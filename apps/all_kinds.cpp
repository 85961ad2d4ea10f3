// The one place that knows every subsystem's module kinds and experiments.
#include "actors/generic_kinds.hpp"
#include "apps/commands.hpp"
#include "devices/modules/devices_kinds.hpp"
#include "meso/experiments.hpp"
#include "pamet/modules/kinds.hpp"
#include "pamet/transform_noise.hpp"
#include "scenarios/experiments.hpp"
#include "scenarios/trainer_module.hpp"
#include "perception/modules/perception_kinds.hpp"
#include "perception/rendered_experiments.hpp"

namespace cog::apps {

void register_all_kinds(actors::KindRegistry& reg) {
  actors::register_generic_kinds(reg);
  perception::register_perception_kinds(reg);
  devices::register_body_kinds(reg);
  pamet::register_pamet_kinds(reg);
  pamet::register_trainer_kind(reg);
}

void register_all_experiments(ExperimentRegistry& reg) {
  register_meso_experiments(reg);
  perception::register_perception_experiments(reg);
  pamet::register_pamet_experiments(reg);
  pamet::register_transform_experiments(reg);
}

}  // namespace cog::apps
