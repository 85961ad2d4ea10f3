// The command line: an input is argv (words split at NUL bytes) for one of cog's commands'
// option sets (its first byte picks which command of apps/help_catalog.cpp), parsed with Args and read back as the commands
// read it; for `cog sok`, the control request is built (sok_request) as before a node is reached.
#include <vector>

#include "apps/cli_args.hpp"
#include "apps/help.hpp"
#include "apps/sok_request.hpp"
#include "fuzz/fuzz.hpp"

namespace {

// The commands whose options Args parses (apps/help_catalog.cpp: each command and its
// subcommands' options).
const std::vector<std::string>& commands() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> out;
    for (const auto& d : cog::apps::command_docs())
      if (d.path.find(' ') == std::string::npos) out.push_back(d.path);
    return out;
  }();
  return c;
}

void read_back(const cog::apps::Args& a, const std::string& command) {
  for (const auto& o : cog::apps::parsed_options(command)) {
    if (o.value.empty()) {
      a.flag(o.name);
      continue;
    }
    if (!a.has(o.name)) continue;
    cog::fuzz::guard([&] { a.get_double(o.name, 0); });
    cog::fuzz::guard([&] { a.get_int(o.name, 0); });
    cog::fuzz::guard([&] { cog::apps::parse_duration_s(a.get(o.name, "")); });
    cog::fuzz::guard([&] { cog::apps::parse_host_port(a.get(o.name, "")); });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto& command = commands()[data[0] % commands().size()];
  std::vector<std::string> words = {"cog", command};
  std::string w;
  for (std::size_t i = 1; i < size; ++i) {
    if (data[i] == 0) {
      words.push_back(w);
      w.clear();
    } else {
      w += static_cast<char>(data[i]);
    }
  }
  words.push_back(w);
  std::vector<char*> argv;
  for (auto& x : words) argv.push_back(x.data());
  cog::fuzz::guard([&] {
    cog::apps::Args a(static_cast<int>(argv.size()), argv.data(), 2, command);
    read_back(a, command);
    if (command == "sok") cog::apps::sok_request(a);
  });
  return 0;
}
