#pragma once
// The command line of a `cog` command, parsed by CLI11: positionals, "--key value",
// "--key=value" and boolean "--flag"s (the last of a repeated option counts). Unknown
// options are refused with one clear line.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "actors/cluster.hpp"

namespace cog::apps {

class Args {
 public:
  /// Parses argv[first..argc); `flags` are the boolean options (no value), `options`
  /// the ones that take a value. Throws cog::InputError for anything else.
  Args(int argc, char** argv, int first, std::set<std::string> flags, std::set<std::string> options);
  /// Parses argv[first..argc) with the options `command` (and its subcommands) take in
  /// apps/help.hpp's table; throws cog::InputError for anything else.
  Args(int argc, char** argv, int first, const std::string& command);

  const std::vector<std::string>& positional() const { return pos_; }
  bool flag(const std::string& name) const { return flags_on_.count(name) != 0; }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::string get(const std::string& name, const std::string& dflt) const;
  double get_double(const std::string& name, double dflt) const;
  long get_int(const std::string& name, long dflt) const;

 private:
  std::vector<std::string> pos_;
  std::set<std::string> flags_on_;
  std::map<std::string, std::string> values_;
};

/// Splits "HOST:PORT"; throws cog::InputError when malformed.
std::pair<std::string, std::uint16_t> parse_host_port(const std::string& s);

/// The network options of a tool (`cog sok`, `cog boot`): TLS with the client identity
/// of the cluster directory in --certs, else of $COG_CERTS, else plain TCP.
actors::NetOptions tool_net(const Args& args);

/// Parses a duration like "90", "90s", "1.5m", "2h", "250ms" into seconds.
double parse_duration_s(const std::string& s);

}  // namespace cog::apps
