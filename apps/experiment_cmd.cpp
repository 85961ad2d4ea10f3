#include <iostream>

#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"

namespace cog::apps {

int cmd_experiment(int argc, char** argv) {
  Args args(argc, argv, 2, {"json", "list"}, {"seed", "out"});
  throw InputError("no experiments are registered yet");
}

}  // namespace cog::apps
