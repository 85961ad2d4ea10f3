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

TEST(Args, KeepsTodaysMessagesAndTheLastOfARepeatedOption) {
  auto message = [](std::vector<const char*> argv, std::set<std::string> flags, std::set<std::string> options) {
    try {
      Args(static_cast<int>(argv.size()), const_cast<char**>(argv.data()), 2, flags, options);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({"cog", "x", "--bogus", "v"}, {}, {}), "unknown option --bogus");
  EXPECT_EQ(message({"cog", "x", "--bogus=v"}, {}, {}), "unknown option --bogus");
  EXPECT_EQ(message({"cog", "x", "--seed"}, {}, {"seed"}), "option --seed needs a value");
  EXPECT_EQ(message({"cog", "x", "--json=1"}, {"json"}, {}), "option --json takes no value");
  const char* argv[] = {"cog", "x", "--seed", "1", "a", "--seed=2", "b"};
  Args a(7, const_cast<char**>(argv), 2, {}, {"seed"});
  EXPECT_EQ(a.get_int("seed", 0), 2);
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(a.has("other"));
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
