// The one-finger toy robot of thesis §5.1, built only from pamet's pure units and its
// deterministic one-joint model (pamet/finger.hpp): the movers explore, the mover modeller finds the
// models, a controller is made, rewards at a posture produce an action model and an
// actor, and a tap that precedes the reward produces a trigger that activates the actor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "pamet/action_model.hpp"
#include "pamet/actor.hpp"
#include "pamet/controller.hpp"
#include "pamet/emotion.hpp"
#include "pamet/finger.hpp"
#include "pamet/figures.hpp"
#include "pamet/mover.hpp"
#include "pamet/mover_modeller.hpp"
#include "pamet/serialize.hpp"
#include "pamet/trigger_model.hpp"

namespace cog::pamet {
namespace {

constexpr double kDt = 0.02;          // 50 Hz
constexpr double kPoint = 0.0;        // the posture the trainer rewards (rad)
// Tactile channel order: thumb_inner, thumb_outer, finger_inner, finger_outer, paddle_inner, paddle_outer.
constexpr std::size_t kFingerInner = 2, kFingerOuter = 3, kThumbInner = 0;

// The robot and its trainer, stepped at 50 Hz.
struct World {
  Rng rng{2003};
  FingerParams finger_params;  // pamet/finger.hpp: limits -1.5..1.0 rad, spring 8/s, noise 0.01
  FingerState finger{-0.5, -0.5};
  MoverGroupParams movers = [] {
    auto p = make_mover_group("finger", {"Finger"}, {{"curl", {-0.6}}, {"extend", {0.6}}});
    p.base_rate = 0.3;
    return p;
  }();
  MoverGroupState mover_state = init_mover_group(movers);
  EmotionParams emo;
  EmotionState happy;
  double t = 0, emo_next_t = 0;
  std::vector<double> tactile = std::vector<double>(6, 0.0);
  double squeeze_from = -1, squeeze_until = -1, tap_from = -1, tap_until = -1, cooldown_until = 0;

  // Trainer: squeeze (finger and thumb inner) for 0.5 s starting at t0.
  void squeeze(double t0) { squeeze_from = t0; squeeze_until = t0 + 0.5; cooldown_until = t0 + 5.0; }
  void tap(double t0) { tap_from = t0; tap_until = t0 + 1.0; }

  // Advances one step given the movers' external activations; returns the group output.
  MoverGroupOutput step(const std::vector<std::optional<double>>& ext) {
    const auto out = step_mover_group(movers, mover_state, ext, kDt, rng);
    std::vector<double> touch(6, 0.0);  // the trainer's hands
    if (t >= squeeze_from && t < squeeze_until) touch[kFingerInner] = touch[kThumbInner] = 1.0;
    if (t >= tap_from && t < tap_until) touch[kFingerOuter] = 0.6;
    const bool driven = out.command.mask & 1u;
    tactile = step_finger(finger_params, finger, driven, driven ? out.command.velocity[0] : 0.0, NAN, touch, kDt, rng);
    while (emo_next_t <= t) {  // emo/happy runs at 40 Hz
      step_emotion(emo, happy, happy_input(tactile));
      emo_next_t += 1.0 / emo.rate_hz;
    }
    t += kDt;
    return out;
  }
};

TEST(FingerRobot, LearnsToMoveToPointAndWhenToPoint) {
  World w;
  // --- 1. Learning to move: four mover modellers (2 movers × {θ, tactile}).
  MoverModellerParams mp;
  mp.batch_s = 120;
  std::vector<MoverModellerState> on_theta(2), on_touch(2);
  std::vector<std::optional<double>> none(2);
  bool ready = false;
  while (!ready && w.t < 3000) {
    const auto out = w.step(none);
    ready = true;
    for (std::size_t i = 0; i < 2; ++i) {
      const std::optional<double> a = out.active == static_cast<int>(i) ? std::optional<double>(out.activation)
                                                                       : std::nullopt;
      ready = record_mover_sample(mp, on_theta[i], a, {w.finger.theta}) && ready;
      record_mover_sample(mp, on_touch[i], a, w.tactile);
    }
  }
  ASSERT_TRUE(ready) << "movers never explored enough";
  std::vector<MoverModel> models;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto m = analyse_mover(mp, on_theta[i].episodes, w.movers.movers[i].name, "STATE.finger");
    ASSERT_TRUE(m) << "no model for " << w.movers.movers[i].name;
    EXPECT_GT(m->r2[0], 0.4);
    models.push_back(*m);
    EXPECT_FALSE(analyse_mover(mp, on_touch[i].episodes, w.movers.movers[i].name, "STATE.tactile"))
        << "touch does not follow the movers";
  }
  EXPECT_LT(models[0].m[0], -0.2);  // curl: about −0.6 rad/s per unit activation (biased to 0)
  EXPECT_GT(models[1].m[0], 0.2);
  // The model survives the registry.
  models[0] = mover_model_from_bytes(to_bytes(models[0]));

  // --- 2. A controller for θ; learning what to do: reward pointing.
  ASSERT_EQ(group_mover_models(models).size(), 1u);
  const auto ctrl = make_controller(models);
  ActionModellerParams ap;
  ActionModellerState action_models;
  std::optional<ActionModel> pointing;
  std::vector<double> t_theta, f_theta;  // for the CDF figure
  for (int batch = 0; batch < 8 && !pointing; ++batch) {
    std::vector<std::vector<double>> s;
    std::vector<double> r;
    const double end = w.t + ap.batch_s;
    while (w.t < end) {
      w.step(none);
      if (std::fabs(w.finger.theta - kPoint) < 0.1 && w.t >= w.cooldown_until) w.squeeze(w.t);
      s.push_back({w.finger.theta});
      r.push_back(w.happy.r);
    }
    const auto an = analyse_position_constant(ap, s, r, "STATE.finger");
    if (an.model) {
      for (std::size_t i = 0; i < s.size(); ++i) (an.rewarded[i] ? t_theta : f_theta).push_back(s[i][0]);
      const auto d = incorporate(ap, action_models, *an.model);
      EXPECT_FALSE(d.merged);
      pointing = action_models.models[d.index];
    }
  }
  ASSERT_TRUE(pointing) << "no action model learned";
  EXPECT_NEAR(pointing->rewarded.mean[0], kPoint, 0.3);
  EXPECT_GT(std::fabs(pointing->unrewarded.mean[0] - pointing->rewarded.mean[0]),
            0.5 * std::fabs(pointing->rewarded.mean[0] - kPoint));

  // --- 3. The actor points at random; the trainer taps at its onset and squeezes after.
  w.mover_state.rate_scale = 0.5;  // §7.3: fewer random movements once a controller exists
  ActorParams actp;
  ActorState actor = init_actor(w.t);
  auto tp = default_trigger_params(TriggerBasis::kActionOnset);
  tp.lag_max_s = 0.5;  // the trainer cues at the onset (the lag is tuned to the paradigm)
  std::optional<TriggerModel> trigger;
  auto drive = [&](const std::vector<double>& v) {
    std::vector<std::optional<double>> ext(2);
    const auto ch = control(ctrl, v);
    if (ch.mover >= 0) ext[static_cast<std::size_t>(ch.mover)] = ch.activation;
    return ext;
  };
  bool was_active = false;
  for (int batch = 0; batch < 4 && !trigger; ++batch) {
    std::vector<std::vector<double>> s;
    std::vector<bool> a;
    std::vector<double> r;
    const double end = w.t + 240;
    while (w.t < end) {
      const auto ao = step_actor(actp, *pointing, actor, w.t, kDt, {w.finger.theta}, {}, false, w.rng);
      ASSERT_FALSE(ao.expired);
      if (ao.active && !was_active) w.tap(w.t + 0.1);
      if (!ao.active && was_active) w.squeeze(w.t + 1.0);
      was_active = ao.active;
      w.step(ao.active ? drive(ao.velocity) : none);
      s.push_back(w.tactile);
      a.push_back(ao.active);
      r.push_back(w.happy.r);
    }
    const auto an = analyse_trigger(tp, s, a, r, "STATE.tactile", "_PCA/pointing");
    EXPECT_GT(an.rewarded_actions, 3u) << an.actions.size() << " actions, " << an.events.size() << " events";
    trigger = an.model;
  }
  ASSERT_TRUE(trigger) << "no trigger learned";
  EXPECT_TRUE(trigger->axes[kFingerOuter]);
  const auto claimed = claimed_axes(trigger->axes);
  const auto at = static_cast<std::size_t>(std::find(claimed.begin(), claimed.end(), kFingerOuter) - claimed.begin());
  ASSERT_LT(at, claimed.size());
  EXPECT_FALSE(trigger->axes[kFingerInner]) << "the squeeze is the reward, not the cue";
  EXPECT_GT(trigger->stimulus_g.mean[at], 0.3);  // the tap (0.6 for 1 s) fills most of the window
  EXPECT_LT(trigger->background_g.mean[at], 0.1);

  // --- 4. The trigger at work: a tap now makes the finger point; no tap, no trigger.
  const TriggerParams trp;
  TriggerState trs = init_trigger(*trigger);
  std::vector<double> quiet(6, 0.005), tapped = quiet;
  tapped[kFingerOuter] = 0.6;
  EXPECT_FALSE(evaluate_trigger(trp, *trigger, trs.background, quiet).fire);
  EXPECT_TRUE(evaluate_trigger(trp, *trigger, trs.background, tapped).fire);
  actp.initial_rate = 0;  // from here on only the trigger activates the actor
  w.mover_state.rate_scale = 0;
  w.finger.theta = w.finger.x = -1.2;  // curled
  bool reached = false;
  for (int i = 0; i < 200 && !reached; ++i) {  // 4 s
    const auto& touch = i < 25 ? tapped : quiet;
    const auto te = step_trigger(trp, *trigger, trs, touch, kDt);
    const auto ao = step_actor(actp, *pointing, actor, w.t, kDt, {w.finger.theta}, {}, te.fire, w.rng);
    w.step(ao.active ? drive(ao.velocity) : none);
    reached = std::fabs(w.finger.theta - pointing->rewarded.mean[0]) < 2 * actp.threshold;
  }
  EXPECT_TRUE(reached) << "the tap did not make the finger point; theta = " << w.finger.theta;
  EXPECT_TRUE(actor.proven);

  // Figures of the run (Figs. 7-4, 7-6, 7-11 for the toy robot) when a build dir is given.
  if (const char* dir = std::getenv("COG_BINARY_DIR")) {
    const std::string out = std::string(dir) + "/figures/pamet/";
    mover_fit_figure(mp, on_theta[0].episodes, models[0], {0}, {"finger"}).write(out + "finger_mover_fit.svg");
    cdf_figure("finger posture: rewarded vs unrewarded", t_theta, f_theta).write(out + "finger_action_cdf.svg");
    trigger_figure(*trigger, kFingerOuter, 0.0, 1.0, "outer finger").write(out + "finger_trigger.svg");
  }
}

}  // namespace
}  // namespace cog::pamet
