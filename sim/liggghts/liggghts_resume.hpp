// Resuming a LIGGGHTS run from its restart files (malt-sim run --engine
// liggghts --resume DIR): which restart.STEP file is complete, force.dat
// cut back to it, and the older files removed while the run goes on.
//
// The deck writes restart.STEP every restart_every penetration steps, a
// multiple of the force sample's window, so a restart file is on a sample
// boundary. A file is complete once force.dat has a sample of a later step
// (LIGGGHTS writes both at the end of a step, in an order it does not
// state, so the file of the last sample's own step may still be partial).
#pragma once
#include <string>
#include <vector>

namespace malt::sim {

/// The steps of the restart.STEP files in `dir`, ascending.
std::vector<long> liggghts_restart_steps(const std::string& dir);

/// The step of the last sample line of force.dat (-1 if none or unreadable).
long last_force_step(const std::string& forces_path);

/// Removes the restart files older than the newest complete one (the files
/// a resume could not choose), keeping that one and any newer. Quietly
/// leaves a file it cannot remove.
void remove_stale_restarts(const std::string& dir, long last_force_step);

/// The newest complete restart file's step, or -1 with `error` saying why
/// there is none.
long resumable_restart_step(const std::string& dir, const std::string& forces_path, std::string& error);

/// Rewrites force.dat (atomically) with its comments and the samples up
/// to and including `step`: what a run resumed from restart.STEP appends to.
bool keep_forces_up_to(const std::string& forces_path, long step, std::string& error);

}  // namespace malt::sim
