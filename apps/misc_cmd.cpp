#include <iostream>

#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"

namespace cog::apps {

int cmd_kinds(int argc, char** argv) {
  Args args(argc, argv, 2, "kinds");
  actors::KindRegistry kinds;
  register_all_kinds(kinds);
  for (const auto& n : kinds.names()) std::cout << n << "  " << kinds.get(n).description << "\n";
  return 0;
}

}  // namespace cog::apps
