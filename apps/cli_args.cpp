#include "apps/cli_args.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "common/check.hpp"

namespace cog::apps {

Args::Args(int argc, char** argv, int first, std::set<std::string> flags, std::set<std::string> options) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      pos_.push_back(a);
      continue;
    }
    std::string key = a.substr(2), value;
    bool has_value = false;
    if (auto eq = key.find('='); eq != std::string::npos) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
      has_value = true;
    }
    if (flags.count(key)) {
      COG_REQUIRE(!has_value, "option --" << key << " takes no value");
      flags_on_.insert(key);
    } else if (options.count(key)) {
      if (!has_value) {
        COG_REQUIRE(i + 1 < argc, "option --" << key << " needs a value");
        value = argv[++i];
      }
      values_[key] = value;
    } else {
      throw InputError("unknown option --" + key);
    }
  }
}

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
