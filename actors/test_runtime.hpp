#pragma once
// Helpers for tests that drive a deterministic Runtime (header only, tests only).
#include <string>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"

namespace cog::actors::test {

/// A registry of the generic kinds only.
inline const KindRegistry& generic_kinds() {
  static const KindRegistry reg = [] {
    KindRegistry r;
    register_generic_kinds(r);
    return r;
  }();
  return reg;
}

/// Options of a deterministic runtime (test_coordinator, virtual time) on node "test".
inline RuntimeOptions deterministic() {
  RuntimeOptions o;
  o.node_name = "test";
  o.deterministic = true;
  return o;
}

/// Sends the control request `o` about `module` (a shell kill with `shell`) and waits for the reply.
inline msg::ControlReply op(Runtime& rt, msg::ControlRequest::Op o, const std::string& module = {}, bool shell = false) {
  msg::ControlRequest r;
  r.set_op(o);
  r.set_module(module);
  r.set_shell(shell);
  return rt.control(r);
}

}  // namespace cog::actors::test
