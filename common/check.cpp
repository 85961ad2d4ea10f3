#include "common/check.hpp"

namespace cog::detail {

void fail_invariant(const char* expr, const char* file, int line, const std::string& msg) {
  std::ostringstream os;
  os << "invariant broken: " << expr << " at " << file << ":" << line;
  if (!msg.empty()) os << ": " << msg;
  throw InvariantError(os.str());
}

}  // namespace cog::detail
