#pragma once
// The accounting of a chaos run (tests/chaos_run.*): from what a receiver recorded on a
// sequence-numbered link, the faults the harness made and the sender's last number, what
// was sent, delivered, lost, duplicated, replayed and reordered, and each loss window with
// the fault that explains it. Pure code (no processes), unit-tested in chaos_ledger_test.
#include <cstdint>
#include <string>
#include <vector>

namespace cog::testing {

/// One number a receiver recorded, and when the harness read it (wall s since the run began).
struct Arrival {
  std::uint64_t n = 0;
  double at_s = 0;
};

/// A fault the harness made, in force from `from_s` (the kill) to `to_s` (the kill's reply
/// for a body or shell; for a node, the end of its restore with every peer back), wall s.
struct Fault {
  enum class Kind { body, shell, node };
  Kind kind = Kind::body;
  std::string target;  // module name (body, shell) or node name (node)
  double from_s = 0, to_s = 0;
};
/// "body", "shell" or "node".
std::string kind_name(Fault::Kind k);

/// A link: a `sequence` module on one node streaming to a `sequence_check` on another (or
/// the same) node at `rate_hz` numbers a second.
struct LinkSpec {
  std::string name, src, dst, src_node, dst_node;
  double rate_hz = 50;
};

/// A run of numbers sent and never delivered: `count` numbers from `first` (`seconds` of
/// the stream at its rate), between the arrivals the harness read at `after_s` and
/// `before_s`; `cause` is the fault on the link's ends in force then ("node n3", "shell
/// NAME", "body NAME") or "live" when none was — a loss between live modules.
struct LossWindow {
  std::uint64_t first = 0, count = 0;
  double seconds = 0, after_s = 0, before_s = 0;
  std::string cause;
};

/// A link's figures. Numbers count from the first one the receiver got (the ones the
/// sender emitted before its connection was made went nowhere by design).
struct LinkLedger {
  std::uint64_t sent = 0;        // distinct numbers the sender emitted from the first delivered on
  std::uint64_t delivered = 0;   // distinct numbers that arrived
  std::uint64_t lost = 0;        // sent and never delivered (the windows' total)
  std::uint64_t duplicated = 0;  // arrivals of a number already delivered, no restore explaining them
  std::uint64_t replayed = 0;    // the same, re-sent by a sender whose node came back from a checkpoint
  std::uint64_t reordered = 0;   // first arrivals below a higher number already delivered
  std::vector<LossWindow> windows;
  /// Numbers lost in windows of cause "live" or "body" (nothing should be: a body's kill
  /// leaves its shell, connections and parameter memory in place).
  std::uint64_t lost_between_live() const;
};

/// Seconds after a sender's node is back during which a jump back of its numbers is the
/// replay of what followed its checkpoint (its restore's messages reach the receiver late).
constexpr double kReplaySlackS = 30;
/// Seconds either side of a fault's span within which a loss window is put down to it (the
/// harness reads the records every few tens of milliseconds, and its tool calls take time).
constexpr double kCauseSlackS = 0.5;

/// The ledger of `link` from the receiver's record (in arrival order), the faults of the
/// run and `next`, the sender's next number at the end (it emitted 0 … next - 1).
LinkLedger account(const LinkSpec& link, const std::vector<Arrival>& arrivals, std::uint64_t next,
                   const std::vector<Fault>& faults);

}  // namespace cog::testing
