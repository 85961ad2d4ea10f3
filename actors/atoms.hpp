#pragma once
// The atoms of cog's actor protocol (CAF 0.17: at most 10 characters each).
#include <caf/all.hpp>

#include "actors/payload_inspect.hpp"

#include <memory>
#include <vector>

namespace cog::actors {

using data_atom = caf::atom_constant<caf::atom("data")>;        // (data, port, conn, Payload) → shell
using input_atom = caf::atom_constant<caf::atom("input")>;      // (input, port, Payload) shell → detached body
using tick_atom = caf::atom_constant<caf::atom("tick")>;        // (tick, generation) body loop timer
using timer_atom = caf::atom_constant<caf::atom("timer")>;      // (timer, incarnation, tag) body after() timers
using routes_atom = caf::atom_constant<caf::atom("routes")>;    // shell → body: outport routes
using params_atom = caf::atom_constant<caf::atom("params")>;    // body → shell: parameter memory
using status_atom = caf::atom_constant<caf::atom("status")>;    // body → shell: status line
using info_atom = caf::atom_constant<caf::atom("info")>;        // → ModuleInfo bytes
using add_in_atom = caf::atom_constant<caf::atom("add_in")>;    // dst shell: record incoming connection
using add_out_atom = caf::atom_constant<caf::atom("add_out")>;  // src shell: add a route
using del_in_atom = caf::atom_constant<caf::atom("del_in")>;
using del_out_atom = caf::atom_constant<caf::atom("del_out")>;
using kill_atom = caf::atom_constant<caf::atom("kill")>;        // kill the body (hold?, for seconds)
using suspend_atom = caf::atom_constant<caf::atom("suspend")>;
using resume_atom = caf::atom_constant<caf::atom("resume")>;
using exit_atom = caf::atom_constant<caf::atom("exit")>;        // module leaves sok space
using tap_atom = caf::atom_constant<caf::atom("tap")>;          // (tap, port name, actor) echo a port
using control_atom = caf::atom_constant<caf::atom("control")>;  // (control, ControlRequest bytes) → reply bytes
using register_atom = caf::atom_constant<caf::atom("register")>;
using unreg_atom = caf::atom_constant<caf::atom("unreg")>;
using lookup_atom = caf::atom_constant<caf::atom("lookup")>;
using list_atom = caf::atom_constant<caf::atom("list")>;
using compat_atom = caf::atom_constant<caf::atom("compat")>;
using locator_atom = caf::atom_constant<caf::atom("locator")>;  // node: (re)attach to a locator
using hold_end_atom = caf::atom_constant<caf::atom("hold_end")>;
using ping_atom = caf::atom_constant<caf::atom("ping")>;
using batch_atom = caf::atom_constant<caf::atom("batch")>;      // (batch, Batch) several data messages at once
using query_atom = caf::atom_constant<caf::atom("query")>;
using reply_atom = caf::atom_constant<caf::atom("ctlreply")>;  // (ctlreply, incarnation, tag, ControlReply bytes) a body's control() answer

/// One message for an inport, inside a batch.
struct Delivery {
  std::uint32_t port = 0;
  std::uint64_t conn = 0;
  Payload payload;
};
/// Messages a body emitted to one destination during one callback, sent as one CAF
/// message: the receiver handles them in order, exactly as if sent one by one.
struct Batch {
  std::vector<Delivery> items;
};
inline bool operator==(const Delivery& a, const Delivery& b) {
  return a.port == b.port && a.conn == b.conn && a.payload == b.payload;
}
inline bool operator==(const Batch& a, const Batch& b) { return a.items == b.items; }
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Delivery& x) {
  return f(caf::meta::type_name("cog.delivery"), x.port, x.conn, x.payload);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Batch& x) {
  return f(caf::meta::type_name("cog.batch"), x.items);
}

/// One destination of an outport, as the body sees it.
struct Route {
  caf::actor dst;           // the receiving module's shell (or a tap)
  std::uint32_t dst_port;   // index of the inport in the receiver's declaration
  std::uint64_t conn;       // connection id (stable hash of both ends)
};
/// Routes per outport index (inports have empty lists).
using RouteTable = std::vector<std::vector<Route>>;
using RouteTablePtr = std::shared_ptr<const RouteTable>;

}  // namespace cog::actors

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(cog::actors::RouteTablePtr)
