#include "actors/restore_check.hpp"

#include "actors/requests.hpp"

namespace cog::actors {
namespace {

std::string names_line(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

const msg::PortDecl* find_decl(const ModuleDecl& d, const std::string& port, bool inport) {
  for (const auto& p : d.ports)
    if (p.name() == port && p.inport() == inport) return &p;
  return nullptr;
}

std::string missing_service(const RestoreView& v, const msg::ModuleSpec& spec, const std::vector<msg::ModuleSpec>& coming) {
  const auto& kind = v.kinds->get(spec.kind());
  std::string svc;
  try {
    svc = kind.needs ? kind.needs(spec) : std::string{};
  } catch (const std::exception& e) {
    return e.what();
  }
  if (svc.empty() || v.has_service(svc)) return {};
  auto provides = [&](const msg::ModuleSpec& m) { return v.kinds->has(m.kind()) && v.kinds->get(m.kind()).provides == svc; };
  for (const auto& m : v.running_specs())
    if (provides(m)) return {};
  for (const auto& m : coming)
    if (provides(m)) return {};
  std::string who;
  for (const auto& k : v.kinds->names())
    if (v.kinds->get(k).provides == svc) who += (who.empty() ? "" : " or ") + k;
  return spec.name() + " (" + spec.kind() + ") must run on the node of " + (who.empty() ? "the module" : who) +
         ": it uses the node-local service '" + svc + "' that module provides, and node " + v.node_name +
         " has none (place it with the rack's placements beside " + (who.empty() ? "it" : who) + ")";
}

std::string check_restore(const RestoreView& v, const persistence::Checkpoint& cp, std::map<std::string, ModuleDecl>& decls) {
  try {
    persistence::require_restorable(
        cp, [&](const std::string& k) { return v.kinds->has(k); },
        [&](const std::string& n) { return v.running(n) != nullptr || v.elsewhere(n); });
  } catch (const std::exception& e) {
    return e.what();
  }
  std::vector<std::string> clash;
  for (const auto& r : cp.modules)
    if (v.running(r.spec().name())) clash.push_back(r.spec().name());
  if (!clash.empty()) return "modules already running here: " + names_line(clash);
  std::vector<msg::ModuleSpec> coming;
  for (const auto& r : cp.modules) coming.push_back(r.spec());
  for (const auto& r : cp.modules)
    if (const auto missing = missing_service(v, r.spec(), coming); !missing.empty()) return missing;
  for (const auto& r : cp.modules) {
    try {
      decls[r.spec().name()] = v.kinds->get(r.spec().kind()).declare(r.spec());
    } catch (const std::exception& e) {
      return r.spec().name() + ": " + e.what();
    }
  }
  auto decl_of = [&](const std::string& n) -> const ModuleDecl* {
    auto d = decls.find(n);
    return d != decls.end() ? &d->second : v.running(n);
  };
  for (const auto& r : cp.modules)
    for (const auto& c : r.connections()) {
      const auto* sd = decl_of(c.src_module());
      const auto* dd = decl_of(c.dst_module());
      if (!dd && v.elsewhere(c.dst_module())) continue;  // checked by the far node when connecting
      const auto* out = sd ? find_decl(*sd, c.src_port(), false) : nullptr;
      const auto* in = dd ? find_decl(*dd, c.dst_port(), true) : nullptr;
      if (!out || !in) return "checkpoint connection " + describe(c) + " names a port that does not exist";
      if (!types_compatible(out->type(), in->type()))
        return "checkpoint connection " + describe(c) + ": " + describe_type(out->type()) + " does not fit " +
               describe_type(in->type());
    }
  return {};
}

std::string check_network(const KindRegistry& kinds, const Plan& plan) {
  std::map<std::string, ModuleDecl> decls;
  for (const auto& m : plan.modules) {
    if (!kinds.has(m.kind())) return m.name() + ": unknown module kind '" + m.kind() + "'";
    try {
      decls[m.name()] = kinds.get(m.kind()).declare(m);
    } catch (const std::exception& e) {
      return m.name() + ": " + e.what();
    }
  }
  for (const auto& c : plan.connections) {
    auto s = decls.find(c.src_module()), d = decls.find(c.dst_module());
    if (s == decls.end() || d == decls.end()) continue;  // to a module already running: its node checks
    const auto* out = find_decl(s->second, c.src_port(), false);
    const auto* in = find_decl(d->second, c.dst_port(), true);
    if (!out || !in) return "connection " + describe(c) + " names a port that does not exist";
    if (!types_compatible(out->type(), in->type()))
      return "connection " + describe(c) + ": " + describe_type(out->type()) + " does not fit " + describe_type(in->type());
  }
  return {};
}

}  // namespace cog::actors
