// `cog sim`: the example network in deterministic virtual time.
#include <cstdio>
#include <iostream>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"

namespace cog::apps {

int cmd_sim(int argc, char** argv) {
  Args args(argc, argv, 2, "sim");
  COG_REQUIRE(args.positional().empty(), "cog sim takes no positional arguments");
  actors::KindRegistry kinds;
  register_all_kinds(kinds);
  actors::RuntimeOptions opts;
  opts.node_name = "sim";
  opts.seed = static_cast<std::uint64_t>(args.get_int("seed", 1));
  opts.deterministic = true;
  opts.digest = true;
  const double duration = parse_duration_s(args.get("duration", "10s"));
  actors::Runtime rt(opts, kinds);
  rt.build(actors::example_network_modules(), actors::example_network_connections());
  rt.advance(duration);
  std::printf("simulated %.3f s, %llu messages delivered\n", rt.now(),
              static_cast<unsigned long long>(rt.digest().count()));
  if (args.flag("digest")) std::printf("digest: %016llx\n", static_cast<unsigned long long>(rt.digest().value()));
  return 0;
}

}  // namespace cog::apps
