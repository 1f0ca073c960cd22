// Many penetrations into one prepared bed (malt-sim prepare's bed.bin): the
// bed is a checkpoint whose own scene must make the same bed as the run's
// scene (protocols/bed_reuse.hpp), whose state must pass the loader's checks
// (io/saved_run.hpp) and be a prepared bed; then the run's own intruder
// starts its penetration above it.
#pragma once
#include <string>

#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"

namespace malt::sim {

/// Opens the bed held in `bytes` (`name`: its path, for messages) for `run`,
/// a fresh run of `scene`. False with `error` saying why (a damaged or
/// forged bed, a mismatch such as "grains.friction differs: bed 0.5, scene 0.7",
/// or a checkpoint that is not a prepared bed); `run` is then left as it was.
bool open_prepared_bed(const std::string& bytes, const std::string& name, const Scene& scene, PenetrationRun& run,
                       std::string& error);

}  // namespace malt::sim
