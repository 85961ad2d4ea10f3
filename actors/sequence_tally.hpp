#pragma once
// Accounting of a sequence-numbered stream (the `sequence` → `sequence_check` kinds, and
// any test that must show that nothing was lost, duplicated or reordered). Pure code.
#include <array>
#include <cstdint>
#include <set>
#include <string>

namespace cog::actors {

/// Tallies the numbers one receiver sees. The first number seen is the baseline; after it
/// every number above the highest so far is in order and opens a gap of the numbers it
/// skipped (lost until they arrive); a number inside a gap closes it (reordered, no longer
/// lost); any other number at or below the highest is a duplicate.
class SequenceTally {
 public:
  /// Counts one received number.
  void see(std::uint64_t n);
  std::uint64_t received() const { return received_; }
  /// Numbers skipped and not (yet) received.
  std::uint64_t lost() const { return lost_; }
  std::uint64_t duplicated() const { return duplicated_; }
  std::uint64_t reordered() const { return reordered_; }
  /// The highest number seen (0 before any).
  std::uint64_t highest() const { return highest_; }
  /// "received=R lost=L duplicated=D reordered=O highest=H".
  std::string summary() const;

  /// The counts {received, lost, duplicated, reordered, highest}, to keep across restarts.
  using Counts = std::array<std::uint64_t, 5>;
  Counts counts() const { return {received_, lost_, duplicated_, reordered_, highest_}; }
  /// A tally that goes on from `c` (open gaps are not carried: their late arrivals count
  /// as duplicates).
  static SequenceTally resume(const Counts& c);

 private:
  // Gaps remembered to tell a late arrival from a duplicate; beyond this many the oldest
  // are forgotten (their late arrivals then count as duplicates, their loss stays counted).
  static constexpr std::size_t kMaxGaps = 4096;
  std::uint64_t received_ = 0, lost_ = 0, duplicated_ = 0, reordered_ = 0, highest_ = 0;
  std::set<std::uint64_t> missing_;
};

}  // namespace cog::actors
