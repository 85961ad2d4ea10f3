// The model registry read from sok space: a FIND reply decoded by kind, the readings kept
// over time (observe), and the cache that spares re-decoding unchanged records.
#include "pamet/modules/registry.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

MoverModel elbow() { return MoverModel{"E+", "motor/msprings:STATE.arm", {0, 0, 0, 0.2, 0, 0}, {0, 0, 0, 0.9, 0, 0},
                                       {false, false, false, true, false, false}}; }

ActionModel posture(double goal) {
  ActionModel m;
  m.state = "motor/msprings:STATE.arm";
  m.axes = {false, false, false, true, false, false};
  m.area = {0, 0, 0, 0.3, 0, 0};
  m.rewarded = {{goal}, {0.01}};
  m.unrewarded = {{0.0}, {0.2}};
  return m;
}

msg::ModuleInfo module(const std::string& kind, const std::string& name, std::map<std::string, std::string> params,
                       std::string memory = {}, double born = 1) {
  msg::ModuleInfo m;
  m.mutable_spec()->set_kind(kind);
  m.mutable_spec()->set_name(name);
  m.mutable_spec()->set_start_time(born);
  for (const auto& [k, v] : params) (*m.mutable_spec()->mutable_params())[k] = v;
  m.set_param_memory(std::move(memory));
  return m;
}

msg::ControlReply reply(std::vector<msg::ModuleInfo> mods) {
  msg::ControlReply r;
  r.set_ok(true);
  for (auto& m : mods) *r.add_modules() = std::move(m);
  return r;
}

msg::ModuleInfo found_modeller(double found_t) {
  MoverModellerRecord rec;
  rec.model = elbow();
  rec.found_t = found_t;
  rec.r2 = elbow().r2;
  return module("pamet/mover-modeller", "_MvMOD/0x1",
                {{"mover", "E+"}, {"mover_module", "movers/arm"}, {"state", "motor/msprings:STATE.arm"}}, to_bytes(rec));
}

msg::ModuleInfo actor(std::uint64_t version, double goal, bool active = false) {
  ActorRecord rec;
  rec.model = posture(goal);
  rec.version = version;
  rec.active = active;
  auto m = module("pamet/actor", "_PCA/0x2", {{"state", "motor/msprings:STATE.arm"}, {"model", to_hex(to_bytes(posture(0.1)))}},
                  to_bytes(rec), 40);
  auto* c = m.add_connections();  // its VEL.out drives the controller
  c->set_src_module("_PCA/0x2");
  c->set_src_port("VEL.out");
  c->set_dst_module("_CTRL/0x3");
  c->set_dst_port("VEL.in");
  return m;
}

TEST(Registry, AFindReplyIsDecodedByKind) {
  TriggerRecord tr;
  tr.model.stimulus = "touch:STATE.tactile";
  tr.model.actor = "_PCA/0x2";
  tr.model.axes = {false, false, false, true, false, false};
  tr.model.area = {0, 0, 0, 0.4, 0, 0};
  tr.model.stimulus_g = {{0.8}, {0.01}};
  tr.model.background_g = {{0.0}, {0.01}};
  tr.state.background = tr.model.background_g;
  tr.firings = 3;
  const auto r = reply({found_modeller(12.5),
                        module("pamet/controller", "_CTRL/0x3",
                               {{"state", "motor/msprings:STATE.arm"}, {"models", to_hex(to_bytes(elbow()))}, {"movers", "movers/arm/E+"}}),
                        actor(2, 0.7), module("pamet/trigger", "_PTG/0x4", {}, to_bytes(tr)),
                        module("pamet/action-modeller", "_PCMod/0x5", {{"state", "motor/msprings:STATE.arm"}}),
                        module("pamet/trigger-modeller", "_PTMod/0x6", {{"actor", "_PCA/0x2"}, {"stimulus", "touch:STATE.tactile"}}),
                        module("accumulator", "other", {})});
  std::vector<std::string> problems;
  const auto reg = registry_of(r, &problems);
  EXPECT_TRUE(problems.empty());
  ASSERT_EQ(reg.movers.count("_MvMOD/0x1"), 1u);
  EXPECT_EQ(reg.movers.at("_MvMOD/0x1").mover_module, "movers/arm");
  EXPECT_TRUE(reg.mover_diag.at("_MvMOD/0x1").found);
  EXPECT_EQ(reg.mover_diag.at("_MvMOD/0x1").found_t, 12.5);
  ASSERT_EQ(reg.controllers.count("_CTRL/0x3"), 1u);
  EXPECT_EQ(reg.controllers.at("_CTRL/0x3").axes, elbow().axes);
  EXPECT_EQ(reg.controllers.at("_CTRL/0x3").movers, std::vector<std::string>{"movers/arm/E+"});
  ASSERT_EQ(reg.actors.count("_PCA/0x2"), 1u);
  const auto& a = reg.actors.at("_PCA/0x2");
  EXPECT_EQ(a.version, 2u);
  EXPECT_EQ(a.model.rewarded.mean, std::vector<double>{0.7});  // the record's model, not the spawn's
  EXPECT_EQ(a.controller, "_CTRL/0x3");                          // from its connection
  ASSERT_EQ(reg.triggers.count("_PTG/0x4"), 1u);
  EXPECT_EQ(reg.triggers.at("_PTG/0x4").actor, "_PCA/0x2");
  EXPECT_EQ(reg.triggers.at("_PTG/0x4").firings, 3);
  EXPECT_TRUE(reg.action_modelled_states.count("motor/msprings:STATE.arm"));
  EXPECT_TRUE(reg.trigger_modelled.count("_PCA/0x2|touch:STATE.tactile"));
  EXPECT_EQ(reg.born.at("_PCA/0x2"), 40);
  EXPECT_EQ(reg.born.count("other"), 0u);

  // A record that does not decode leaves its module out, named; the rest is read.
  auto bad = actor(2, 0.7);
  bad.set_param_memory(bad.param_memory().substr(0, 30));
  const auto partial = registry_of(reply({bad, found_modeller(1)}), &problems);
  EXPECT_EQ(partial.actors.size(), 0u);
  EXPECT_EQ(partial.movers.size(), 1u);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind("_PCA/0x2: ", 0), 0u) << problems[0];
}

TEST(Registry, ObserveKeepsWhatLeftAndLogsWhatChanged) {
  ModelRegistry kept;
  auto searching = module("pamet/mover-modeller", "_MvMOD/0x9", {{"mover", "Sa+"}, {"state", "motor/msprings:STATE.hand"}});
  observe(kept, registry_of(reply({searching, actor(1, 0.5)})), 50);
  ASSERT_EQ(kept.events.size(), 1u);
  EXPECT_EQ(kept.events[0].what, "action-model");
  EXPECT_EQ(kept.events[0].t, 40);  // when it was spawned
  // The searching modeller left (it gave up); the actor's model was merged (version 2).
  observe(kept, registry_of(reply({actor(2, 0.6), found_modeller(55)})), 60);
  EXPECT_TRUE(kept.mover_diag.at("_MvMOD/0x9").gave_up);
  EXPECT_EQ(kept.actors.at("_PCA/0x2").version, 2u);
  std::vector<std::string> what;
  for (const auto& e : kept.events) what.push_back(e.what);
  EXPECT_EQ(what, (std::vector<std::string>{"action-model", "mover-model", "mover-gave-up", "action-merge"}));
  // The actor left sok space (its deadline passed): expired, still reported.
  observe(kept, registry_of(reply({found_modeller(55)})), 70);
  EXPECT_TRUE(kept.actors.at("_PCA/0x2").expired);
  EXPECT_FALSE(kept.actors.at("_PCA/0x2").active);
  EXPECT_EQ(kept.events.back().what, "actor-expired");
  EXPECT_EQ(kept.movers.size(), 1u);
}

TEST(Registry, TheCacheDecodesOnlyRecordsThatChanged) {
  RecordCache cache;
  const auto first = registry_of(reply({found_modeller(5)}), nullptr, &cache);
  const auto again = registry_of(reply({found_modeller(5)}), nullptr, &cache);
  EXPECT_EQ(first.mover_diag.at("_MvMOD/0x1").record, again.mover_diag.at("_MvMOD/0x1").record);  // one decoding
  const auto changed = registry_of(reply({found_modeller(6)}), nullptr, &cache);
  EXPECT_NE(changed.mover_diag.at("_MvMOD/0x1").record, first.mover_diag.at("_MvMOD/0x1").record);
  EXPECT_EQ(changed.mover_diag.at("_MvMOD/0x1").found_t, 6);
}

// With known_params the node leaves out memory the reader holds: the cache supplies it, a
// reading equals the full one, and memory left out that the reader never held is a problem
// named for that module (not a crash, not a wrong model).
TEST(Registry, MemoryLeftOutAsUnchangedComesFromTheCache) {
  RecordCache cache;
  auto full = found_modeller(5);
  full.set_param_version(7);
  const auto first = registry_of(reply({full}), nullptr, &cache);
  EXPECT_EQ(find_request("_", cache).known_params().at("_MvMOD/0x1"), 7u);
  auto left_out = full;
  left_out.clear_param_memory();
  left_out.set_param_memory_unchanged(true);
  std::vector<std::string> problems;
  const auto again = registry_of(reply({left_out}), &problems, &cache);
  EXPECT_TRUE(problems.empty());
  ASSERT_TRUE(again.movers.count("_MvMOD/0x1"));
  EXPECT_EQ(again.mover_diag.at("_MvMOD/0x1").found_t, 5);
  EXPECT_EQ(again.mover_diag.at("_MvMOD/0x1").record, first.mover_diag.at("_MvMOD/0x1").record);
  left_out.set_param_version(8);  // a version this reader never held
  const auto wrong = registry_of(reply({left_out}), &problems, &cache);
  EXPECT_FALSE(wrong.movers.count("_MvMOD/0x1"));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("_MvMOD/0x1"), std::string::npos) << problems[0];
  registry_of(reply({}), nullptr, &cache);  // a whole answer without it: the copy goes
  EXPECT_TRUE(find_request("_", cache).known_params().empty());
}

}  // namespace
}  // namespace cog::pamet
