#include "actors/generic_kinds.hpp"
#include "apps/commands.hpp"

namespace cog::apps {

void register_all_kinds(actors::KindRegistry& reg) { actors::register_generic_kinds(reg); }

}  // namespace cog::apps
