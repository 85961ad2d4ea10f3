#include "supervision/tree.hpp"

#include <sstream>

namespace cog::supervision {
namespace {

void render(const TreeNode& n, int depth, std::ostringstream& os) {
  os << std::string(static_cast<std::size_t>(depth) * 2, ' ') << n.id;
  if (n.kind == "supervisor") os << " [" << n.strategy << "]";
  else os << " " << n.kind;
  if (!n.restart.empty()) os << " " << n.restart << " restarts=" << n.restarts;
  if (!n.running) os << " (not running)";
  if (!n.note.empty()) os << " (" << n.note << ")";
  os << "\n";
  for (const auto& c : n.children) render(c, depth + 1, os);
}

}  // namespace

std::string render_tree(const TreeNode& root) {
  std::ostringstream os;
  render(root, 0, os);
  return os.str();
}

}  // namespace cog::supervision
