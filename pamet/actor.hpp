#pragma once
// Actor (thesis §5.3.3, §8.2 "Actor Timing"): instantiates an action model. When
// activated (externally, or by itself at a decaying random rate) it sends velocity
// commands driving the state to the goal until within a threshold or a timeout; while
// external activation persists it holds the goal. An actor never activated externally
// within its deadline expires.
#include <vector>

#include "common/rng.hpp"
#include "pamet/action_model.hpp"

namespace cog::pamet {

/// Constants of an actor (the thesis calls them hand-tuned; values documented here).
struct ActorParams {
  double gain = 2.0;                 // velocity per unit goal error (1/s)
  double max_speed = 1.0;            // |V| limit (state units/s)
  double threshold = 0.05;           // done when every claimed |goal − s| < this (state units)
  double timeout_s = 3.0;            // a pursuit gives up after this long (s) ("a few seconds")
  double initial_rate = 0.1;         // random self-activation rate at creation (1/s): once per 10 s (§7.2)
  double rate_decay_s = 600.0;       // e-folding time of the random rate (robot s)
  double deadline_s = 1800.0;        // expire unless externally activated by then (robot s; ~30 min, §7.2)
};
/// Throws cog::InputError unless the params are usable.
void validate(const ActorParams& p);

/// Changing state of an actor.
struct ActorState {
  double created_t = 0;        // robot time of creation (s)
  bool proven = false;         // has received external activation at least once
  bool pursuing = false;       // a pursuit is under way
  double pursuit_start_t = 0;  // when it began (s)
  bool external_prev = false;  // external activation present last step
  bool expired = false;        // deadline passed without external activation
};
/// A fresh actor created at robot time t (s).
ActorState init_actor(double t);

/// Random self-activation rate at robot time t (1/s): initial_rate·exp(−(t − created)/decay).
double actor_random_rate(const ActorParams& p, const ActorState& s, double t);

/// One step's output.
struct ActorOutput {
  bool active = false;          // sending commands (AOUT is "on")
  bool self_activated = false;  // a random self-activation began this step
  bool expired = false;         // the actor should exit and its model be discarded
  std::vector<double> velocity; // command for the controller (state units/s), full dimension
};

/// Advances the actor to robot time t over dt seconds. `state` is the controlled state
/// (full dimension of the model's axes); `goal_param` is s_g for a position-parameter
/// model (ignored, may be empty, for position-constant); `external` whether an
/// activation message arrived this step. Throws InputError on bad input (state unchanged).
ActorOutput step_actor(const ActorParams& p, const ActionModel& m, ActorState& s, double t, double dt,
                       const std::vector<double>& state, const std::vector<double>& goal_param, bool external,
                       Rng& rng);

/// The goal the actor drives to now (full dimension; only claimed axes are meaningful).
std::vector<double> actor_goal(const ActionModel& m, const std::vector<double>& goal_param);

}  // namespace cog::pamet
