// Many penetrations into one prepared bed: a bed checkpoint (written by
// `malt-sim prepare`) can start a run of another scene when everything that
// made the bed is the same; only the intruder, the penetration and the output
// may differ.
#pragma once
#include <string>

#include "scene/scene.hpp"

namespace malt::sim {

/// Empty when a bed made by `bed` can be used by `run`, else the first key
/// that differs (e.g. "grains.friction differs: bed 0.8, scene 0.2").
std::string bed_mismatch(const Scene& bed, const Scene& run);

}  // namespace malt::sim
