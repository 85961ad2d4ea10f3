#include "persistence/checkpoint.hpp"

#include <cmath>
#include <sstream>

#include "common/check.hpp"

namespace cog::persistence {

void validate_record(const msg::ModuleRecord& rec) {
  const auto& spec = rec.spec();
  COG_REQUIRE(!spec.name().empty(), "checkpoint: module record without a name (kind '" << spec.kind() << "')");
  COG_REQUIRE(!spec.kind().empty(), "checkpoint: module '" << spec.name() << "' has no kind");
  COG_REQUIRE(std::isfinite(spec.start_time()),
              "checkpoint: module '" << spec.name() << "' has a non-finite start time");
  for (const auto& c : rec.connections()) {
    COG_REQUIRE(c.src_module() == spec.name(),
                "checkpoint: module '" << spec.name() << "' records a connection leaving '" << c.src_module()
                                       << "' (records hold outgoing connections only)");
    COG_REQUIRE(!c.src_port().empty() && !c.dst_module().empty() && !c.dst_port().empty(),
                "checkpoint: module '" << spec.name() << "' has a connection with an empty port or module ("
                                       << c.src_port() << " -> " << c.dst_module() << "." << c.dst_port() << ")");
  }
  COG_REQUIRE(rec.ByteSizeLong() <= kMaxRecordBytes,
              "checkpoint: module '" << spec.name() << "' record is " << rec.ByteSizeLong()
                                     << " bytes, above the limit of " << kMaxRecordBytes);
}

CheckpointBuilder::CheckpointBuilder(double robot_time_s, std::int64_t wall_time_unix_ms, double age_days,
                                     std::string note) {
  COG_REQUIRE(std::isfinite(robot_time_s) && robot_time_s >= 0,
              "checkpoint: robot time must be finite and >= 0 s, got " << robot_time_s);
  COG_REQUIRE(wall_time_unix_ms >= 0, "checkpoint: wall time must be >= 0 ms, got " << wall_time_unix_ms);
  COG_REQUIRE(std::isfinite(age_days) && age_days >= 0,
              "checkpoint: robot age must be finite and >= 0 days, got " << age_days);
  meta_.set_robot_time_s(robot_time_s);
  meta_.set_wall_time_unix_ms(wall_time_unix_ms);
  meta_.set_age_days(age_days);
  meta_.set_note(std::move(note));
}

CheckpointBuilder CheckpointBuilder::from(const Checkpoint& cp) {
  CheckpointBuilder b(cp.meta.robot_time_s(), cp.meta.wall_time_unix_ms(), cp.meta.age_days(), cp.meta.note());
  for (const auto& r : cp.modules) b.add_module(r);
  for (const auto& [name, bytes] : cp.models) b.add_model(name, bytes);
  b.set_age_state(cp.age_state);
  return b;
}

void CheckpointBuilder::expect(const std::vector<std::string>& names) {
  std::set<std::string> want(expected_);
  for (const auto& n : names) {
    COG_REQUIRE(!n.empty(), "checkpoint: an expected module name is empty");
    want.insert(n);
  }
  std::size_t missing = 0;
  for (const auto& n : want) missing += modules_.count(n) ? 0 : 1;
  for (const auto& [n, bytes] : modules_) {
    COG_REQUIRE(want.count(n), "checkpoint: module '" << n << "' already staged is not in the expected set");
  }
  expected_ = std::move(want);
  missing_count_ = missing;
}

void CheckpointBuilder::add_module(const msg::ModuleRecord& rec) {
  validate_record(rec);
  const std::string& name = rec.spec().name();
  COG_REQUIRE(!modules_.count(name), "checkpoint: module '" << name << "' staged twice");
  COG_REQUIRE(expected_.empty() || expected_.count(name),
              "checkpoint: module '" << name << "' is not among the expected modules");
  std::string bytes;
  COG_CHECK(rec.SerializeToString(&bytes), "serializing module record '" << name << "'");
  staged_bytes_ += bytes.size();
  modules_.emplace(name, std::move(bytes));
  if (!expected_.empty()) --missing_count_;
}

void CheckpointBuilder::add_model(const std::string& name, std::string bytes) {
  COG_REQUIRE(!name.empty(), "checkpoint: a model of the registry has an empty name");
  COG_REQUIRE(!models_.count(name), "checkpoint: model '" << name << "' staged twice");
  COG_REQUIRE(bytes.size() <= kMaxRecordBytes, "checkpoint: model '" << name << "' is " << bytes.size()
                                                                      << " bytes, above the limit of " << kMaxRecordBytes);
  staged_bytes_ += bytes.size();
  models_.emplace(name, std::move(bytes));
}

void CheckpointBuilder::set_age_state(std::string bytes) {
  COG_REQUIRE(bytes.size() <= kMaxRecordBytes, "checkpoint: age state is " << bytes.size() << " bytes, above the limit");
  staged_bytes_ = staged_bytes_ - age_state_.size() + bytes.size();
  age_state_ = std::move(bytes);
}

std::vector<std::string> CheckpointBuilder::missing() const {
  std::vector<std::string> out;
  for (const auto& n : expected_)
    if (!modules_.count(n)) out.push_back(n);
  return out;
}

msg::CheckpointMeta CheckpointBuilder::meta() const {
  msg::CheckpointMeta m = meta_;
  m.set_id(0);
  m.set_module_count(static_cast<std::uint32_t>(modules_.size()));
  return m;
}

std::vector<std::string> unknown_kinds(const Checkpoint& cp,
                                       const std::function<bool(const std::string&)>& is_known) {
  std::set<std::string> unknown;
  for (const auto& r : cp.modules)
    if (!is_known(r.spec().kind())) unknown.insert(r.spec().kind());
  return {unknown.begin(), unknown.end()};
}

std::vector<msg::Connection> dangling_connections(const Checkpoint& cp, const IsRunning& is_running) {
  std::set<std::string> names;
  for (const auto& r : cp.modules) names.insert(r.spec().name());
  std::vector<msg::Connection> out;
  for (const auto& r : cp.modules)
    for (const auto& c : r.connections())
      if (!names.count(c.dst_module()) && !(is_running && is_running(c.dst_module()))) out.push_back(c);
  return out;
}

void require_restorable(const Checkpoint& cp, const std::function<bool(const std::string&)>& is_known,
                        const IsRunning& is_running) {
  auto kinds = unknown_kinds(cp, is_known);
  auto dangling = dangling_connections(cp, is_running);
  if (kinds.empty() && dangling.empty()) return;
  std::ostringstream os;
  os << "refusing to restore checkpoint " << cp.meta.id() << ":";
  if (!kinds.empty()) {
    os << " unknown module kind" << (kinds.size() > 1 ? "s" : "");
    for (std::size_t i = 0; i < kinds.size(); ++i) os << (i ? ", '" : " '") << kinds[i] << "'";
    if (!dangling.empty()) os << ";";
  }
  if (!dangling.empty()) {
    const auto& c = dangling.front();
    os << " " << dangling.size() << " connection" << (dangling.size() > 1 ? "s" : "")
       << " to modules neither in the checkpoint nor running (first " << c.src_module() << "." << c.src_port() << " -> "
       << c.dst_module() << "." << c.dst_port() << ")";
  }
  throw InputError(os.str());
}

}  // namespace cog::persistence
