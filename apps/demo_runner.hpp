#pragma once
// The demo's parallel runner: each stage is a child process of the `cog` binary (its
// stdout, the stage's JSON, into DIR/<file>.json; its stderr into DIR/<file>.log), at
// most `lanes` at once, started longest first (apps/demo_schedule.hpp).
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cog::apps {

/// One stage of the demo: the command line of its child and what the scheduler needs.
struct ChildStage {
  std::string key;                // its row in the summary, e.g. "pointing (Cog)"
  std::string description;        // said on its start line
  std::vector<std::string> args;  // the child's arguments after the binary, e.g. {"experiment", "pointing", "--json"}
  double expected_s = 0;          // its expected wall time on one core (s), measured
};

/// What became of a stage: its JSON, or {"failed": why, "log": path}; its wall time and
/// its child's CPU time (user + system), in s.
struct StageOutcome {
  bool ok = false;
  nlohmann::json json;
  double wall_s = 0, cpu_s = 0;
};

/// A stage key as a file name: lowercase letters and digits, the rest one '-'
/// ("movers (Cog, fast)" -> "movers-cog-fast").
std::string stage_file_stem(const std::string& key);

/// Runs the stages as children of `binary` (which must be a `cog`), at most `lanes` (>= 1)
/// at once, started in start_order; writes DIR/<stem>.json and .log for each (DIR is made);
/// prints "[demo] start KEY ..." and "[demo] KEY done in ..." (or "FAILED") lines to
/// `progress`. A failing child fails only its own stage. Outcomes in the stages' order.
/// While it runs it reaps every child of this process.
std::vector<StageOutcome> run_child_stages(const std::string& binary, const std::vector<ChildStage>& stages,
                                           int lanes, const std::string& dir, std::ostream& progress);

/// The summary table, one row per stage in the stages' order: body, criteria held,
/// rewards, robot time, metrics; a failed stage's row says FAILED, why, and its log.
void print_summary(const std::vector<ChildStage>& stages, const std::vector<StageOutcome>& outcomes, std::ostream& out);

/// Whether a stage's JSON met every criterion it lists ("criteria": {name: bool}); a stage
/// with none meets them, a non-boolean is a miss.
bool criteria_met(const nlohmann::json& stage);

/// The demo once its stage table is made: run_child_stages, then (when `json`) every
/// stage's JSON as one object, then the summary, all to `out`. Returns the exit status:
/// 0 when every stage succeeded and met its criteria, 1 otherwise (a line names the
/// stages that missed one).
int run_demo(const std::string& binary, const std::vector<ChildStage>& stages, int lanes, const std::string& dir,
             bool json, std::ostream& out);

}  // namespace cog::apps
