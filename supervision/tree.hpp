#pragma once
// Plain descriptions a supervisor reports: the nested supervision tree (for `cog sok tree`)
// and child counts. No CAF; each type has an `inspect` so CAF can send it between nodes.
#include <cstdint>
#include <string>
#include <vector>

namespace cog::supervision {

/// One node of the supervision tree: a supervisor (with its children) or a worker.
struct TreeNode {
  std::string id;                 ///< child id in its parent (the root: its flags' name)
  std::string kind;               ///< "supervisor" or "worker"
  std::string strategy;           ///< supervisors: strategy name; workers: empty
  std::string restart;            ///< "permanent" / "transient" / "temporary"; the root: empty
  uint32_t restarts = 0;          ///< times the parent restarted this child
  bool running = false;           ///< a live actor is behind this child now
  std::string note;               ///< why the subtree is missing (e.g. no answer in time); usually empty
  std::vector<TreeNode> children; ///< supervisors: children in start order
};

/// Serialization for CAF (field order is the wire format).
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, TreeNode& x) {
  return f(x.id, x.kind, x.strategy, x.restart, x.restarts, x.running, x.note, x.children);
}

/// Child counts of one supervisor, as OTP's count_children.
struct ChildCounts {
  uint32_t specs = 0;        ///< children known (running or not)
  uint32_t active = 0;       ///< children running now
  uint32_t supervisors = 0;  ///< children of type supervisor
  uint32_t workers = 0;      ///< children of type worker
};

/// Serialization for CAF (field order is the wire format).
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChildCounts& x) {
  return f(x.specs, x.active, x.supervisors, x.workers);
}

/// Renders the tree one node a line, indented two spaces a level, e.g.
/// "root [one_for_one]\n  node1 [rest_for_one] permanent restarts=0\n    shell worker ..."
std::string render_tree(const TreeNode& root);

}  // namespace cog::supervision
