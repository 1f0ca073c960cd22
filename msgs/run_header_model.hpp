// A DEM run header (lcm/dem_run_header_t.lcm) read as the model's inputs:
// one reading, shared by the validator, the replay and the synthetic runs.
// The other direction (a scene's run to a header) is the simulator's
// (sim/io/run_messages.hpp): it starts from simulator types.
#pragma once
#include "malt/malt.hpp"
#include "malt_rt/dem_run_header_t.hpp"

namespace malt {

/// The failure mode for the modified model: the header's, or, when it says
/// -1 (unknown), punching below φ = 30° and general failure above (an
/// automatic choice between the paper's 25.0° punching and 35.6° general beds).
FailureMode failure_mode_of(const malt_rt::dem_run_header_t& h);

/// Soil and intruder of a run header, as firmware_lib types.
void model_inputs(const malt_rt::dem_run_header_t& h, Soil& soil, Intruder& tool);

}  // namespace malt
