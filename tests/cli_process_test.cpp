// The real `cog` binary's command line: every command of apps/help_catalog.cpp answers
// --help and -h with its usage, options and an example (exit 0); errors keep their one
// line and point at the command's help; the bash completion script is valid bash.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "apps/help.hpp"
#include "tests/process.hpp"

namespace cog::testing {
namespace {

std::vector<std::string> words(const std::string& path) {
  std::vector<std::string> w;
  std::size_t a = 0;
  while (a <= path.size()) {
    const auto b = path.find(' ', a);
    w.push_back(path.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return w;
}

TEST(CliProcess, EveryCommandAnswersHelp) {
  std::vector<std::vector<std::string>> commands;
  for (const auto& c : apps::command_docs())
    for (const char* h : {"--help", "-h"}) {
      auto w = words(c.path);
      w.push_back(h);
      commands.push_back(w);
    }
  const auto runs = run_cogs(commands);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& path = apps::command_docs()[i / 2].path;
    EXPECT_EQ(runs[i].exit_code, 0) << path << ": " << runs[i].err;
    EXPECT_EQ(runs[i].out.rfind("usage: cog " + path, 0), 0u) << runs[i].out;
    EXPECT_NE(runs[i].out.find("options:"), std::string::npos) << path;
    EXPECT_NE(runs[i].out.find("example"), std::string::npos) << path;
  }
  const auto top = run_cog({"--help"});
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("commands:"), std::string::npos);
}

TEST(CliProcess, ErrorsAreOneLinePointingAtTheHelp) {
  const auto bad = run_cog({"sok", "ls", "--bogus"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.err, "cog: unknown option --bogus (see cog sok ls --help)\n");
  const auto unknown = run_cog({"wings"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "cog: unknown command 'wings' (see cog --help)\n");
  const auto usage = run_cog({"experiment", "movers", "extra"});
  EXPECT_EQ(usage.exit_code, 1);
  EXPECT_NE(usage.err.find("(see cog experiment --help)"), std::string::npos) << usage.err;
}

TEST(CliProcess, BashCompletionCompletesSubcommandsAndOptions) {
  const auto script = run_cog({"completion", "bash"});
  ASSERT_EQ(script.exit_code, 0);
  const std::string file = ::testing::TempDir() + "cog_completion.bash";
  std::ofstream(file) << script.out;
  const std::string cmd = "bash -c 'source " + file +
                          "; COMP_WORDS=(cog sok ki); COMP_CWORD=2; _cog; echo \"${COMPREPLY[@]}\"; "
                          "COMP_WORDS=(cog node --time); COMP_CWORD=2; _cog; echo \"${COMPREPLY[@]}\"'";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof buf, p)) out += buf;
  EXPECT_EQ(pclose(p), 0);
  EXPECT_EQ(out, "kill\n--time-scale\n");
  EXPECT_NE(run_cog({"completion", "zsh"}).exit_code, 0);
}

}  // namespace
}  // namespace cog::testing
