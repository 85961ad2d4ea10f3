#pragma once
// A chaos run with message accounting (issue 15): a 3-node rack of real `cog node`
// processes on loopback, a sequence-numbered stream on every link (n1→n2, n2→n3, n3→n1
// and one inside each node), and for a while random SIGKILLs of bodies (`sok kill`), of
// shells (`sok kill --shell`) and of a whole node, which comes back with `--restore` from
// its periodic checkpoint. Each receiver (`sequence_check file=…`) appends what it gets to
// a file the harness tails; tests/chaos_ledger.* turns the records into each link's
// figures. Used by chaos_bench (minutes, `make bench`) and chaos_process_test (short).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/chaos_ledger.hpp"

namespace cog::testing {

/// What a chaos run does.
struct ChaosOptions {
  std::string name = "chaos";          // its scratch folder's name
  double seconds = 40;                 // wall s of faults (the run takes longer: setup and drain)
  std::uint64_t seed = 1;              // the faults' order, kinds and targets
  double rate_hz = 50;                 // numbers a second on each link
  double checkpoint_every_min = 0.05;  // each node's periodic checkpoint (robot minutes: 3 s)
  double node_gap_s = 15;              // wall s at least between two node kills (and before the first)
  double settle_s = 1;                 // stream s every link must advance between two faults
  double node_share = 0.25;            // chance that a fault, once node_gap_s allows it, is a node's
  double node_down_s = 2;              // wall s a killed node stays down after its peers saw it go
};

/// One node's loss and return.
struct NodeLoss {
  std::string node;
  std::vector<std::string> peers;    // the nodes that saw it go
  std::vector<double> detect_s;      // SIGKILL → "peer NODE lost" on each of `peers` (wall s)
  double restore_s = 0;              // restart → restored and connected to every peer (wall s)
  double down_s = 0;                 // SIGKILL → restored (wall s)
};

/// Everything a run measured.
struct ChaosResult {
  ChaosOptions options;
  std::vector<LinkSpec> links;
  std::vector<LinkLedger> ledgers;  // one per link
  std::vector<std::string> check_status;  // each receiver's own tally at the end (rolled back by restores)
  std::vector<Fault> faults;
  std::vector<NodeLoss> losses;
  std::vector<std::string> problems;  // what the harness could not do (a refused kill, a stalled link)
  double wall_s = 0;
  /// The run as JSON (options, per-link figures and windows, faults, node losses, problems).
  nlohmann::json to_json() const;
};

/// Runs the chaos (blocks for about options.seconds + setup and drain).
ChaosResult run_chaos(const ChaosOptions& options);

}  // namespace cog::testing
