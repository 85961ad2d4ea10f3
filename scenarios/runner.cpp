#include "scenarios/runner.hpp"

#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "common/check.hpp"
#include "devices/modules/devices_kinds.hpp"
#include "pamet/modules/kinds.hpp"
#include "pamet/modules/registry.hpp"
#include "perception/modules/perception_kinds.hpp"
#include "scenarios/report.hpp"
#include "scenarios/robot_plan.hpp"
#include "scenarios/trainer_module.hpp"

namespace cog::pamet {

const actors::KindRegistry& scenario_kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    actors::register_generic_kinds(r);
    register_pamet_kinds(r);
    devices::register_body_kinds(r);
    perception::register_perception_kinds(r);
    register_trainer_kind(r);
    return r;
  }();
  return reg;
}

namespace {

using scenario::Scenario;

// $COG_SCENARIO_RECORD=DIR: the body's arm, hand and tactile channels (what emo/happy
// sums), emo/happy's reward, the visual features and the body's other streams (Cog: the
// torso's encoders, eye/vision's tracker) as CSV (time, values), one file each, for plots.
void record_streams(actors::Runtime& rt, const BodyPorts& body, const std::string& dir) {
  auto must = [](const msg::ControlReply& r, const std::string& what) { actors::require_ok(r, "scenario: recording " + what); };
  std::map<std::string, std::string> streams = body.streams;
  streams["arm"] = body.arm;
  streams["hand"] = body.hand;
  streams["tactile"] = body.tactile;
  streams["happy"] = "emo/happy:STATE.reward";
  if (!body.visual.empty()) streams["features"] = body.visual;
  for (const auto& [name, port] : streams) {
    const std::string rec = "record/" + name, file = dir + "/" + name + ".csv";
    std::filesystem::remove(file);  // the recorder appends; a run's files hold that run
    must(rt.spawn("recorder", rec, {{"file", file}}), rec);
    must(rt.connect(port, rec + ":STATE.in"), rec);
  }
}

// The trainer's parameter memory as JSON ({"progress": ...} or {"result": ...}; {} before).
nlohmann::json trainer_memory(actors::Runtime& rt) {
  auto r = find_request(kTrainerKind);
  const auto reply = rt.control(r);
  actors::require_ok(reply, "reading the trainer");
  for (const auto& m : reply.modules())
    if (m.spec().name() == kTrainerKind && !m.param_memory().empty()) return nlohmann::json::parse(m.param_memory());
  return nlohmann::json::object();
}

void save_db(actors::Runtime& rt, const std::string& dir, nlohmann::json& result) {
  msg::ControlRequest req;
  req.set_op(msg::ControlRequest::DUMP);
  req.set_db(std::filesystem::absolute(dir).lexically_normal().string());
  const auto reply = rt.control(req);
  actors::require_ok(reply, "checkpoint into " + dir);
  result["db"] = {{"dir", dir}, {"checkpoint_id", reply.checkpoint_id()}, {"via", "runtime DUMP"}};
}

}  // namespace

nlohmann::json run_scenario(const Scenario& file, const ScenarioOptions& o) {
  validate(file);
  const auto body = body_kind(file, o.body);
  const Scenario s = for_body(file, body);
  if (body == kCogBody)
    for (const auto& p : s.phases())
      for (const auto& r : p.rules())
        COG_REQUIRE(!r.has_guide() || r.guide().posture().group() == "arm",
                    "scenario " << s.name() << ": phase '" << p.name() << "': the trainer can guide only the arm of the cog body");
  auto cfg = robot_config(file, body, o.fast, o.seed);
  if (!o.groups.empty()) cfg.groups = o.groups;
  if (!o.stimuli.empty()) cfg.stimuli = o.stimuli;
  actors::RuntimeOptions ro;
  ro.node_name = "cog";
  ro.seed = o.seed;
  ro.deterministic = true;
  actors::Runtime rt(ro, scenario_kinds());
  const auto robot = plan_robot(cfg);
  if (o.restore.empty()) {
    rt.build(robot.plan);
  } else {  // the robot that learned before: its checkpoint, and a new trainer for this lesson
    msg::ControlRequest req;
    req.set_op(msg::ControlRequest::RESTORE);
    req.set_db(std::filesystem::absolute(o.restore).lexically_normal().string());
    actors::require_ok(rt.control(req), "scenario " + s.name() + ": restoring " + o.restore);
    const auto body_module = body == kCogBody ? "sim/world" : "body";
    const auto found = rt.control(actors::module_request(msg::ControlRequest::FIND, body_module));
    COG_REQUIRE(found.ok() && found.modules_size() > 0,
                "scenario " << s.name() << ": the checkpoint in " << o.restore << " holds no " << body << " robot (no "
                            << body_module << ")");
    if (rt.control(actors::module_request(msg::ControlRequest::FIND, kTrainerKind)).modules_size() > 0)
      actors::require_ok(rt.control(actors::module_request(msg::ControlRequest::EXIT, kTrainerKind)),
                         "scenario " + s.name() + ": the earlier lesson's trainer");
    rt.run();
  }
  if (const char* dir = std::getenv("COG_SCENARIO_RECORD")) record_streams(rt, robot.ports, dir);
  std::string text;
  google::protobuf::TextFormat::PrintToString(file, &text);
  rt.build(trainer_plan(cfg, robot.ports, text, o.fast));

  // The trainer plays the lesson; the harness lets robot time pass until it is done.
  const double total = total_duration(s, o.fast), t_begin = rt.now();
  double next_progress = 0;
  nlohmann::json memory;
  while (true) {
    rt.advance(0.5, robot.ports.tick_s);
    memory = trainer_memory(rt);
    if (memory.contains("result")) break;
    COG_REQUIRE(rt.now() < t_begin + total + 60, "scenario " << s.name() << ": the trainer did not finish its lesson by robot time "
                                                             << rt.now() << " s (its phases last " << total << " s)");
    if (o.progress && rt.now() >= next_progress) {
      const auto reg = read_registry(rt);
      const auto& pr = memory.contains("progress") ? memory["progress"] : nlohmann::json::object();
      *o.progress << "\r[" << s.name() << "] robot time " << static_cast<long>(rt.now()) << " s, phase "
                  << pr.value("phase_name", std::string(s.phases(0).name())) << ", learned " << reg.movers.size()
                  << " mover models, " << reg.controllers.size() << " controllers, " << reg.actors.size() << " actors, "
                  << reg.triggers.size() << " triggers";
      if (!reg.transform_diag.empty()) *o.progress << ", " << reg.transformers.size() << " transformers";
      for (const auto& [n, d] : reg.transform_diag)  // how each transform modeller's EM stands
        *o.progress << " (" << d.batches << " EM batches, share " << d.share << ", held-out gain " << d.held_out_gain << ")";
      *o.progress << "   " << std::flush;
      next_progress = rt.now() + total / 20;
    }
  }
  if (o.progress) *o.progress << "\n";
  auto result = memory["result"];
  nlohmann::json statuses = nlohmann::json::object();  // each module's status line at the end
  nlohmann::json refused = nlohmann::json::array();     // what sok space refused pamet
  const auto listing = rt.ls();
  for (const auto& m : listing.modules()) {
    statuses[m.spec().name()] = m.status();
    if (m.status().find("requests refused") != std::string::npos) refused.push_back(m.spec().name() + ": " + m.status());
  }
  result["module_status"] = statuses;
  result["spawn_errors"] = refused;
  if (!o.db.empty()) save_db(rt, o.db, result);
  if (!o.report_html.empty()) {
    write_report(s, read_registry(rt), result, o.report_html);
    result["report"] = o.report_html;
  }
  if (!std::getenv("COG_SCENARIO_SAMPLES")) result.erase("samples");
  return result;
}

}  // namespace cog::pamet
