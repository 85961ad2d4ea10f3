// The command line: an input is argv (words split at NUL bytes) for one of cog's commands'
// option sets (its first byte picks which), parsed with Args and read back as the commands
// read it; for `cog sok`, the control request is built (sok_request) as before a node is reached.
#include <vector>

#include "apps/cli_args.hpp"
#include "apps/sok_request.hpp"
#include "fuzz/fuzz.hpp"

namespace {

struct OptionSet {
  std::set<std::string> flags, options;
};

// The option sets of cmd_sok, cmd_node, cmd_scenario and cmd_demo.
const std::vector<OptionSet>& option_sets() {
  static const std::vector<OptionSet> sets = {
      {cog::apps::sok_flags(), cog::apps::sok_options()},
      {{"example", "restore", "insecure", "caf-defaults"},
       {"name", "listen", "seed", "threads", "db", "checkpoint-every", "rack", "certs"}},
      {{"json", "fast", "quiet"}, {"seed", "db", "report", "body"}},
      {{"json"}, {"seed", "out", "db", "body", "jobs"}},
  };
  return sets;
}

void read_back(const cog::apps::Args& a, const OptionSet& set) {
  for (const auto& o : set.options) {
    if (!a.has(o)) continue;
    cog::fuzz::guard([&] { a.get_double(o, 0); });
    cog::fuzz::guard([&] { a.get_int(o, 0); });
    cog::fuzz::guard([&] { cog::apps::parse_duration_s(a.get(o, "")); });
    cog::fuzz::guard([&] { cog::apps::parse_host_port(a.get(o, "")); });
  }
  for (const auto& f : set.flags) a.flag(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto& set = option_sets()[data[0] % option_sets().size()];
  std::vector<std::string> words = {"cog", "cmd"};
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
    cog::apps::Args a(static_cast<int>(argv.size()), argv.data(), 2, set.flags, set.options);
    read_back(a, set);
    if (&set == &option_sets()[0]) cog::apps::sok_request(a);
  });
  return 0;
}
