#include "apps/cli_args.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <CLI/CLI.hpp>

#include "apps/help.hpp"
#include "common/check.hpp"

namespace cog::apps {

Args::Args(int argc, char** argv, int first, std::set<std::string> flags, std::set<std::string> options) {
  std::vector<std::string> tokens(argv + std::min(first, argc), argv + argc);
  for (const auto& t : tokens)  // CLI11 would take --flag=true; cog's flags take no value
    if (t.rfind("--", 0) == 0 && t.find('=') != std::string::npos && flags.count(t.substr(2, t.find('=') - 2)))
      throw InputError("option " + t.substr(0, t.find('=')) + " takes no value");
  CLI::App app;
  app.set_help_flag();  // --help is answered by cog's main, from apps/help.hpp
  app.allow_extras(true);
  std::map<std::string, CLI::Option*> flag_opts, value_opts;
  std::map<std::string, std::string> values;
  for (const auto& f : flags) flag_opts[f] = app.add_flag("--" + f);
  for (const auto& o : options)
    value_opts[o] = app.add_option("--" + o, values[o])->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("operands", pos_);
  std::reverse(tokens.begin(), tokens.end());  // CLI11 takes its arguments last first
  try {
    app.parse(tokens);
  } catch (const CLI::ParseError& e) {
    for (const auto& [name, opt] : value_opts)
      if (std::string(e.what()).find("--" + name) != std::string::npos) throw InputError("option --" + name + " needs a value");
    throw InputError(e.what());
  }
  for (const auto& extra : app.remaining()) {
    const std::string key = extra.substr(0, extra.find('='));
    throw InputError("unknown option " + key);
  }
  for (const auto& [name, opt] : flag_opts)
    if (opt->count()) flags_on_.insert(name);
  for (const auto& [name, opt] : value_opts)
    if (opt->count()) values_[name] = values[name];
}

namespace {
std::set<std::string> names_of(const std::string& command, bool want_flags) {
  const auto opts = parsed_options(command);
  COG_REQUIRE(find_command(command), "internal: no command '" << command << "' in apps/help_catalog.cpp");
  std::set<std::string> out;
  for (const auto& o : opts)
    if (o.value.empty() == want_flags) out.insert(o.name);
  return out;
}
}  // namespace

Args::Args(int argc, char** argv, int first, const std::string& command)
    : Args(argc, argv, first, names_of(command, true), names_of(command, false)) {}

std::string Args::get(const std::string& name, const std::string& dflt) const {
  auto it = values_.find(name);
  return it == values_.end() ? dflt : it->second;
}

double Args::get_double(const std::string& name, double dflt) const {
  auto it = values_.find(name);
  if (it == values_.end()) return dflt;
  try {
    size_t pos = 0;
    double v = std::stod(it->second, &pos);
    if (pos == it->second.size() && std::isfinite(v)) return v;
  } catch (...) {
  }
  throw InputError("--" + name + " expects a number, got '" + it->second + "'");
}

long Args::get_int(const std::string& name, long dflt) const {
  auto it = values_.find(name);
  if (it == values_.end()) return dflt;
  try {
    size_t pos = 0;
    long v = std::stol(it->second, &pos);
    if (pos == it->second.size()) return v;
  } catch (...) {
  }
  throw InputError("--" + name + " expects an integer, got '" + it->second + "'");
}

std::pair<std::string, std::uint16_t> parse_host_port(const std::string& s) {
  const auto pos = s.rfind(':');
  COG_REQUIRE(pos != std::string::npos && pos > 0, "expected HOST:PORT, got '" << s << "'");
  const std::string host = s.substr(0, pos), port = s.substr(pos + 1);
  long p = -1;
  try {
    size_t n = 0;
    p = std::stol(port, &n);
    if (n != port.size()) p = -1;
  } catch (...) {
  }
  COG_REQUIRE(p >= 0 && p <= 65535, "bad port in '" << s << "'");
  return {host, static_cast<std::uint16_t>(p)};
}

actors::NetOptions tool_net(const Args& args) {
  actors::NetOptions net;
  net.low_latency = true;
  const char* env = std::getenv("COG_CERTS");
  const std::string dir = args.has("certs") ? args.get("certs", "") : env && *env ? std::string(env) : std::string();
  if (!dir.empty()) net.tls = actors::load_tls(dir, "client");
  return net;
}

double parse_duration_s(const std::string& s) {
  size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(s, &pos);
  } catch (...) {
    throw InputError("bad duration '" + s + "' (e.g. 90s, 1.5m, 2h, 250ms)");
  }
  const std::string unit = s.substr(pos);
  double scale = 0;
  if (unit.empty() || unit == "s") scale = 1;
  else if (unit == "ms") scale = 1e-3;
  else if (unit == "m" || unit == "min") scale = 60;
  else if (unit == "h") scale = 3600;
  else if (unit == "d") scale = 86400;
  COG_REQUIRE(scale > 0 && std::isfinite(v) && v >= 0, "bad duration '" << s << "' (e.g. 90s, 1.5m, 2h, 250ms)");
  return v * scale;
}

}  // namespace cog::apps
