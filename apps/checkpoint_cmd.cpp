// `cog checkpoint ls|rm ID [--db DIR]`: the checkpoints in a store (default build/sok-db).
#include <iomanip>
#include <iostream>

#include "actors/checkpointing.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "apps/sok_json.hpp"
#include "common/check.hpp"
#include "persistence/checkpoint_store.hpp"

namespace cog::apps {

int cmd_checkpoint(int argc, char** argv) {
  Args args(argc, argv, 2, "checkpoint");
  const auto& pos = args.positional();
  COG_REQUIRE(!pos.empty() && (pos[0] == "ls" || pos[0] == "rm"), "usage: cog checkpoint ls|rm ID [--db DIR]");
  const std::string db = args.get("db", actors::kDefaultDbDir);
  persistence::OpenOptions oo;
  oo.create_if_missing = false;
  if (pos[0] == "ls") {
    COG_REQUIRE(pos.size() == 1, "usage: cog checkpoint ls [--db DIR]");
    oo.read_only = true;
    auto store = persistence::CheckpointStore::open(db, oo);
    for (const auto& m : store.list()) std::cout << checkpoint_line(m) << "\n";
    return 0;
  }
  COG_REQUIRE(pos.size() == 2, "usage: cog checkpoint rm ID [--db DIR]");
  std::uint64_t id = 0;
  try {
    std::size_t used = 0;
    id = std::stoull(pos[1], &used);
    COG_REQUIRE(used == pos[1].size() && id > 0, "");
  } catch (const std::exception&) {
    throw InputError("checkpoint id must be a number >= 1, got '" + pos[1] + "'");
  }
  auto store = persistence::CheckpointStore::open(db, oo);
  store.remove(id);
  std::cout << "removed checkpoint " << id << " from " << db << "\n";
  return 0;
}

}  // namespace cog::apps
