// The settled bed the DEM benchmarks time their steps on: prepared once as
// the run does (settle, relax, the tip a third of the target depth down, so
// that its contacts count) and cached as a checkpoint in
// out/bench_sim_bed_<scene name>.bin, so that reruns skip the preparation.
#pragma once
#include <string>

#include "scene/scene.hpp"

namespace malt::sim::bench {

/// The cached bed's path, prepared first if it is missing or stale; ""
/// with `error` set when it cannot be made. `tool` names the program in
/// its progress line.
std::string prepared_bench_bed(const Scene& scene, const std::string& scene_text, const char* tool,
                               std::string& error);

}  // namespace malt::sim::bench
