#pragma once
// Supervision strategies and restart types, and the pure decisions a supervisor takes when
// one of its children exits: whether to restart, which siblings to stop (in which order)
// and which children to start again. No CAF here; children are identified by their
// position in start order.
#include <cstddef>
#include <string>
#include <vector>

namespace cog::supervision {

/// How the death of one child affects its siblings (OTP names).
enum class Strategy {
  one_for_one,         ///< restart only the child that died
  one_for_all,         ///< stop all other children, then restart all
  rest_for_one,        ///< stop the children started after it, then restart it and them
  simple_one_for_one,  ///< one_for_one over dynamic children made from one template
};

/// When a child that exited is restarted (OTP names).
enum class RestartType {
  permanent,  ///< always restarted
  transient,  ///< restarted only after an abnormal exit (a crash)
  temporary,  ///< never restarted; its spec is dropped when it exits
};

/// Whether a child is a plain worker or a supervisor of its own subtree.
enum class ChildType { worker, supervisor };

/// What an exit reason means to a supervisor: normal, an orderly shutdown, or a crash
/// (every other reason: exception, kill, lost node, an escalating child supervisor).
enum class ExitKind { normal, shutdown, crash };

/// Names as used in messages, logs and `cog sok tree` ("one_for_one", "permanent", ...).
std::string to_string(Strategy x);
std::string to_string(RestartType x);
std::string to_string(ChildType x);
std::string to_string(ExitKind x);

/// Parses the names above; throws cog::InputError naming the bad value otherwise.
Strategy parse_strategy(const std::string& name);
RestartType parse_restart_type(const std::string& name);

/// Supervisor configuration: strategy and restart intensity (more than max_restarts
/// restarts within period_s seconds of actor-clock time make the supervisor give up).
struct SupervisorFlags {
  std::string name = "sup";              ///< the supervisor's own id in tree listings
  Strategy strategy = Strategy::one_for_one;
  int max_restarts = 3;                  ///< R, restarts (>= 0)
  double period_s = 5.0;                 ///< T, seconds (> 0)
  double tree_timeout_s = 1.0;           ///< how long a tree request waits for a child supervisor, seconds (> 0)
};

/// Throws cog::InputError with a clear message if the flags are unusable.
void validate(const SupervisorFlags& flags);

/// OTP's rule: permanent always, transient only after a crash, temporary never.
bool should_restart(RestartType type, ExitKind kind);

/// What the supervisor knows about one child when deciding: its restart type and
/// whether it is running now.
struct ChildView {
  RestartType restart = RestartType::permanent;
  bool running = false;
};

/// The decision after a child exit. Indices are positions in start order.
struct RestartPlan {
  bool restart = false;             ///< true: count one restart against the intensity and run stop + start
  std::vector<std::size_t> stop;    ///< running siblings to stop first, in this order (reverse start order)
  std::vector<std::size_t> start;   ///< children to start afterwards, in this order (start order)
  std::vector<std::size_t> remove;  ///< temporary children whose specs are dropped (the dead one, or stopped siblings)
};

/// Decides what happens after child `dead` (no longer running) exited with `kind`.
/// Follows OTP: one_for_all / rest_for_one stop the affected running siblings in reverse
/// start order, drop the temporary ones, and start every other affected child in start
/// order. Throws cog::InputError if `dead` is out of range.
RestartPlan plan_restart(Strategy strategy, const std::vector<ChildView>& children, std::size_t dead,
                         ExitKind kind);

/// Orderly shutdown: the running children in reverse start order.
std::vector<std::size_t> shutdown_order(const std::vector<ChildView>& children);

}  // namespace cog::supervision
