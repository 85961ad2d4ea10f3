#pragma once
// The `cog` subcommands. Each returns the process exit code; errors are thrown as
// cog::InputError and printed by main as one line on stderr.
#include "actors/module_kind.hpp"
#include "common/experiment.hpp"

namespace cog::apps {

/// Every module kind cog knows (generic, meso, perception, devices, pamet).
void register_all_kinds(actors::KindRegistry& reg);
/// Every experiment cog can run.
void register_all_experiments(ExperimentRegistry& reg);

int cmd_node(int argc, char** argv);
int cmd_sok(int argc, char** argv);
int cmd_checkpoint(int argc, char** argv);
int cmd_boot(int argc, char** argv);
int cmd_cluster(int argc, char** argv);
int cmd_sim(int argc, char** argv);
int cmd_kinds(int argc, char** argv);
int cmd_experiment(int argc, char** argv);
int cmd_demo(int argc, char** argv);
int cmd_scenario(int argc, char** argv);
int cmd_life(int argc, char** argv);

}  // namespace cog::apps
