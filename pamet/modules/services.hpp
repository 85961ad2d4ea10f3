#pragma once
// Node services used by pamet's modules (thesis §5.2-5.4), put in actors::Services by
// whoever boots the node (the scenario runner, tests):
//   "pamet.registry"  ModelRegistry: the models the modellers registered (the thesis'
//                     model registry), which controllers/actors/triggers exist, and which
//                     actors are active now (read by the trainer to cue actions).
//   "pamet.spawn"     SpawnService: a queue of control requests (SPAWN, CONNECT, EXIT)
//                     that proto-modules and modellers fill; a driver applies them through
//                     Runtime::control between advance() steps (drain_spawns below).
// Deterministic mode runs every body on one thread, so these are plain objects.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "messages/control.pb.h"
#include "pamet/action_model.hpp"
#include "pamet/mover_modeller.hpp"
#include "pamet/trigger_model.hpp"

namespace cog::actors {
class Runtime;
}

namespace cog::pamet {

inline constexpr const char* kRegistryService = "pamet.registry";
inline constexpr const char* kSpawnService = "pamet.spawn";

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
  std::vector<MoverEpisode> episodes;  // the last analysed batch when it gave a model (for Fig. 7-4)
  int batches = 0;
  bool found = false, gave_up = false;
};

/// An event worth a line in a report: robot time, what, module name.
struct PametEvent {
  double t = 0;
  std::string what;  // "mover-model", "controller", "action-model", "actor", "merge", "trigger-model", ...
  std::string name;
  std::string detail;
};

/// The model registry and live state of the learning machinery.
class ModelRegistry {
 public:
  std::map<std::string, RegisteredMover> movers;            // by modeller name
  std::map<std::string, MoverDiagnostics> mover_diag;       // by modeller name
  struct Controller { std::string state_ref; std::vector<std::string> movers; std::vector<bool> axes; };
  std::map<std::string, Controller> controllers;            // by controller name
  // goal_ref: the goal state s_g a position-parameter actor reads ("" for position-constant).
  struct Actor { ActionModel model; std::uint64_t version = 1; std::string state_ref, goal_ref, controller; bool active = false;
                 double onset_t = -1, end_t = -1; int activations = 0; bool expired = false; };
  std::map<std::string, Actor> actors;                      // by actor name
  // bounded: the trigger's TriggerParams::bounded (its criterion), set by the trigger itself.
  struct Trigger { TriggerModel model; std::uint64_t version = 1; std::string stimulus_ref, actor; int firings = 0;
                   bool firing = false, bounded = false; };
  std::map<std::string, Trigger> triggers;                  // by trigger name
  std::vector<PametEvent> events;
  std::set<std::string> action_modelled_states;             // state refs with a position-constant modeller
  std::set<std::string> action_modelled_pairs;              // "state|goal" pairs with a position-parameter modeller
  std::set<std::string> trigger_modelled;                   // "actor|stimulus" pairs with a trigger modeller

  void log(double t, std::string what, std::string name, std::string detail = "") {
    events.push_back({t, std::move(what), std::move(name), std::move(detail)});
  }
  /// Number of learned things (mover models + action models + trigger models).
  std::size_t learned() const { return movers.size() + actors.size() + triggers.size(); }
};

/// Queue of control requests made by bodies; applied by a driver.
class SpawnService {
 public:
  /// Queues a SPAWN of kind as name with params.
  void spawn(const std::string& kind, const std::string& name, const std::map<std::string, std::string>& params);
  /// Queues a CONNECT "a:OUT" -> "b:IN".
  void connect(const std::string& src, const std::string& dst);
  /// Queues an EXIT of a module (a modeller that gave up, an expired actor).
  void exit(const std::string& module);
  std::vector<msg::ControlRequest> pending;
  std::vector<std::string> errors;  // replies that were not ok, "op module: error"
  std::uint64_t applied = 0;
};

/// Applies every queued request through rt.control (requests made while applying are
/// applied too). Errors are kept in svc.errors. Returns how many were applied.
std::size_t drain_spawns(actors::Runtime& rt, SpawnService& svc);
/// Advances rt by `seconds`, draining spawn requests every `chunk_s` of robot time.
void advance_with_spawns(actors::Runtime& rt, SpawnService& svc, double seconds, double chunk_s = 0.1,
                         double tick_s = 0.01);

/// Hex encoding of model bytes for ModuleSpec parameters (proto3 strings must be UTF-8).
std::string to_hex(const std::string& bytes);
/// Inverse of to_hex; throws cog::InputError on odd length or a non-hex digit.
std::string from_hex(const std::string& hex);

}  // namespace cog::pamet
