#pragma once
// Erlang/OTP-style supervisors on CAF 0.17.
//
// ## Design
//
// A supervisor is an event-based actor that starts children from child specs and
// monitors each one: a down message reports every child exit, normal or not, exactly
// once. (Not links: CAF drops a link when one side sends the other an exit message, which
// is how children are stopped.) Whatever ends a supervisor, even an untrappable kill, its
// cleanup sends each child still running an exit message with the supervisor's own exit
// reason, so no child outlives its supervisor. The decisions are pure code
// (strategy.hpp, restart_intensity.hpp); this actor only carries them out. The one_for_one
// restart path is one down message: decide, record, call the start function, monitor.
//
// Strategies (SupervisorFlags::strategy), when a child dies and is to be restarted:
// - one_for_one: restart that child, in place (same position in start order).
// - one_for_all: stop every other running child in reverse start order, drop the
//   temporary ones, start every child again in start order.
// - rest_for_one: the same, for the dead child and those started after it.
// - simple_one_for_one: one_for_one over dynamic children, all made from the single
//   template spec given at spawn, started at run time with arguments
//   (`start_child` with a caf::message); ids are "<template id>/<n>".
//
// Restart types (ChildSpec::restart), OTP rules on the exit reason: exit_reason::normal is
// `normal`, exit_reason::user_shutdown is `shutdown`, anything else is a crash (an
// exception, kill, an unreachable node, a child supervisor that gave up).
// permanent: always restarted; transient: only after a crash; temporary: never, and its
// spec is dropped. A child that exits without restart keeps its spec (not running) unless
// temporary or dynamic.
//
// Restart intensity: every restart decision (one per death, however many siblings it
// touches, and every retry of a failed start) is recorded at actor-clock time; more than
// max_restarts within period_s seconds and the supervisor stops all its children in
// reverse start order and exits with SupError::max_restart_intensity. Its parent sees a
// crash of a supervisor child and applies its own strategy: escalation. (OTP exits with
// `shutdown` here; this distinct reason counts as a crash, so a transient child supervisor
// is restarted too, and the parent's intensity bounds the escalation.)
//
// Deviations from OTP: children start synchronously (the start function returns a handle;
// there is no init acknowledgement); simple_one_for_one children are stopped one after the
// other in reverse start order, not all at once; restart_child adds to a child's restart
// count (not to the intensity).
//
// A start function that throws or returns an invalid handle during a restart leaves the
// child "restarting" and the supervisor sends itself a retry (counted against the
// intensity), so a child that cannot start, or dies at once, ends in escalation, never in
// a busy loop. At spawn, a failing initial child makes the supervisor stop the children
// already started and exit with SupError::start_failed.
//
// Stopping a child (terminate_child, siblings in one_for_all / rest_for_one, shutdown):
// one at a time, in reverse start order; brutal_kill sends exit_reason::kill; otherwise
// exit_reason::user_shutdown, then wait for its exit, and kill it when its shutdown
// timeout passes on the actor clock (infinity: wait). While stopping, requests wait in the
// mailbox and are answered afterwards, in order; child exits that arrive meanwhile are
// handled afterwards too.
//
// Shutdown: an exit message with a non-normal reason from an actor that is not one of its
// children (its parent supervisor, a link, `send_exit`) makes the supervisor stop all
// children in reverse start order and then exit with that same reason. exit_reason::kill
// cannot be trapped (CAF): the supervisor dies at once and its cleanup kills its children.
// Exit messages with reason normal are ignored.
//
// ## Protocol (request -> reply; errors are caf::error of category "cogsup", SupError)
//
//   (start_child_atom, ChildSpec)   -> (std::string id, caf::actor)   not under simple_one_for_one
//   (start_child_atom, caf::message) -> (std::string id, caf::actor)  simple_one_for_one only,
//                                                                    id "<template id>/<n>"
//   (start_child_atom, std::string id, caf::message) -> (id, caf::actor) the same, named by the
//                                                                    caller (e.g. "_ABC/0x1234abcd")
//   (terminate_child_atom, std::string id) -> caf::ok_atom           stop it; keep its spec
//                                                                    (dropped if temporary or dynamic)
//   (restart_child_atom, std::string id)   -> caf::actor             start a stopped child again
//   (delete_child_atom, std::string id)    -> caf::ok_atom           drop a stopped child's spec
//   (which_children_atom)                  -> std::vector<ChildInfo> in start order
//   (count_children_atom)                  -> ChildCounts
//   (tree_atom)                            -> TreeNode               nested, asks child supervisors
// Refusals change nothing: duplicate_id, unknown_id, already_running, restarting,
// invalid_spec, not_supported (operation not valid for this strategy), start_failed.
//
// Integration: a module shell's ChildSpec::start spawns the shell with a plain
// `parent->spawn(...)` and returns its handle; the supervisor monitors it (and removes a
// link to itself if the start function made one). A node or subsystem supervisor is a
// child made with supervisor_child(). Call add_supervision_types() on the
// actor_system_config so errors render and replies can cross nodes. Everything here is
// for one node; a child on another node is supervised through its remote handle like
// any other (its loss reads as a crash with exit_reason::unreachable).
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <caf/actor.hpp>
#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/allowed_unsafe_message_type.hpp>
#include <caf/atom.hpp>
#include <caf/error.hpp>
#include <caf/local_actor.hpp>
#include <caf/message.hpp>
#include <caf/timespan.hpp>

#include "supervision/strategy.hpp"
#include "supervision/tree.hpp"

namespace cog::supervision {

// -- atoms (CAF 0.17: at most 10 characters) --------------------------------------------

/// (start_child_atom, ChildSpec | caf::message args | std::string id, caf::message args)
/// -> (std::string id, caf::actor).
using start_child_atom = caf::atom_constant<caf::atom("startchild")>;
/// (terminate_child_atom, std::string id) -> caf::ok_atom.
using terminate_child_atom = caf::atom_constant<caf::atom("termchild")>;
/// (restart_child_atom, std::string id) -> caf::actor.
using restart_child_atom = caf::atom_constant<caf::atom("restchild")>;
/// (delete_child_atom, std::string id) -> caf::ok_atom.
using delete_child_atom = caf::atom_constant<caf::atom("delchild")>;
/// (which_children_atom) -> std::vector<ChildInfo>.
using which_children_atom = caf::atom_constant<caf::atom("whichchild")>;
/// (count_children_atom) -> ChildCounts.
using count_children_atom = caf::atom_constant<caf::atom("countchild")>;
/// (tree_atom) -> TreeNode.
using tree_atom = caf::atom_constant<caf::atom("suptree")>;

// -- errors ------------------------------------------------------------------------------

/// Error codes of category "cogsup" (replies to refused requests and exit reasons).
enum class SupError : uint8_t {
  none = 0,
  duplicate_id = 1,       ///< a child with this id exists already
  unknown_id,             ///< no child with this id
  already_running,        ///< the child is running (restart_child / delete_child)
  restarting,             ///< the child waits for a restart retry (delete_child)
  invalid_spec,           ///< the child spec is unusable (empty id, no start function, bad timeout)
  invalid_flags,          ///< supervisor flags unusable (intensity, name, ...)
  not_supported,          ///< the request does not apply to this supervisor's strategy
  start_failed,           ///< the start function threw or returned an invalid handle
  max_restart_intensity,  ///< exit reason: more than R restarts within T seconds
};

/// The error category atom of SupError.
constexpr caf::atom_value sup_error_category = caf::atom("cogsup");

/// Name of a code ("duplicate_id", ...).
std::string to_string(SupError x);

/// A SupError as caf::error (no context).
caf::error make_error(SupError x);

/// A SupError as caf::error whose context holds one clear line for a human.
caf::error make_error(SupError x, std::string text);

/// True if `err` is the SupError `x`.
bool is_error(const caf::error& err, SupError x);

/// The human line stored in a SupError's context, or empty.
std::string error_text(const caf::error& err);

/// Maps a CAF exit reason to what it means to a supervisor (see the design above).
ExitKind classify_exit(const caf::error& reason);

// -- child specs -------------------------------------------------------------------------

/// Starts a child: spawn it from `parent`, the supervisor, and return its
/// handle. Throwing or returning an invalid handle means the start failed.
using StartFn = std::function<caf::actor(caf::local_actor* parent)>;

/// Starts a dynamic child of a simple_one_for_one supervisor with the arguments given
/// in start_child; the same arguments are used again on every restart.
using StartWithArgsFn = std::function<caf::actor(caf::local_actor* parent, const caf::message& args)>;

/// How a child is stopped.
enum class ShutdownMode {
  brutal_kill,  ///< exit_reason::kill at once
  timeout,      ///< exit_reason::user_shutdown, kill after `timeout`
  infinity,     ///< exit_reason::user_shutdown, wait as long as it takes (supervisors)
};

/// Shutdown policy of one child.
struct ShutdownPolicy {
  ShutdownMode mode = ShutdownMode::timeout;
  caf::timespan timeout = std::chrono::seconds(5);  ///< actor-clock time, > 0; used with mode timeout

  /// Kill at once.
  static ShutdownPolicy brutal_kill() { return {ShutdownMode::brutal_kill, caf::timespan{0}}; }
  /// Ask, then kill after `t` of actor-clock time.
  static ShutdownPolicy after(caf::timespan t) { return {ShutdownMode::timeout, t}; }
  /// Ask and wait.
  static ShutdownPolicy infinity() { return {ShutdownMode::infinity, caf::timespan{0}}; }
};

/// What a supervisor needs to start, restart and stop one child.
struct ChildSpec {
  std::string id;                    ///< unique among the supervisor's children, not empty
  StartFn start;                     ///< static children: required
  StartWithArgsFn start_with_args;   ///< simple_one_for_one template: required
  RestartType restart = RestartType::permanent;
  ShutdownPolicy shutdown;           ///< default: user_shutdown, kill after 5 s
  ChildType type = ChildType::worker;
};

/// Throws cog::InputError with a clear message if the spec is unusable (empty id, no
/// start function for its use, timeout <= 0). `dynamic_template`: checked as the
/// simple_one_for_one template (needs start_with_args).
void validate(const ChildSpec& spec, bool dynamic_template = false);

/// A worker spec.
ChildSpec worker(std::string id, StartFn start, RestartType restart = RestartType::permanent,
                 ShutdownPolicy shutdown = {});

/// A spec whose start spawns a child supervisor with `flags` (its name becomes `id`) and
/// `children`; shutdown infinity, as OTP does for supervisors. Validates eagerly (throws
/// cog::InputError).
ChildSpec supervisor_child(std::string id, SupervisorFlags flags, std::vector<ChildSpec> children,
                           RestartType restart = RestartType::permanent);

/// One row of which_children.
struct ChildInfo {
  std::string id;
  caf::actor actor;   ///< invalid while the child is not running
  ChildType type = ChildType::worker;
  RestartType restart = RestartType::permanent;
  uint32_t restarts = 0;  ///< times the supervisor restarted this child (restart_child included)
};

/// Serialization for CAF (field order is the wire format).
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChildInfo& x) {
  return f(x.id, x.actor, x.type, x.restart, x.restarts);
}

// -- spawning ----------------------------------------------------------------------------

/// Spawns a root supervisor. simple_one_for_one takes exactly one spec, the template.
/// Throws cog::InputError (nothing spawned) on invalid flags or specs or duplicate ids.
caf::actor spawn_supervisor(caf::actor_system& sys, SupervisorFlags flags, std::vector<ChildSpec> children);

/// Spawns a supervisor from inside another actor (e.g. a parent supervisor's start
/// function). Same checks as above.
caf::actor spawn_supervisor(caf::local_actor* parent, SupervisorFlags flags, std::vector<ChildSpec> children);

/// Registers SupError rendering and the reply types (ChildInfo, TreeNode, ChildCounts)
/// with a config, before the actor_system is made.
void add_supervision_types(caf::actor_system_config& cfg);

}  // namespace cog::supervision

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(cog::supervision::ChildSpec)
