#include "apps/help.hpp"

#include <gtest/gtest.h>

#include <set>

#include "apps/cli_args.hpp"
#include "common/check.hpp"

namespace cog::apps {
namespace {

std::vector<char*> argv_of(std::vector<std::string>& words) {
  std::vector<char*> v;
  for (auto& w : words) v.push_back(w.data());
  return v;
}

TEST(Help, EveryCommandHasASummaryAnExampleAndUniqueOptions) {
  std::set<std::string> paths;
  for (const auto& c : command_docs()) {
    EXPECT_TRUE(paths.insert(c.path).second) << c.path;
    EXPECT_FALSE(c.summary.empty()) << c.path;
    EXPECT_FALSE(c.examples.empty()) << c.path;
    for (const auto& e : c.examples) EXPECT_EQ(e.rfind("cog ", 0) == 0 || e.rfind("source ", 0) == 0, true) << e;
    std::set<std::string> names;
    for (const auto& o : c.options) EXPECT_TRUE(names.insert(o.name).second) << c.path << " --" << o.name;
    const auto sp = c.path.rfind(' ');
    if (sp != std::string::npos) EXPECT_NE(find_command(c.path.substr(0, sp)), nullptr) << "parent of " << c.path;
  }
}

TEST(Help, TheCommandPathIsTheLongestKnownPrefix) {
  std::vector<std::string> w{"cog", "sok", "kill", "eye/vision", "--hold"};
  auto v = argv_of(w);
  EXPECT_EQ(command_path(static_cast<int>(v.size()), v.data()), "sok kill");
  std::vector<std::string> w2{"cog", "sok", "--node", "x", "ls"};
  auto v2 = argv_of(w2);
  EXPECT_EQ(command_path(static_cast<int>(v2.size()), v2.data()), "sok");
  std::vector<std::string> w3{"cog", "wings"};
  auto v3 = argv_of(w3);
  EXPECT_EQ(command_path(static_cast<int>(v3.size()), v3.data()), "");
  std::vector<std::string> w4{"cog", "experiment", "movers", "-h"};
  auto v4 = argv_of(w4);
  EXPECT_TRUE(asks_for_help(static_cast<int>(v4.size()), v4.data()));
  EXPECT_FALSE(asks_for_help(static_cast<int>(v.size()), v.data()));
}

TEST(Help, TextsNameUsageOptionsAndExamples) {
  const auto kill = help_text("sok kill");
  EXPECT_NE(kill.find("usage: cog sok kill MODULE [options]"), std::string::npos) << kill;
  EXPECT_NE(kill.find("--for DURATION"), std::string::npos);
  EXPECT_NE(kill.find("example"), std::string::npos);
  const auto sok = help_text("sok");
  EXPECT_NE(sok.find("subcommands"), std::string::npos);
  EXPECT_NE(sok.find("registry"), std::string::npos);
  const auto top = help_text("");
  for (const char* c : {"node", "sok", "boot", "experiment", "scenario", "completion"})
    EXPECT_NE(top.find(std::string("  ") + c + " "), std::string::npos) << c;
  EXPECT_EQ(top.find("sok kill"), std::string::npos);  // subcommands under their command
}

TEST(Help, ACommandParsesItsOwnAndItsSubcommandsOptions) {
  std::vector<std::string> w{"cog", "sok", "kill", "m", "--hold", "--for=2s", "--node", "h:1"};
  auto v = argv_of(w);
  Args a(static_cast<int>(v.size()), v.data(), 2, "sok");
  EXPECT_TRUE(a.flag("hold"));
  EXPECT_EQ(a.get("for", ""), "2s");
  EXPECT_EQ(a.get("node", ""), "h:1");
  std::vector<std::string> w2{"cog", "sim", "--node", "h:1"};
  auto v2 = argv_of(w2);
  try {
    Args(static_cast<int>(v2.size()), v2.data(), 2, "sim");
    FAIL() << "sim takes no --node";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown option --node");
  }
  EXPECT_THROW(Args(static_cast<int>(v2.size()), v2.data(), 2, "no-such-command"), InputError);
}

TEST(Help, BashCompletionKnowsCommandsAndOptions) {
  const auto b = bash_completion();
  EXPECT_NE(b.find("complete -o default -F _cog cog"), std::string::npos);
  EXPECT_NE(b.find("\"sok kill\") words=\"--node --certs --hold --for --shell --help\""), std::string::npos) << b;
  EXPECT_NE(b.find("--time-scale"), std::string::npos);
}

}  // namespace
}  // namespace cog::apps
