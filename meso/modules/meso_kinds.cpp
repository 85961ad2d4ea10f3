#include "meso/modules/meso_kinds.hpp"

#include "meso/cog_body.hpp"
#include "meso/modules/joint_input.hpp"

namespace cog::meso {

actors::ModuleKind msprings_kind();  // msprings_module.cpp
actors::ModuleKind jlimits_kind();   // jlimits_module.cpp

void register_meso_kinds(actors::KindRegistry& reg) {
  reg.add(msprings_kind());
  reg.add(jlimits_kind());
}

std::vector<std::string> joint_labels() { return {cog_joint_names().begin(), cog_joint_names().end()}; }
std::vector<std::string> pot_labels() {
  auto l = joint_labels();
  l.resize(kPotJoints);
  return l;
}
std::vector<std::string> torso_labels() {
  auto l = joint_labels();
  return {l.begin() + kPotJoints, l.end()};
}
std::vector<std::string> muscle_labels() { return {cog_muscle_names().begin(), cog_muscle_names().end()}; }

}  // namespace cog::meso
