// Checkpoints of a sand-pile run (malt-sim repose): the checkpoint of its
// preparation (io/checkpoint.hpp, whole: scene text, output directory,
// grains, contact histories, neighbour lists, clock) carried inside, then
// the pile's progress, the walls' positions and every grain's cylinder and
// saucer contact histories (in the grains' saved order, each in the layout
// checkpoint.hpp declares), and the stable ids of the grains a glued saucer
// pinned (World::pin: they stay where the inner checkpoint has them), so
// that a resumed run continues bit for bit.
//
// Format (little-endian, version 2):
//   "MALTPILE" | u32 version | u64 payload bytes | payload | u64 FNV-1a of payload
// Version 1 (before glued saucers) had no pinned ids; it still loads, as a
// smooth saucer, which is all a build of its time could run.
// written atomically (common/atomic_file). A wrong magic, version, size,
// checksum, or any value out of range is refused by name, and the run it
// was to be loaded into is left unusable only if the inner checkpoint was
// accepted (load into a fresh ReposeRun).
#pragma once
#include <string>

#include "io/checkpoint.hpp"
#include "protocols/repose_run.hpp"

namespace malt::sim {

constexpr unsigned kReposeCheckpointVersion = 2;

std::string repose_checkpoint_bytes(const std::string& scene_text, const ReposeRun& run,
                                    const std::string& output_dir);
bool save_repose_checkpoint(const std::string& path, const std::string& scene_text, const ReposeRun& run,
                            std::string& error, const std::string& output_dir);
/// The scene text and output directory (as checkpoint.hpp's).
bool read_repose_checkpoint_origin(const std::string& path, CheckpointOrigin& origin, std::string& error);
/// Restores `run` (fresh, built from the checkpoint's scene).
bool load_repose_checkpoint(const std::string& path, ReposeRun& run, std::string& error);

}  // namespace malt::sim
