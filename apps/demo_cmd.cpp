#include <iostream>

#include "apps/commands.hpp"

namespace cog::apps {

int cmd_demo(int argc, char** argv) { return 0; }

}  // namespace cog::apps
