// `cog experiment NAME [--seed S] [--json] [--out DIR] [--fast] [--body cog|kinematic] [--db DIR] [--progress]`
#include <cstdlib>
#include <iostream>

#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"
#include "common/experiment.hpp"

namespace cog::apps {
namespace {
void print_metrics(const nlohmann::json& j, const std::string& prefix = "") {
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it->is_object()) {
      print_metrics(*it, prefix + it.key() + ".");
    } else {
      std::cout << "  " << prefix << it.key() << ": " << it->dump() << "\n";
    }
  }
}
}  // namespace

int cmd_experiment(int argc, char** argv) {
  Args args(argc, argv, 2, "experiment");
  ExperimentRegistry reg;
  register_all_experiments(reg);
  if (args.flag("list") || args.positional().empty()) {
    for (const auto& n : reg.names()) std::cout << n << "  " << reg.get(n).description << "\n";
    return args.positional().empty() && !args.flag("list") ? 2 : 0;
  }
  COG_REQUIRE(args.positional().size() == 1, "usage: cog experiment NAME [--seed S] [--json] [--out DIR] [--fast] [--body cog|kinematic] [--db DIR] [--progress]");
  const auto& e = reg.get(args.positional()[0]);
  ExperimentContext ctx;
  ctx.seed = static_cast<std::uint64_t>(args.get_int("seed", 1));
  const char* bin = std::getenv("COG_BINARY_DIR");
  ctx.out_dir = args.get("out", std::string(bin ? bin : "build") + "/experiments");
  ctx.fast = args.flag("fast");
  ctx.body = args.get("body", "");
  ctx.db = args.get("db", "");
  if (args.flag("progress")) ctx.progress = &std::cerr;  // the scenario experiments' progress lines
  const auto metrics = e.run(ctx);
  if (args.flag("json")) {
    std::cout << metrics.dump(2) << std::endl;
  } else {
    std::cout << e.name << " (seed " << ctx.seed << ")\n";
    print_metrics(metrics);
  }
  return 0;
}

}  // namespace cog::apps
