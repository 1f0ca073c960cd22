// A LIGGGHTS run of a scene as our run's state: the bed's measures the
// deck printed, its force samples as ours, and whether they reach the
// scene's target depth. One home for `malt-sim import-liggghts` (a finished
// force.dat) and `malt-sim run --engine liggghts` (one growing as it runs).
#pragma once
#include <string>
#include <vector>

#include "liggghts/deck_writer.hpp"
#include "protocols/penetration_run.hpp"

namespace malt::sim {

/// The packing and surface height the deck measured ("MALT bed: ..."), as
/// our engine's bed analysis leaves them.
void set_liggghts_bed(RunState& st, double packing, double surface);

/// One force.dat sample as ours: the time from the depth (the deck's drive
/// is exact: depth = -start_gap + v t), the grains' force on the intruder.
Sample liggghts_sample(const Scene& s, const LiggghtsForce& f);

/// "" when the last sample is within one sample_dz of the target depth (the
/// deck's last sample window may end short of it by less), else why the
/// run is incomplete ("the force file ends at depth ... of ...").
std::string liggghts_shortfall(const Scene& s, const std::vector<Sample>& samples);

}  // namespace malt::sim
