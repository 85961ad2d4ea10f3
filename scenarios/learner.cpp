#include "scenarios/learner.hpp"

#include "common/check.hpp"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {

const std::vector<LearnerSetting>& learner_settings() {
  // {key, full, fast, cog, why}. The fast variant shortens what only sets how much robot
  // time learning takes (batch lengths, rates), never what is learned.
  static const std::vector<LearnerSetting> table = {
      // movers (§5.1, Table 7.1)
      {"movers.base_rate", "0.3", "0.5", "",
       "spontaneous activations per second of each mover: enough babbling that a 200 s (fast 30 s) batch holds "
       "several activations of every mover"},
      // mover modellers (§5.2.1)
      {"proto-mover-modeller.child.batch_s", "200", "30", "",
       "active-mover seconds collected before a regression (Fig. 7-4's sessions are ~200 s)"},
      {"proto-mover-modeller.child.max_batches", "3", "2", "",
       "batches without a model before a modeller gives up: a mover that does not move a state shows it in a few "
       "batches (an arm mover on the hand), and the explore phase ends once every modeller has a model or gave up"},
      // controllers (§5.2.2)
      {"proto-controller.wake_days", "0", "", "",
       "controllers are made as soon as mover models exist: the lessons' trainer waits for them (until: controllers>=1)"},
      {"proto-controller.settle_s", "20", "", "",
       "robot seconds without a new mover model before a group's controller is built from its models"},
      // action modellers and actors (§5.3, §7.2)
      {"proto-action-modeller.wake_days", "0", "", "",
       "action modellers listen from birth: the first lesson that rewards a posture teaches it"},
      {"proto-action-modeller.child.batch_s", "200", "60", "", "reward-watching seconds per action-modelling batch"},
      {"proto-action-modeller.child.min_events", "3", "", "",
       "a batch waits for this many rewards before it is analysed (3; 4 left shaping too few refinements): with fewer, a posture cannot beat the chance test "
       "(ActionModellerParams::chance_z, 3 sigma over windows at random times; a model that fails it may only refine one already made), and in a life with both groups the "
       "arm's modeller made arm 'postures' of where the babbling arm was at the hand's squeezes (stand-in, seed 1: "
       "3 arm actors in pointing, and the up phase of postures ended on a resting-hand actor)"},
      {"proto-action-modeller.child.max_batch_s", "1000", "300", "",
       "a batch is analysed at this span whatever it holds (s)"},
      {"proto-action-modeller.child.var_floor", "0.01", "", "",
       "action models' joint variance floor (0.1 rad)²: a posture held still for the reward window would "
       "otherwise give a Gaussian narrower than the joints' own noise and the trainer's hand"},
      {"proto-action-modeller.child.child.initial_rate", "0.1", "", "",
       "a new actor's random self-activations per second (§7.2: about once per 10 s)"},
      {"proto-action-modeller.child.child.rate_decay_s", "300", "", "",
       "e-folding time of those (robot s): they decay over a lesson's cue phase, so a test after a rest sees few"},
      {"proto-action-modeller.child.child.timeout_s", "6", "", "",
       "a pursuit of the goal gives up after this (s): the arm's postures take several seconds on Cog"},
      {"proto-action-modeller.on.hand.refine_z", "1", "", "",
       "a hand model that did not beat chance refines one only when it is 1 sigma above it: in a life the resting "
       "hand at the shaping lesson's squeezes refined pointing toward rest (stand-in, seed 1: pointing's retention "
       "after shaping hit 0). The arm keeps 0: a refinement rule on the arm tipped Cog's visual triggers (wrong "
       "0.05 to 0.10, fast, seed 1)"},
      {"proto-action-modeller.on.hand.child.threshold", "0.02", "", "",
       "a hand action is done when both joints are within this of its goal (rad; the arm's keep pamet's 0.05): the "
       "hand's postures span tenths of a radian, and with 0.05 it stopped short of the posture the trainer rewards "
       "(§8.2 calls the threshold an arbitrary constant). At 0.02 on the arm, toys (stand-in, seed 1 fast) never "
       "brought the ball's posture (correct 0.5)"},
      // trigger modellers and triggers (§5.3.4, §6.3)
      {"proto-trigger-modeller.wake_days", "0", "", "", "trigger modellers listen from birth"},
      {"proto-trigger-modeller.child.batch_s", "200", "150", "", "seconds per trigger-modelling batch"},
      {"proto-trigger-modeller.child.lag_max_s", "0.5", "", "",
       "action-window lags searched 0..0.5 s: the trainer cues as an action begins (§5.1's lag search tuned to "
       "the paradigm); later windows hold the action's own consequences"},
      {"proto-trigger-modeller.on.visual.child.bounded", "1", "", "",
       "a visual trigger compares against a background at least as broad as the stimulus (TriggerParams::bounded): "
       "with the thesis' raw ratio anything unusual the tracker roves to fired it (on Cog, seed 1: 39 of 7,610 "
       "toy-free frames fired raw, 0 bounded). Not for touch: its background is a spike at zero and the "
       "stimulus broad, the unbounded tail is the tap (pointing's hit rate 1.0 -> 0.05 bounded)"},
      {"proto-trigger-modeller.on.visual.var_floor", "0.0025", "", "",
       "visual stimulus variance floor (0.05)², about eye/features' frame-to-frame noise: its skin channel is ~0 "
       "with no skin in view, and without a floor a toy's few hundredths of skin looked like the stimulus"},
      {"proto-trigger-modeller.on.visual.child.var_floor", "0.0025", "", "",
       "the visual trigger's background variance floor, the same (0.05)²"},
      {"proto-trigger-modeller.on.visual.lag_min_s", "", "", "0.5",
       "on Cog the toy is carried into view 0.4 s after the cue (at onset + 0.6 s): a window at lag 0 holds more of "
       "the tracker's search than of the toy (visual-triggers full, seed 1, chose lag 0 and failed; every fast "
       "run chose 0.5)"},
  };
  return table;
}

std::map<std::string, std::string> learner_params(const std::string& body, bool fast) {
  COG_REQUIRE(body == kCogBody || body == kKinematicBody, "learner: unknown body '" << body << "' (cog, kinematic)");
  std::map<std::string, std::string> out;
  for (const auto& s : learner_settings()) {
    std::string v = fast && !s.fast.empty() ? s.fast : s.value;
    if (body == kCogBody && !s.cog.empty()) v = s.cog;
    if (!v.empty()) out[s.key] = v;
  }
  return out;
}

}  // namespace cog::pamet
