#include "supervision/tree.hpp"

#include <gtest/gtest.h>

namespace cog::supervision {
namespace {

TEST(RenderTree, NestedIndentedLines) {
  TreeNode root{"root", "supervisor", "one_for_one", "", 0, true, "", {}};
  TreeNode node{"node1", "supervisor", "rest_for_one", "permanent", 2, true, "", {}};
  node.children.push_back({"arm_shell", "worker", "", "transient", 1, false, "", {}});
  root.children.push_back(node);
  root.children.push_back({"lost", "supervisor", "", "permanent", 0, true, "no tree: timeout", {}});
  EXPECT_EQ(render_tree(root),
            "root [one_for_one]\n"
            "  node1 [rest_for_one] permanent restarts=2\n"
            "    arm_shell worker transient restarts=1 (not running)\n"
            "  lost [] permanent restarts=0 (no tree: timeout)\n");
}

}  // namespace
}  // namespace cog::supervision
