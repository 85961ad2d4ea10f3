#pragma once
// What pamet's run-time modules keep in parameter memory: enough to survive a crash or
// a checkpoint, and what the rest of sok space reads of them (pamet/modules/registry.hpp
// decodes a FIND reply into the model registry). Encodings in pamet/serialize.hpp.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pamet/action_model.hpp"
#include "pamet/actor.hpp"
#include "pamet/mover.hpp"
#include "pamet/mover_modeller.hpp"
#include "pamet/transform_em.hpp"
#include "pamet/trigger_model.hpp"

namespace cog::pamet {

/// A mover modeller (_MvMOD/): its regression so far and, once found, the model.
struct MoverModellerRecord {
  std::optional<MoverModel> model;     // the registered model (found)
  bool gave_up = false;                // no model after max_batches: the modeller leaves sok space
  int batches = 0;                     // analysed batches
  std::vector<double> r2;              // the last batch's R² per axis (even without a model)
  double found_t = -1;                 // robot time the model was found (s); −1 before
  // A sample (≤ 200) of the (activation, velocity row) pairs the model was fitted to (Fig. 7-4).
  std::vector<double> fit_a;
  std::vector<std::vector<double>> fit_v;
};

/// An actor (_PCA/, _PPA/): its model (the latest its modeller sent), its state and activity.
struct ActorRecord {
  ActionModel model;
  std::uint64_t version = 1;  // grows with each merged model
  ActorState state;
  int activations = 0;        // action onsets so far
  bool active = false;        // acting when the record was saved
  double onset_t = -1, end_t = -1;  // last action's onset and end (robot s; −1: none yet)
};

/// A trigger (_PTG/): its model, its adapting background and how often it fired.
struct TriggerRecord {
  TriggerModel model;
  std::uint64_t version = 1;
  TriggerState state;
  int firings = 0;   // onsets of firing so far
  bool bounded = false;  // the criterion it ran with (TriggerParams::bounded)
};

/// A transform modeller (_XFMMod/): where its EM over the pair's samples stands.
struct TransformModellerRecord {
  std::optional<TransformEmState> em;  // the last EM's model (a bootstrap, or refined once found)
  bool found = false;                  // good_enough on held-out samples: a transformer was spawned
  bool gave_up = false;                // no model after max_batches: the modeller leaves sok space
  int batches = 0;                     // analysed batches
  std::uint64_t version = 0;           // of the model sent to its transformer (1: the one it was spawned with)
  double found_t = -1;                 // robot time the model was found (s); −1 before
  double held_out_gain = 0;            // the last batch's held-out log-likelihood gain (nats/sample)
  std::string transformer;             // the _XFM/ it spawned ("" before)
};

/// A transformer (_XFM/): its model (the latest its modeller sent) and how it has been used.
struct TransformerRecord {
  TransformEmState model;
  std::uint64_t version = 1;  // grows with each refined model
  double found_t = -1;        // robot time its first model was found (s)
};

}  // namespace cog::pamet
