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
//   relay        STATE.in → STATE.out unchanged (type=MESSAGE, default cog.msg.Vector): e.g.
//                placed on another node, a stream's round trip through the rack
//   lag          STATE.in (type=MESSAGE): status "n=… rate=…Hz lag p50=…ms p99=…ms max=…ms" —
//                the arrival rate over the last 5 robot-seconds and how old each message
//                is on arrival (now − its t; on the sender's node, a relay's round trip)
//   activator    AOUT.out: an Activation of `level` (default 1) at 50 Hz from robot time
//                `from` for `for_s` seconds (0: until it exits) — a hand on an actor's
//                ACT.in, to make a learned action happen from the command line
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
