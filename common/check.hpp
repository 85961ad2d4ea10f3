#pragma once
// Always-on invariant checks and the error type for bad input from outside.
#include <sstream>
#include <stdexcept>
#include <string>

namespace cog {

/// Thrown when input from outside (a port, a file, a node, the command line) is
/// invalid. The message is one clear line meant for a human.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown when an internal invariant is broken (a bug, not bad input).
class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace detail {
[[noreturn]] void fail_invariant(const char* expr, const char* file, int line, const std::string& msg);
}  // namespace detail

}  // namespace cog

/// COG_CHECK(cond, msg): always checked, also in release builds.
#define COG_CHECK(cond, msg)                                                        \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::ostringstream cog_check_os_;                                             \
      cog_check_os_ << msg;                                                         \
      ::cog::detail::fail_invariant(#cond, __FILE__, __LINE__, cog_check_os_.str()); \
    }                                                                               \
  } while (0)

/// COG_REQUIRE(cond, msg): validates user input; throws cog::InputError(msg).
#define COG_REQUIRE(cond, msg)                      \
  do {                                              \
    if (!(cond)) {                                  \
      std::ostringstream cog_req_os_;               \
      cog_req_os_ << msg;                           \
      throw ::cog::InputError(cog_req_os_.str());   \
    }                                               \
  } while (0)
