#pragma once
// Checkpoints through the runtime (thesis §2.7 "Dump and Restore"): the atoms of the
// shell's record request and the node's periodic checkpoint timer, and the helpers the
// node uses to gather, commit and restore sok space with persistence/.
//
//   (record)  → string   a shell's ModuleRecord bytes: spec, outgoing connections,
//                        parameter memory, restarts (answered from the shell's own state,
//                        so the body's control loop never waits for a dump)
//   (ckpt)               node → itself: a periodic checkpoint is due
#include <caf/all.hpp>

#include <string>
#include <vector>

#include "messages/checkpoint.pb.h"

namespace cog::actors {

using record_atom = caf::atom_constant<caf::atom("record")>;
using ckpt_atom = caf::atom_constant<caf::atom("ckpt")>;

/// The checkpoint database directory used when none is given.
inline const char* kDefaultDbDir = "build/sok-db";

}  // namespace cog::actors
