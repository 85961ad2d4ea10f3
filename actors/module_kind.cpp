#include "actors/module_kind.hpp"

#include <sstream>

#include <cmath>

#include "common/check.hpp"
#include "messages/payloads.pb.h"

namespace cog::actors {

msg::PortType vector_type(std::uint32_t dim, std::vector<std::string> labels) {
  msg::PortType t;
  t.set_message(msg::Vector::descriptor()->full_name());
  t.set_dim(dim);
  for (auto& l : labels) t.add_labels(std::move(l));
  return t;
}

msg::PortType type_of(const std::string& message_full_name, std::uint32_t dim) {
  msg::PortType t;
  t.set_message(message_full_name);
  t.set_dim(dim);
  return t;
}

msg::PortDecl inport(std::string name, msg::PortType type, std::string arbitrator,
                     std::vector<std::pair<std::string, std::string>> arb_params) {
  msg::PortDecl d;
  d.set_name(std::move(name));
  *d.mutable_type() = std::move(type);
  d.set_inport(true);
  d.set_arbitrator(std::move(arbitrator));
  for (auto& [k, v] : arb_params) (*d.mutable_arbitrator_params())[k] = v;
  return d;
}

msg::PortDecl outport(std::string name, msg::PortType type) {
  msg::PortDecl d;
  d.set_name(std::move(name));
  *d.mutable_type() = std::move(type);
  d.set_inport(false);
  return d;
}

std::string describe_type(const msg::PortType& t) {
  std::string s = t.message();
  if (t.dim() != 0) s += "[" + std::to_string(t.dim()) + "]";
  return s;
}

bool types_compatible(const msg::PortType& out, const msg::PortType& in) {
  if (out.message() != in.message()) return false;
  return out.dim() == 0 || in.dim() == 0 || out.dim() == in.dim();
}

void KindRegistry::add(ModuleKind kind) {
  COG_CHECK(!kinds_.count(kind.name), "module kind registered twice: " << kind.name);
  COG_CHECK(kind.declare && kind.make_body, "module kind without declare/make_body: " << kind.name);
  auto name = kind.name;
  kinds_.emplace(std::move(name), std::move(kind));
}

const ModuleKind& KindRegistry::get(const std::string& name) const {
  auto it = kinds_.find(name);
  COG_REQUIRE(it != kinds_.end(), "unknown module kind '" << name << "'");
  return it->second;
}

std::vector<std::string> KindRegistry::names() const {
  std::vector<std::string> out;
  for (auto& [k, v] : kinds_) out.push_back(k);
  return out;
}

double param_double(const msg::ModuleSpec& spec, const std::string& key, double dflt) {
  auto it = spec.params().find(key);
  if (it == spec.params().end()) return dflt;
  try {
    size_t pos = 0;
    const double v = std::stod(it->second, &pos);
    if (pos == it->second.size() && std::isfinite(v)) return v;
  } catch (...) {
  }
  throw InputError(spec.name() + ": parameter " + key + "=" + it->second + " is not a finite number");
}

long param_int(const msg::ModuleSpec& spec, const std::string& key, long dflt) {
  auto it = spec.params().find(key);
  if (it == spec.params().end()) return dflt;
  try {
    size_t pos = 0;
    const long v = std::stol(it->second, &pos);
    if (pos == it->second.size()) return v;
  } catch (...) {
  }
  throw InputError(spec.name() + ": parameter " + key + "=" + it->second + " is not an integer");
}

std::string param_string(const msg::ModuleSpec& spec, const std::string& key, const std::string& dflt) {
  auto it = spec.params().find(key);
  return it == spec.params().end() ? dflt : it->second;
}

std::vector<std::string> param_list(const msg::ModuleSpec& spec, const std::string& key, const std::string& dflt) {
  std::vector<std::string> out;
  std::istringstream in(param_string(spec, key, dflt));
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace cog::actors
