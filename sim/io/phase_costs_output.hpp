// What each phase of a run cost this process (protocols/penetration_run.hpp,
// PhaseCost) as phase_costs.json: steps, neighbour-list rebuilds and their
// wall time by stage, and the figures a benchmark reads from them.
#pragma once
#include <string>

#include "protocols/penetration_run.hpp"

namespace malt::sim {

/// DIR/phase_costs.json, atomically; nothing when this process ran no step.
/// `threads`: the engine's thread count, for ns per particle-step per core.
bool write_phase_costs_json(const PenetrationRun& run, const std::string& dir, int threads, std::string& error);

}  // namespace malt::sim
