#include "pamet/serialize.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::pamet {
namespace {

MoverModel a_mover() { return MoverModel{"E+", "STATE.arm", {0, 0.02}, {0.08, 0.82}, {false, true}}; }

ActionModel an_action() {
  ActionModel m;
  m.kind = ActionKind::kPositionParameter;
  m.state = "STATE.arm";
  m.goal_state = "STATE.gaze";
  m.axes = {true, false, true};
  m.area = {0.3, 0.01, 0.2};
  m.rewarded = {{0.1, -0.2}, {0.01, 0.02}};
  m.unrewarded = {{0.0, 0.0}, {0.5, 0.5}};
  m.merges = 3;
  return m;
}

TriggerModel a_trigger() {
  TriggerModel m;
  m.basis = TriggerBasis::kRewardCoincident;
  m.stimulus = "STATE.features";
  m.actor = "_PCA/0x2F788AD2";
  m.axes = {true, true, false};
  m.area = {0.4, 0.3, 0.0};
  m.stimulus_g = {{0.9, 0.1}, {0.01, 0.02}};
  m.background_g = {{0.4, 0.4}, {0.1, 0.1}};
  m.p_t = 0.03;
  m.lag_s = -0.5;
  return m;
}

TEST(Serialize, RoundTrips) {
  const auto mv = mover_model_from_bytes(to_bytes(a_mover()));
  EXPECT_EQ(mv.mover, "E+");
  EXPECT_EQ(mv.m, a_mover().m);
  EXPECT_EQ(mv.axes, a_mover().axes);
  const auto ac = action_model_from_bytes(to_bytes(an_action()));
  EXPECT_EQ(ac.kind, ActionKind::kPositionParameter);
  EXPECT_EQ(ac.goal_state, "STATE.gaze");
  EXPECT_EQ(ac.rewarded.mean, an_action().rewarded.mean);
  EXPECT_EQ(ac.unrewarded.var, an_action().unrewarded.var);
  EXPECT_EQ(ac.merges, 3u);
  const auto tr = trigger_model_from_bytes(to_bytes(a_trigger()));
  EXPECT_EQ(tr.basis, TriggerBasis::kRewardCoincident);
  EXPECT_EQ(tr.actor, a_trigger().actor);
  EXPECT_DOUBLE_EQ(tr.p_t, 0.03);
  EXPECT_DOUBLE_EQ(tr.lag_s, -0.5);
  EXPECT_EQ(tr.stimulus_g.var, a_trigger().stimulus_g.var);

  auto lt = make_loose_transform(2, 3);
  for (std::size_t i = 0; i < lt.w.size(); ++i) lt.w[i] = 0.1 * static_cast<double>(i);
  EXPECT_EQ(loose_transform_from_bytes(to_bytes(lt)).w, lt.w);
  ActionModellerState as;
  as.models = {an_action(), an_action()};
  as.ids = {4, 7};
  as.next_id = 8;
  const auto as2 = action_modeller_state_from_bytes(to_bytes(as));
  EXPECT_EQ(as2.ids, as.ids);
  EXPECT_EQ(as2.next_id, 8u);
  EXPECT_EQ(as2.models.size(), 2u);
  TriggerModellerState ts;
  ts.models = {a_trigger()};
  ts.ids = {1};
  ts.next_id = 2;
  EXPECT_EQ(trigger_modeller_state_from_bytes(to_bytes(ts)).models[0].actor, a_trigger().actor);
  MoverGroupState ms;
  ms.external_s = {1.5, 0.0};
  ms.active = 1;
  ms.spontaneous = true;
  ms.level = -0.4;
  ms.remaining_s = 0.7;
  ms.rate_scale = 0.25;
  const auto ms2 = mover_group_state_from_bytes(to_bytes(ms));
  EXPECT_EQ(ms2.external_s, ms.external_s);
  EXPECT_EQ(ms2.active, 1);
  EXPECT_TRUE(ms2.spontaneous);
  EXPECT_DOUBLE_EQ(ms2.rate_scale, 0.25);
  EXPECT_EQ(peek_tag(to_bytes(a_trigger())), ModelTag::kTriggerModel);
  ActorState ac_s = init_actor(12.5);
  ac_s.proven = true;
  ac_s.pursuit_start_t = 20.0;
  const auto ac_s2 = actor_state_from_bytes(to_bytes(ac_s));
  EXPECT_DOUBLE_EQ(ac_s2.created_t, 12.5);
  EXPECT_TRUE(ac_s2.proven);
  EXPECT_FALSE(ac_s2.expired);
  EXPECT_DOUBLE_EQ(ac_s2.pursuit_start_t, 20.0);
  const TriggerState tr_s{{{0.2}, {0.03}}};
  EXPECT_EQ(trigger_state_from_bytes(to_bytes(tr_s)).background.var, tr_s.background.var);
  EXPECT_THROW(actor_state_from_bytes(to_bytes(tr_s)), InputError);
}

TEST(Serialize, EncodingIsDeterministic) {
  EXPECT_EQ(to_bytes(an_action()), to_bytes(an_action()));
  EXPECT_EQ(to_bytes(a_trigger()).substr(0, 4), "COGP");
}

TEST(Serialize, CorruptBytesRefused) {
  const std::string good = to_bytes(an_action());
  for (std::size_t i = 0; i < good.size(); i += 7) {  // flip a bit anywhere
    std::string bad = good;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    EXPECT_THROW(action_model_from_bytes(bad), InputError) << "byte " << i;
  }
  EXPECT_THROW(action_model_from_bytes(good.substr(0, good.size() - 1)), InputError);
  EXPECT_THROW(action_model_from_bytes(good + "x"), InputError);
  EXPECT_THROW(action_model_from_bytes(""), InputError);
  EXPECT_THROW(action_model_from_bytes("garbage bytes that are long enough"), InputError);
  EXPECT_THROW(mover_model_from_bytes(good), InputError);  // wrong type
  EXPECT_THROW(trigger_model_from_bytes(to_bytes(a_mover())), InputError);
}

TEST(Serialize, FailedLoadLeavesTargetUntouched) {
  ActionModel target = an_action();
  target.state = "keep me";
  std::string bad = to_bytes(an_action());
  bad[12] = static_cast<char>(bad[12] ^ 1);
  EXPECT_THROW(load_into(target, bad, action_model_from_bytes), InputError);
  EXPECT_EQ(target.state, "keep me");
  load_into(target, to_bytes(an_action()), action_model_from_bytes);
  EXPECT_EQ(target.state, "STATE.arm");
}

TEST(Serialize, InvalidModelsNotEncoded) {
  auto m = an_action();
  m.rewarded.var[0] = -1;
  EXPECT_THROW(to_bytes(m), InputError);
  auto t = a_trigger();
  t.p_t = 1.0;
  EXPECT_THROW(to_bytes(t), InputError);
  auto mv = a_mover();
  mv.axes = {false, false};
  EXPECT_THROW(to_bytes(mv), InputError);
}

}  // namespace
}  // namespace cog::pamet

namespace cog::pamet {
namespace {

// The parameter-memory records of pamet's run-time modules (records.hpp).
TEST(Serialize, RecordsRoundTripAndRefuseCorruptBytes) {
  MoverModellerRecord mr;
  mr.model = a_mover();
  mr.batches = 3;
  mr.r2 = {0.08, 0.82};
  mr.found_t = 123.5;
  mr.fit_a = {0.5, -0.25};
  mr.fit_v = {{0.0, 0.01}, {0.0, -0.005}};
  const auto m2 = mover_modeller_record_from_bytes(to_bytes(mr));
  ASSERT_TRUE(m2.model.has_value());
  EXPECT_EQ(m2.model->mover, "E+");
  EXPECT_EQ(m2.batches, 3);
  EXPECT_EQ(m2.r2, mr.r2);
  EXPECT_EQ(m2.found_t, 123.5);
  EXPECT_EQ(m2.fit_a, mr.fit_a);
  EXPECT_EQ(m2.fit_v, mr.fit_v);
  MoverModellerRecord gave_up;
  gave_up.gave_up = true;
  gave_up.batches = 2;
  const auto g2 = mover_modeller_record_from_bytes(to_bytes(gave_up));
  EXPECT_FALSE(g2.model.has_value());
  EXPECT_TRUE(g2.gave_up);

  ActorRecord ar;
  ar.model = an_action();
  ar.version = 4;
  ar.state.created_t = 10;
  ar.state.proven = true;
  ar.activations = 7;
  ar.active = true;
  ar.onset_t = 55;
  ar.end_t = 50;
  const auto a2 = actor_record_from_bytes(to_bytes(ar));
  EXPECT_EQ(a2.model.goal_state, "STATE.gaze");
  EXPECT_EQ(a2.version, 4u);
  EXPECT_TRUE(a2.state.proven);
  EXPECT_EQ(a2.activations, 7);
  EXPECT_TRUE(a2.active);
  EXPECT_EQ(a2.onset_t, 55);

  TriggerRecord tr;
  tr.model = a_trigger();
  tr.version = 2;
  tr.state.background = tr.model.background_g;
  tr.firings = 9;
  tr.bounded = true;
  const auto t2 = trigger_record_from_bytes(to_bytes(tr));
  EXPECT_EQ(t2.model.actor, "_PCA/0x2F788AD2");
  EXPECT_EQ(t2.firings, 9);
  EXPECT_TRUE(t2.bounded);
  EXPECT_EQ(t2.state.background.mean, tr.model.background_g.mean);

  auto bytes = to_bytes(ar);
  EXPECT_TRUE(tagged(bytes, ModelTag::kActorRecord));
  EXPECT_FALSE(tagged(bytes, ModelTag::kTriggerRecord));
  bytes[bytes.size() / 2] ^= 0x40;
  EXPECT_THROW(actor_record_from_bytes(bytes), InputError);
  EXPECT_THROW(trigger_record_from_bytes(to_bytes(ar)), InputError);  // another record's bytes
  mr.fit_v.pop_back();                                                // a pair without its velocity row
  EXPECT_THROW(to_bytes(mr), InputError);
}

}  // namespace
}  // namespace cog::pamet
