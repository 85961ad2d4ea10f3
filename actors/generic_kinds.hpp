#pragma once
// Generic module kinds, useful on their own to try a node without the robot:
//   signal       source: STATE.out = offset + amp·shape(2π·freq·t) per element
//                (shape = sine | square | ramp | noise | constant; dim, rate Hz)
//   lowpass      STATE.in → STATE.out, first-order low-pass with time constant tau (s)
//   accumulator  STATE.in → STATE.sum, running sum kept in parameter memory
//   recorder     STATE.in (any number of connections) → lines "t,v0,v1,..." in file=PATH
//   age          the robot's age in days on STATE.age each robot-second; rate = days of
//                age per day of robot time; CTL.adjust (Vector[1], days) adds or removes
//                an interval; age kept in parameter memory
//   sequence     source: STATE.out = 0, 1, 2, ... (Vector[1]) at rate Hz; the next number
//                kept in parameter memory
//   sequence_check  STATE.in numbers → status and STATE.stats = received, lost, duplicated,
//                reordered, highest (actors/sequence_tally.hpp); counts kept in parameter memory
#include "actors/module_kind.hpp"

namespace cog::actors {

/// Adds the generic kinds to a registry.
void register_generic_kinds(KindRegistry& reg);

/// The example network of `cog node --example` and `cog sim`: signal → lowpass →
/// accumulator, a second signal into the accumulator, and the age module.
std::vector<msg::ModuleSpec> example_network_modules();
std::vector<msg::Connection> example_network_connections();

}  // namespace cog::actors
