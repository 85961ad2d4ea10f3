// The node: a rack's peers (reaching them, noting them up and down).
#include "actors/node_impl.hpp"

#include <iostream>
#include <caf/io/all.hpp>

#include "actors/atoms.hpp"
#include "common/check.hpp"

namespace cog::actors::node_impl {

// ---------------------------------------------------------------- racks ----

void peer_up(node_actor* self, const std::string& name, caf::actor a) {
  auto& st = self->state;
  if (st.peers.count(name)) return;
  st.peers[name] = a;
  self->monitor(a);
  for (auto& [n, m] : st.remote)
    if (m.spec().node() == name && m.state() == "lost") m.set_state("remote");
  std::cout << "peer " << name << " connected" << std::endl;
  // Connections into the peer: restored ones waiting for it, and those it lost
  // when it went down (drop the stale route to its old shell first).
  std::vector<msg::Connection> redo;
  for (auto it = st.pending.begin(); it != st.pending.end();)
    if (place(*st.opts.rack, it->dst_module()) == name) {
      redo.push_back(*it);
      it = st.pending.erase(it);
    } else {
      ++it;
    }
  for (const auto& c : st.conns)
    if (st.modules.count(c.src_module()) && place(*st.opts.rack, c.dst_module()) == name) {
      if (auto src = st.modules[c.src_module()].shell) self->send(src, del_out_atom::value, c.SerializeAsString());
      redo.push_back(c);
    }
  for (const auto& c : redo)
    do_connect(self, c, Done([=](const std::string& err) {
                 if (!err.empty()) std::cerr << "cog node: " << describe(c) << ": " << err << std::endl;
               }));
  if (st.peers.size() >= peers_expected(st)) {
    for (auto& w : st.peer_waiters) w.deliver(reply_ok("all peers connected"));
    st.peer_waiters.clear();
  }
}

// One TCP connection per pair of nodes (two would race, and CAF drops one): the node
// whose name sorts first connects and introduces itself; the other waits to be called.
void try_peer(node_actor* self, const std::string& name) {
  auto& st = self->state;
  if (!st.opts.rack || st.peers.count(name) || !(st.ctx->node_name < name)) return;
  const auto& rn = rack_node(*st.opts.rack, name);
  auto mm = connector(self->home_system());  // TLS when the node has certificates
  self->request(mm, std::chrono::seconds(5), caf::connect_atom::value, rn.host(), static_cast<std::uint16_t>(rn.port()))
      .then(
          [=](const caf::node_id&, caf::strong_actor_ptr& p, const std::set<std::string>&) {
            auto a = caf::actor_cast<caf::actor>(p);
            if (!a) {
              self->delayed_send(self, std::chrono::seconds(1), peer_atom::value, name);
              return;
            }
            self->send(a, peer_atom::value, self->state.ctx->node_name, caf::actor_cast<caf::actor>(self));
            peer_up(self, name, a);
          },
          [=](const caf::error&) { self->delayed_send(self, std::chrono::seconds(1), peer_atom::value, name); });
}

// A peer node went away: its modules are lost here; keep trying to reach it again.
bool peer_down(node_actor* self, const caf::actor_addr& who) {
  auto& st = self->state;
  for (auto it = st.peers.begin(); it != st.peers.end(); ++it)
    if (it->second.address() == who) {
      const auto name = it->first;
      st.peers.erase(it);
      for (auto& [n, m] : st.remote)
        if (m.spec().node() == name) m.set_state("lost");
      std::cout << "peer " << name << " lost" << std::endl;
      self->delayed_send(self, std::chrono::seconds(1), peer_atom::value, name);
      return true;
    }
  return false;
}

}  // namespace cog::actors::node_impl
