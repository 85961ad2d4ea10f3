// The node: killing shells, the supervision tree, adopting and forgetting modules, leaving.
#include "actors/node_impl.hpp"

#include "actors/atoms.hpp"
#include "common/check.hpp"

namespace cog::actors::node_impl {

// ------------------------------------------------------- supervision ----

void kill_shell(node_actor* self, const std::string& module, caf::response_promise rp) {
  const ModuleEntry* e = live_shell(self, module, rp);
  if (!e) return;
  if (!self->state.tree || self->state.pending_kill.count(module)) {
    rp.deliver(reply_error(self->state.tree ? module + "'s shell is being killed already"
                                            : "this node has no supervision tree to restart " + module));
    return;
  }
  // Answered when the supervisor's new shell is back with its connections (adopt_shell).
  self->state.pending_kill.emplace(module, rp);
  self->send_exit(e->shell, caf::exit_reason::kill);
}

void do_tree(node_actor* self, caf::response_promise rp) {
  if (!self->state.tree) {
    rp.deliver(reply_error("this node has no supervision tree"));
    return;
  }
  self->request(self->state.tree, std::chrono::seconds(10), supervision::tree_atom::value)
      .then([=](const supervision::TreeNode& t) mutable { rp.deliver(reply_ok(supervision::render_tree(t))); },
            [=](const caf::error& e) mutable { rp.deliver(reply_error("no tree: " + err_text(e))); });
}

// A supervisor started a new shell for `name`: adopt it and re-make its connections
// (the other ends drop their half of the old connection first; the node sends both in
// order, so the removal reaches each shell before the new half).
void adopt_shell(node_actor* self, const std::string& name, caf::actor shell) {
  auto& st = self->state;
  auto it = st.modules.find(name);
  if (it == st.modules.end()) return;  // left sok space meanwhile
  it->second.shell = shell;
  self->monitor(shell);
  register_module(self, name);
  std::vector<msg::Connection> mine;
  for (const auto& c : st.conns)
    if (c.src_module() == name || c.dst_module() == name) mine.push_back(c);
  auto left = std::make_shared<std::size_t>(mine.size());
  auto answer = [=]() {
    auto p = self->state.pending_kill.find(name);
    if (p == self->state.pending_kill.end()) return;
    p->second.deliver(reply_ok("killed " + name + "'s shell; its supervisor restarted it with " +
                               std::to_string(mine.size()) + " connections"));
    self->state.pending_kill.erase(p);
  };
  if (mine.empty()) answer();
  for (const auto& c : mine) {
    const auto bytes = c.SerializeAsString();
    if (c.src_module() == name && c.dst_module() != name) {
      auto d = st.modules.find(c.dst_module());
      if (d != st.modules.end() && d->second.shell) self->send(d->second.shell, del_in_atom::value, bytes);
    } else if (c.dst_module() == name && c.src_module() != name) {
      auto s = st.modules.find(c.src_module());
      if (s != st.modules.end() && s->second.shell) self->send(s->second.shell, del_out_atom::value, bytes);
      auto peer = s == st.modules.end() && st.opts.rack ? st.peers.find(place(*st.opts.rack, c.src_module()))
                                                          : st.peers.end();
      if (peer != st.peers.end()) {  // the source is on another node: it re-routes to the new shell
        self->request(peer->second, std::chrono::seconds(10), remake_atom::value, bytes)
            .then([=](const std::string&) {
                    if (--*left == 0) answer();
                  },
                  [=](const caf::error&) {
                    if (--*left == 0) answer();
                  });
        continue;
      }
    }
    do_connect(self, c, Done([=](const std::string& err) {
                 // A far end that is itself restarting re-makes this connection when it returns.
                 (void)err;
                 if (--*left == 0) answer();
               }));
  }
}

// A module left sok space: forget it everywhere, including its supervisor's spec.
void forget_module(node_actor* self, const std::string name) {  // a copy: callers pass keys of st.modules, erased here
  auto& st = self->state;
  auto it = st.modules.find(name);
  if (it == st.modules.end()) return;
  const auto sub = it->second.subsystem;
  if (st.locator) self->send(st.locator, unreg_atom::value, name);
  st.modules.erase(it);
  // The other ends forget their half too (else a checkpoint lists a connection to a module
  // that is gone, and RESTORE refuses it).
  for (const auto& c : st.conns) {
    const auto other = st.modules.find(c.src_module() == name ? c.dst_module() : c.src_module());
    if ((c.src_module() == name) == (c.dst_module() == name) || other == st.modules.end() || !other->second.shell) continue;
    if (c.src_module() == name) self->send(other->second.shell, del_in_atom::value, c.SerializeAsString());
    else self->send(other->second.shell, del_out_atom::value, c.SerializeAsString());
  }
  st.conns.erase(std::remove_if(st.conns.begin(), st.conns.end(),
                                [&](auto& c) { return c.src_module() == name || c.dst_module() == name; }),
                 st.conns.end());
  {
    std::lock_guard<std::mutex> g(st.shared->m);
    st.shared->modules.erase(name);
  }
  if (auto sup = st.shared->subsystem(sub)) {
    self->request(sup, std::chrono::seconds(10), supervision::terminate_child_atom::value, name)
        .then(
            [=](caf::ok_atom) {
              self->request(sup, std::chrono::seconds(10), supervision::delete_child_atom::value, name)
                  .then([](caf::ok_atom) {}, [](const caf::error&) {});
            },
            [](const caf::error&) {});
  }
}

void quit_node(node_actor* self, const caf::error& reason) {
  // The tree stops every shell it supervises, in order; the node leaves once the tree is
  // down (its down message), so nothing of it outlives the node.
  if (self->state.tree) {
    if (self->state.quit_reason) return;  // already leaving
    self->state.quit_reason = reason ? reason : caf::error{caf::exit_reason::user_shutdown};
    self->send_exit(self->state.tree, self->state.quit_reason);
    if (self->state.locator && self->state.opts.own_locator) self->send_exit(self->state.locator, reason);
    return;
  }
  for (auto& [name, e] : self->state.modules)
    if (e.shell) self->send_exit(e.shell, reason);
  if (self->state.locator && self->state.opts.own_locator) self->send_exit(self->state.locator, reason);
  self->quit(reason);
}

}  // namespace cog::actors::node_impl
