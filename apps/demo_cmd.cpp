// `cog demo`: the main job. Runs the chapter-7 curriculum when pamet registers it (the
// experiment "curriculum"); before that, it boots a node with the example network in
// virtual time, prints sok space, and runs the meso reproductions.
#include <chrono>
#include <cstdlib>
#include <iostream>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"

namespace cog::apps {
namespace {

void print_sok_space(const msg::ControlReply& ls) {
  for (const auto& m : ls.modules()) {
    std::cout << "  " << m.spec().name() << "  kind=" << m.spec().kind() << "  state=" << m.state()
              << "  restarts=" << m.restarts();
    if (!m.status().empty()) std::cout << "  " << m.status();
    std::cout << "\n";
  }
}

int example_demo(std::uint64_t seed) {
  actors::KindRegistry kinds;
  register_all_kinds(kinds);
  actors::RuntimeOptions opts;
  opts.node_name = "demo";
  opts.seed = seed;
  opts.deterministic = true;
  opts.digest = true;
  actors::Runtime rt(opts, kinds);
  rt.build(actors::example_network_modules(), actors::example_network_connections());
  rt.advance(10.0);
  std::cout << "sok space after 10 robot-seconds (" << rt.digest().count() << " messages, digest "
            << std::hex << rt.digest().value() << std::dec << "):\n";
  print_sok_space(rt.ls());
  return 0;
}

}  // namespace

int cmd_demo(int argc, char** argv) {
  Args args(argc, argv, 2, {"json"}, {"seed", "out"});
  const auto seed = static_cast<std::uint64_t>(args.get_int("seed", 1));
  const auto t0 = std::chrono::steady_clock::now();  // the demo's wall time, for the summary only
  ExperimentRegistry reg;
  register_all_experiments(reg);
  const char* bin = std::getenv("COG_BINARY_DIR");
  ExperimentContext ctx;
  ctx.seed = seed;
  ctx.out_dir = args.get("out", std::string(bin ? bin : "build") + "/experiments");
  const auto names = reg.names();
  if (std::find(names.begin(), names.end(), "curriculum") != names.end()) {
    const auto j = reg.get("curriculum").run(ctx);
    std::cout << j.dump(2) << "\n";
  } else {
    example_demo(seed);
    std::cout << "\nthesis reproductions:\n";
    for (const auto& n : names) {
      const auto j = reg.get(n).run(ctx);
      std::cout << "  " << n << ": " << j.dump() << "\n";
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "demo finished in " << wall << " s wall time; figures under " << ctx.out_dir << "\n";
  return 0;
}

}  // namespace cog::apps
