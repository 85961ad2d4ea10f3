#pragma once
// Inport arbitrators (thesis §2.5): stateful filters run by the module's shell on every
// message an inport receives, before the body sees it. They live in the shell, so a
// body crash loses none of their state. Pure code: no CAF.
//
// Kinds (name, parameters):
//   ""/"pigeonhole"  newest message overwrites the last (the default)
//   "accumulate"     delivers the running sum of all received vectors
//   "filter"         per-connection low-pass; tau=S seconds (default 0.1)
//   "subsumption"    order=srcA:PORT,srcB:PORT (first is strongest); a message from a
//                    stronger connection inhibits weaker ones for inhibit=S (default 0.1)
//   "weighted_sum"   sum of each connection's latest vector times weight.SRC:PORT=W
//                    (default 1); connections silent for stale=S (0.5) drop out
//   "grab"           the first active connection holds the port until it has been
//                    silent for timeout=S (0.06, the thesis' 60 ms)
//   "masked_merge"   MaskedCommand from several senders merged bit by bit, newest wins;
//                    senders silent for stale=S (0.2) drop out
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "actors/payload.hpp"

namespace cog::actors {

using ParamMap = std::map<std::string, std::string>;

class Arbitrator {
 public:
  virtual ~Arbitrator() = default;
  /// The arbitrator's kind name.
  virtual std::string kind() const = 0;
  /// A connection `conn` from `source` ("module:port") was made.
  virtual void connected(std::uint64_t conn, const std::string& source) {}
  /// Connection `conn` was removed.
  virtual void disconnected(std::uint64_t conn) {}
  /// A message arrived on `conn` at robot time `now` (s). Returns what the body should
  /// see now, or nothing (message absorbed or refused). Refused messages are counted.
  virtual std::optional<Payload> offer(std::uint64_t conn, const Payload& p, double now) = 0;
  /// Messages refused so far (wrong shape, NaN, ...).
  std::uint64_t refused() const { return refused_; }

 protected:
  std::uint64_t refused_ = 0;
};

/// Builds an arbitrator by kind; throws cog::InputError naming the kind or parameter
/// when either is unknown or malformed.
std::unique_ptr<Arbitrator> make_arbitrator(const std::string& kind, const ParamMap& params);

/// The kinds make_arbitrator knows.
const char* const* arbitrator_kinds();

}  // namespace cog::actors
