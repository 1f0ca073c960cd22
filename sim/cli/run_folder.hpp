// A run's own folder inside a multi-run driver (malt-sim calibrate, malt-sim
// study): the scene file the driver made for it, and whether an earlier,
// interrupted attempt left a checkpoint to resume from. The drivers resume
// by running the same command again; these say what each folder holds.
#pragma once
#include <string>

namespace malt::sim {

/// Creates `dir` (mkdir -p) and writes dir/scene.toml atomically.
bool write_run_scene(const std::string& dir, const std::string& text, std::string& error);

/// dir/checkpoint.bin when an interrupted run left one there, else "".
std::string checkpoint_to_resume(const std::string& dir);

}  // namespace malt::sim
