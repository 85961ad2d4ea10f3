#pragma once
// What every `cog` command and subcommand accepts, said once: the options each parses
// (Args takes them from here) and the help it answers to `--help`/`-h` — usage, a line of
// summary, each option with its value and meaning, and an example. Bash completion is
// generated from the same table.
#include <string>
#include <vector>

namespace cog::apps {

/// One option of a command: `--name VALUE` (value names what it takes) or a flag (value "").
struct OptionDoc {
  std::string name;   ///< without the leading "--"
  std::string value;  ///< e.g. "HOST:PORT"; empty for a boolean flag
  std::string help;   ///< one line
};

/// A command ("node") or subcommand ("sok ls").
struct CommandDoc {
  std::string path;      ///< words after `cog`, space-separated
  std::string operands;  ///< positional operands, e.g. "MODULE" ("" for none)
  std::string summary;   ///< one line
  std::vector<OptionDoc> options;
  std::vector<std::string> examples;  ///< whole command lines
};

/// Every command, parents before their subcommands.
const std::vector<CommandDoc>& command_docs();
/// The command at `path`, or nullptr.
const CommandDoc* find_command(const std::string& path);
/// The options a command parses: its own and those of all its subcommands (`sok` parses
/// what `sok ls`, `sok kill` … take, the subcommand being its first operand).
std::vector<OptionDoc> parsed_options(const std::string& path);
/// The longest command path that the words of argv[1..argc) begin with ("" for none: an
/// unknown command). Option tokens end the search.
std::string command_path(int argc, char** argv);
/// Whether argv asks for help (`--help` or `-h` anywhere after the command).
bool asks_for_help(int argc, char** argv);
/// The help text of `path` ("" is `cog` itself: the list of commands).
std::string help_text(const std::string& path);
/// A bash completion script for `cog` (`source <(cog completion bash)`).
std::string bash_completion();

}  // namespace cog::apps
