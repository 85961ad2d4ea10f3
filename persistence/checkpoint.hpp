#pragma once
// A checkpoint of sok space (thesis §2.7 "Dump and Restore"): per module its spec,
// outgoing connections and parameter memory, plus the model registry and the robot's
// age, taken as one snapshot. CheckpointBuilder stages one incrementally, record by
// record as module actors answer, so that gathering never stalls a control loop; the
// store then commits the staged bytes in one atomic write.
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "messages/checkpoint.pb.h"

namespace cog::persistence {

/// Largest serialized ModuleRecord or model accepted (bytes).
inline constexpr std::size_t kMaxRecordBytes = 64u << 20;

/// One snapshot as the caller sees it.
struct Checkpoint {
  msg::CheckpointMeta meta;                   // id and module_count are set by the store
  std::vector<msg::ModuleRecord> modules;     // load() returns them sorted by spec.name
  std::map<std::string, std::string> models;  // model registry: name -> serialized model
  std::string age_state;                      // opaque robot-age clock state (rate, intervals); may be empty
};

/// Refuses (cog::InputError, one line) a record a checkpoint cannot hold: empty kind or
/// name, non-finite start time, a connection not leaving this module or with an empty
/// port, or a serialized size above kMaxRecordBytes.
void validate_record(const msg::ModuleRecord& rec);

/// Stages one checkpoint in memory. Each add_* validates and serializes at once, so bad
/// input is refused when it arrives and commit only writes bytes.
class CheckpointBuilder {
 public:
  /// A snapshot taken at robot time robot_time_s (s, finite, >= 0), wall-clock time
  /// wall_time_unix_ms (ms since the Unix epoch, >= 0; data, never read here) and robot
  /// age age_days (days, finite, >= 0).
  CheckpointBuilder(double robot_time_s, std::int64_t wall_time_unix_ms, double age_days,
                    std::string note = {});
  /// A builder holding all of cp (its meta's id and module_count are ignored).
  static CheckpointBuilder from(const Checkpoint& cp);

  /// Declares modules that must report before commit; add_module then refuses others.
  void expect(const std::vector<std::string>& names);
  /// Stages one module record; refuses an invalid record, a repeated name, or a name
  /// outside the expected set.
  void add_module(const msg::ModuleRecord& rec);
  /// Stages one model of the registry; refuses an empty or repeated name, or > kMaxRecordBytes.
  void add_model(const std::string& name, std::string bytes);
  /// Sets the opaque robot-age clock state.
  void set_age_state(std::string bytes);

  /// Expected modules that have not reported yet, sorted.
  std::vector<std::string> missing() const;
  /// True when every expected module has reported.
  bool complete() const { return missing_count_ == 0; }
  /// Modules staged so far.
  std::size_t module_count() const { return modules_.size(); }
  /// Bytes staged so far (serialized records, models and age state).
  std::size_t staged_bytes() const { return staged_bytes_; }
  /// The meta as it stands (id 0, module_count = modules staged so far).
  msg::CheckpointMeta meta() const;

  /// Serialized records by module name.
  const std::map<std::string, std::string>& module_bytes() const { return modules_; }
  /// Models by name.
  const std::map<std::string, std::string>& models() const { return models_; }
  /// The age state.
  const std::string& age_state() const { return age_state_; }

 private:
  msg::CheckpointMeta meta_;
  std::map<std::string, std::string> modules_;
  std::map<std::string, std::string> models_;
  std::string age_state_;
  std::set<std::string> expected_;
  std::size_t missing_count_ = 0;
  std::size_t staged_bytes_ = 0;
};

/// Kinds named by cp's modules for which is_known(kind) is false: sorted, each once.
/// The integrator refuses a restore naming any of them before spawning anything.
std::vector<std::string> unknown_kinds(const Checkpoint& cp,
                                       const std::function<bool(const std::string&)>& is_known);

/// Predicate on a module name: is a module of that name already running outside cp.
using IsRunning = std::function<bool(const std::string&)>;

/// Connections of cp whose destination module is neither in cp nor running (is_running
/// may be empty: nothing runs), in record order. A partial checkpoint (some modules
/// only) can connect to modules that run already.
std::vector<msg::Connection> dangling_connections(const Checkpoint& cp, const IsRunning& is_running = {});

/// Throws cog::InputError naming the unknown kinds and dangling connections of cp, if
/// any; the integrator calls it before spawning anything.
void require_restorable(const Checkpoint& cp, const std::function<bool(const std::string&)>& is_known,
                        const IsRunning& is_running = {});

}  // namespace cog::persistence
