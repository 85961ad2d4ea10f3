#include "pamet/names.hpp"

#include <gtest/gtest.h>

#include "common/hash.hpp"

namespace cog::pamet {
namespace {

TEST(Names, DescriptionsAreCanonical) {
  EXPECT_EQ(mover_modeller_description("E+", "STATE.arm"), "mover-modeller E+ on STATE.arm");
  EXPECT_EQ(controller_description("STATE.hand", "point,pinch"), "controller STATE.hand of pinch,point");
  EXPECT_EQ(controller_description("STATE.hand", "pinch,point"), controller_description("STATE.hand", "point,pinch"));
  EXPECT_EQ(action_description("position-constant", "STATE.arm", "", 3), "position-constant STATE.arm #3");
  EXPECT_EQ(action_description("position-parameter", "STATE.arm", "STATE.gaze", 1),
            "position-parameter STATE.arm STATE.gaze #1");
  EXPECT_EQ(trigger_description("STATE.tactile", "_PCA/0x1", 2), "trigger STATE.tactile -> _PCA/0x1 #2");
  const auto n = hashed_name(prefix::kPositionConstantModeller, "position-constant STATE.arm #3");
  EXPECT_EQ(n.substr(0, 9), "_PCMod/0x");
}

}  // namespace
}  // namespace cog::pamet
