#include "pamet/modules/kinds.hpp"

#include "pamet/modules/kinds_util.hpp"

namespace cog::pamet {

void register_pamet_kinds(actors::KindRegistry& reg) {
  register_mover_kinds(reg);
  register_controller_kinds(reg);
  register_action_kinds(reg);
  register_trigger_kinds(reg);
  register_body_and_emotion_kinds(reg);
  register_transform_kinds(reg);
}

}  // namespace cog::pamet
