#include "actors/sup_tree.hpp"

#include <utility>

namespace cog::actors {

const std::vector<std::string>& subsystems() {
  static const std::vector<std::string> s{"devices", "meso", "perception", "pamet", "generic"};
  return s;
}

std::string subsystem_of(const std::string& kind) {
  static const std::vector<std::pair<std::string, std::string>> table{
      {"pamet/", "pamet"},           {"emo/", "pamet"},         {"motor/", "meso"},
      {"meso/", "meso"},             {"devices/", "devices"},   {"device/", "devices"},
      {"sim/", "devices"},           {"glue/", "devices"},      {"body/", "devices"},      {"perception/", "perception"},
      {"eye/", "perception"},        {"head/", "perception"},   {"vision/", "perception"},
      {"touch", "perception"},       {"saliency", "perception"}, {"attention", "perception"}};
  for (const auto& [prefix, sub] : table)
    if (kind.compare(0, prefix.size(), prefix) == 0) return sub;
  return "generic";
}

caf::actor SupShared::subsystem(const std::string& name) {
  std::lock_guard<std::mutex> g(m);
  auto it = subsystems.find(name);
  return it == subsystems.end() ? caf::actor{} : caf::actor_cast<caf::actor>(it->second);
}

caf::actor SupShared::place(const std::string& name, Module mod, caf::actor shell) {
  std::lock_guard<std::mutex> g(m);
  auto it = subsystems.find(mod.subsystem);
  caf::actor sup = it == subsystems.end() ? caf::actor{} : caf::actor_cast<caf::actor>(it->second);
  if (!sup) mod.unadopted = std::move(shell);
  modules[name] = std::move(mod);
  return sup;
}

supervision::ChildSpec module_child(NodeContextPtr ctx, caf::actor_addr node, const msg::ModuleSpec& spec,
                                    ParamCellPtr cell, caf::actor first) {
  auto handed = std::make_shared<caf::actor>(std::move(first));
  return supervision::worker(
      spec.name(),
      [=](caf::local_actor* parent) {
        if (*handed) {
          caf::actor s = std::move(*handed);
          *handed = caf::actor{};
          return s;
        }
        auto shell = spawn_shell(parent, ctx, spec, cell);
        if (auto n = caf::actor_cast<caf::actor>(node)) caf::anon_send(n, shell_up_atom::value, spec.name(), shell);
        return shell;
      },
      supervision::RestartType::transient, supervision::ShutdownPolicy::after(std::chrono::seconds(2)));
}

namespace {
supervision::ChildSpec subsystem_child(const std::string& sub, NodeContextPtr ctx, caf::actor_addr node,
                                       SupSharedPtr shared) {
  supervision::ChildSpec c;
  c.id = sub;
  c.type = supervision::ChildType::supervisor;
  c.restart = supervision::RestartType::permanent;
  c.shutdown = supervision::ShutdownPolicy::infinity();
  c.start = [=](caf::local_actor* parent) {
    // Collecting the modules and registering the supervisor happen under one lock, so
    // a module the node places meanwhile is either adopted here or handed over by the
    // node (SupShared::place), never both and never neither.
    std::lock_guard<std::mutex> g(shared->m);
    std::vector<supervision::ChildSpec> kids;
    for (auto& [name, m] : shared->modules)
      if (m.subsystem == sub) kids.push_back(module_child(ctx, node, m.spec, m.cell, std::exchange(m.unadopted, {})));
    supervision::SupervisorFlags f;
    f.name = sub;
    f.strategy = supervision::Strategy::one_for_one;
    f.max_restarts = ctx->restart_max;
    f.period_s = ctx->restart_window_s;
    auto s = supervision::spawn_supervisor(parent, f, std::move(kids));
    shared->subsystems[sub] = s.address();
    return s;
  };
  return c;
}
}  // namespace

caf::actor spawn_node_tree(caf::local_actor* node, NodeContextPtr ctx, SupSharedPtr shared) {
  std::vector<supervision::ChildSpec> subs;
  for (const auto& s : subsystems()) subs.push_back(subsystem_child(s, ctx, node->address(), shared));
  supervision::SupervisorFlags f;
  f.name = "node " + ctx->node_name;
  f.strategy = supervision::Strategy::one_for_one;
  f.max_restarts = 5;
  f.period_s = 60;
  return supervision::spawn_supervisor(node, f, std::move(subs));
}

}  // namespace cog::actors
