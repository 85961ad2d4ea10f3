#pragma once
// pamet's model registry (thesis §5.2: modellers record their models in it, the
// proto-modules monitor it), read from sok space itself: the node's FIND answer (module
// names, kinds, spawn parameters, connections and parameter memory; actors/node.hpp)
// decoded by kind. Nothing is shared between modules: each module, tool and harness that
// needs the registry asks the node (across a rack's nodes) and decodes the answer, so the
// registry holds on any placement and after any restore.
//   pamet/mover-modeller  _MvMOD/  MoverModellerRecord (found model, R², gave up)
//   pamet/controller      _CTRL/   spawn parameters: state, models, movers
//   pamet/actor           _PCA/ _PPA/  ActorRecord (model, version, activity)
//   pamet/trigger         _PTG/    TriggerRecord (model, version, firings)
//   pamet/transform-modeller _XFMMod/  TransformModellerRecord (batches, held-out gain, found)
//   pamet/transformer     _XFM/    TransformerRecord (model, version)
//   pamet/action-modeller, pamet/trigger-modeller, pamet/transform-modeller: which (state, goal) and (actor, stimulus)
//                         pairs already have a modeller
// Records are in pamet/records.hpp, their bytes in pamet/serialize.hpp.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "messages/control.pb.h"
#include "pamet/action_model.hpp"
#include "pamet/mover_modeller.hpp"
#include "pamet/records.hpp"
#include "pamet/trigger_model.hpp"

namespace cog::actors {
class Runtime;
}

namespace cog::pamet {

/// One registered mover model and where its mover lives.
struct RegisteredMover {
  MoverModel model;
  std::string modeller;      // "_MvMOD/0x…"
  std::string mover_module;  // the movers module that owns the mover ("movers/arm")
  std::string state_ref;     // "body:STATE.arm"
};

/// A mover modeller's last regression (diagnostics: R² per axis even when no model).
struct MoverDiagnostics {
  std::string mover, state_ref;
  std::vector<double> r2;
  std::shared_ptr<const MoverModellerRecord> record;  // its record (fit_a/fit_v: the pairs fitted, for Fig. 7-4)
  int batches = 0;
  bool found = false, gave_up = false;
  double found_t = -1;  // robot time of the model (s)
};

/// An event worth a line in a report: robot time, what, module name.
struct PametEvent {
  double t = 0;
  std::string what;  // "mover-model", "controller", "action-model", "actor-expired", "action-merge", "trigger-model", ...
  std::string name;
  std::string detail;
};

/// The model registry: what pamet has learned and its live state, as read from sok space.
class ModelRegistry {
 public:
  std::map<std::string, RegisteredMover> movers;            // by modeller name
  std::map<std::string, MoverDiagnostics> mover_diag;       // by modeller name
  struct Controller { std::string state_ref; std::vector<std::string> movers; std::vector<bool> axes; };
  std::map<std::string, Controller> controllers;            // by controller name
  // goal_ref: the goal state s_g a position-parameter actor reads ("" for position-constant);
  // controller: the controller its VEL.out drives.
  struct Actor { ActionModel model; std::uint64_t version = 1; std::string state_ref, goal_ref, controller; bool active = false;
                 double onset_t = -1, end_t = -1; int activations = 0; bool expired = false; };
  std::map<std::string, Actor> actors;                      // by actor name
  // bounded: the trigger's TriggerParams::bounded (its criterion).
  struct Trigger { TriggerModel model; std::uint64_t version = 1; std::string stimulus_ref, actor; int firings = 0;
                   bool bounded = false; };
  std::map<std::string, Trigger> triggers;                  // by trigger name
  // A transformer: its pair, its model (π, σ per y axis, approximator) and the controller it drives.
  struct Transformer { std::shared_ptr<const TransformEmState> model; std::uint64_t version = 1;
                       std::string x_ref, y_ref, controller; double found_t = -1; };
  std::map<std::string, Transformer> transformers;          // by transformer name
  struct TransformDiag { std::string x_ref, y_ref, transformer; int batches = 0; bool found = false, gave_up = false;
                         double held_out_gain = 0, share = 0; };
  std::map<std::string, TransformDiag> transform_diag;      // by transform modeller name
  std::map<std::string, double> born;                       // robot time each module above was spawned (s)
  std::vector<PametEvent> events;                           // kept by observe()
  std::set<std::string> action_modelled_states;             // state refs with a position-constant modeller
  std::set<std::string> action_modelled_pairs;              // "state|goal" pairs with a position-parameter modeller
  std::set<std::string> trigger_modelled;                   // "actor|stimulus" pairs with a trigger modeller
  std::set<std::string> transform_modelled;                 // "x|y" pairs with a transform modeller

  void log(double t, std::string what, std::string name, std::string detail = "") {
    events.push_back({t, std::move(what), std::move(name), std::move(detail)});
  }
  /// Number of learned things (mover, action, trigger and transform models).
  std::size_t learned() const { return movers.size() + actors.size() + triggers.size() + transformers.size(); }
};

/// The FIND request for pamet's run-time modules under `prefix` ("_": all of them), with
/// their parameter memory.
msg::ControlRequest find_request(const std::string& prefix = "_");
/// Records decoded before, by module, so a reader that reads sok space again and again
/// (a proto-module, the trainer) decodes only the parameter memory that changed: a
/// record's bytes end in their own checksum, which with their length identifies them.
struct RecordCache {
  template <class R>
  using Entries = std::map<std::string, std::pair<std::string, std::shared_ptr<const R>>>;  // module → (identity, record)
  Entries<MoverModellerRecord> movers;
  Entries<ActorRecord> actors;
  Entries<TriggerRecord> triggers;
  Entries<TransformModellerRecord> transform_modellers;
  Entries<TransformerRecord> transformers;
  /// Parameter memory by module: (param_version, bytes), for FIND's known_params.
  std::map<std::string, std::pair<std::uint64_t, std::string>> memory;
};
/// find_request naming, in known_params, the memory `cache` holds: the node leaves out
/// what has not changed since (registry_of takes it from the cache).
msg::ControlRequest find_request(const std::string& prefix, const RecordCache& cache);

/// Decodes a FIND reply into a registry (events empty). A module whose parameter memory
/// or model does not decode is left out and named, with the reason, in `problems`.
/// With a cache, records whose bytes it has seen are not decoded again, and memory the
/// reply left out as unchanged is the cache's (no copy held: the module is a problem).
ModelRegistry registry_of(const msg::ControlReply& find, std::vector<std::string>* problems = nullptr,
                          RecordCache* cache = nullptr);
/// Folds a fresh reading `now` into `kept`, a registry kept over time, at robot time t:
/// mover modellers that left sok space (they gave up) keep their last diagnostics, actors
/// that left are marked expired, retired controllers are dropped, and each change (a new
/// model, actor, trigger or controller, a merge, an expiry) is logged as an event.
void observe(ModelRegistry& kept, const ModelRegistry& now, double t);
/// One reading of sok space through a Runtime (FIND + registry_of); throws
/// cog::InputError with the node's reply when it refuses.
ModelRegistry read_registry(actors::Runtime& rt, RecordCache* cache = nullptr);
/// Deterministic runtimes: advances rt by `seconds` in steps of tick_s, folding a reading
/// into `kept` every chunk_s (the way a harness watches pamet learn).
void advance_watching(actors::Runtime& rt, ModelRegistry& kept, double seconds, double chunk_s = 0.5,
                      double tick_s = 0.005);

}  // namespace cog::pamet
