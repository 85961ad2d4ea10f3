#include <gtest/gtest.h>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"

namespace cog::actors {
namespace {

TEST(Runtime, SpawnsAndLists) {
  KindRegistry kinds;
  register_generic_kinds(kinds);
  Runtime rt({.node_name = "n", .seed = 1, .deterministic = true}, kinds);
  auto r = rt.spawn("signal", "src", {{"dim", "2"}});
  ASSERT_TRUE(r.ok()) << r.error();
  auto ls = rt.ls();
  ASSERT_EQ(ls.modules_size(), 1);
}

}  // namespace
}  // namespace cog::actors
