#include "actors/locator.hpp"

#include <map>

#include "actors/atoms.hpp"
#include "actors/body.hpp"

namespace cog::actors {
namespace {
struct Entry {
  msg::ModuleInfo info;
  caf::actor shell;
};
}  // namespace

caf::behavior locator_fun(caf::event_based_actor* self) {
  auto reg = std::make_shared<std::map<std::string, Entry>>();
  self->set_down_handler([=](caf::down_msg& dm) {
    for (auto it = reg->begin(); it != reg->end();) {
      if (it->second.shell.address() == dm.source)
        it = reg->erase(it);
      else
        ++it;
    }
  });
  return {
      [=](register_atom, const std::string& bytes, caf::actor shell) -> caf::result<void> {
        msg::ModuleInfo info;
        if (!info.ParseFromString(bytes) || info.spec().name().empty())
          return caf::make_error(caf::sec::invalid_argument, "malformed module record");
        auto& e = (*reg)[info.spec().name()];
        if (e.shell != shell) self->monitor(shell);
        e.info = std::move(info);
        e.shell = std::move(shell);
        return caf::unit;
      },
      [=](unreg_atom, const std::string& name) { reg->erase(name); },
      [=](lookup_atom, const std::string& name) -> caf::result<std::string, caf::actor> {
        auto it = reg->find(name);
        if (it == reg->end()) return caf::make_error(caf::sec::invalid_argument, "unknown module '" + name + "'");
        return {it->second.info.SerializeAsString(), it->second.shell};
      },
      [=](list_atom) {
        std::vector<std::string> out;
        for (auto& [name, e] : *reg) out.push_back(e.info.SerializeAsString());
        return out;
      },
      [=](list_atom, const std::string& prefix) {
        // Hierarchical names: "motor/" lists motor/msprings, motor/jlimits, ...
        std::vector<std::string> out;
        for (auto it = reg->lower_bound(prefix); it != reg->end() && it->first.compare(0, prefix.size(), prefix) == 0;
             ++it)
          out.push_back(it->second.info.SerializeAsString());
        return out;
      },
      [=](compat_atom, const std::string& type_bytes, bool want_inport) -> caf::result<std::vector<std::string>> {
        msg::PortType t;
        if (!t.ParseFromString(type_bytes)) return caf::make_error(caf::sec::invalid_argument, "malformed port type");
        std::vector<std::string> out;
        for (auto& [name, e] : *reg)
          for (auto& p : e.info.ports()) {
            if (p.inport() != want_inport) continue;
            const bool ok = want_inport ? types_compatible(t, p.type()) : types_compatible(p.type(), t);
            if (ok) out.push_back(name + ":" + p.name());
          }
        return out;
      },
  };
}

}  // namespace cog::actors
