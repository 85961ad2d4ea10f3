#include <gtest/gtest.h>

#include "apps/cli_args.hpp"
#include "common/check.hpp"

namespace cog::apps {
namespace {

TEST(Args, ParsesFlagsOptionsAndPositionals) {
  const char* argv[] = {"cog", "sok", "kill", "mod", "--hold", "--for", "2s", "--node=1.2.3.4:5"};
  Args a(8, const_cast<char**>(argv), 2, {"hold"}, {"for", "node"});
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"kill", "mod"}));
  EXPECT_TRUE(a.flag("hold"));
  EXPECT_EQ(a.get("for", ""), "2s");
  EXPECT_EQ(a.get("node", ""), "1.2.3.4:5");
}

TEST(Args, RefusesUnknownOptionsAndMissingValues) {
  const char* argv[] = {"cog", "x", "--bogus"};
  EXPECT_THROW(Args(3, const_cast<char**>(argv), 2, {}, {}), InputError);
  const char* argv2[] = {"cog", "x", "--seed"};
  EXPECT_THROW(Args(3, const_cast<char**>(argv2), 2, {}, {"seed"}), InputError);
  const char* argv3[] = {"cog", "x", "--seed", "abc"};
  Args a(4, const_cast<char**>(argv3), 2, {}, {"seed"});
  EXPECT_THROW(a.get_int("seed", 0), InputError);
}

TEST(Args, HostPortAndDurations) {
  EXPECT_EQ(parse_host_port("127.0.0.1:4242"), (std::pair<std::string, std::uint16_t>{"127.0.0.1", 4242}));
  EXPECT_THROW(parse_host_port("nohost"), InputError);
  EXPECT_THROW(parse_host_port("h:99999"), InputError);
  EXPECT_DOUBLE_EQ(parse_duration_s("90"), 90);
  EXPECT_DOUBLE_EQ(parse_duration_s("1.5m"), 90);
  EXPECT_DOUBLE_EQ(parse_duration_s("250ms"), 0.25);
  EXPECT_DOUBLE_EQ(parse_duration_s("2h"), 7200);
  EXPECT_THROW(parse_duration_s("soon"), InputError);
  EXPECT_THROW(parse_duration_s("5 parsecs"), InputError);
}

}  // namespace
}  // namespace cog::apps
