// Checkpoints of a penetration run: the scene text, the run's progress and
// the whole engine state (grains, contact histories, neighbour lists in their
// current order, intruder, clock), so a resumed run continues bit for bit.
//
// Format (little-endian, version 2):
//   "MALTCKPT" | u32 version | u64 payload bytes | payload | u64 FNV-1a of payload
// The payload starts with the layout of a contact history as this build
// declares it (engine/history.hpp: "shear:3,roll:3,twist:1,bonded:flag,..."),
// and every history in it is written in that layout. A checkpoint of another
// version (version 1 had no layout) or layout is refused, naming both. A
// wrong magic, version, size, checksum or layout is a clear error; the file is
// written to <path>.tmp, flushed and renamed, so a crash never leaves a torn
// checkpoint under the real name.
#pragma once
#include <string>

#include "protocols/penetration_run.hpp"

namespace malt::sim {

constexpr unsigned kCheckpointVersion = 2;

bool save_checkpoint(const std::string& path, const std::string& scene_text, const PenetrationRun& run,
                     std::string& error);
/// The same checkpoint in memory (a snapshot of the last good state), and
/// writing such bytes to a file atomically.
std::string checkpoint_bytes(const std::string& scene_text, const PenetrationRun& run);
bool write_checkpoint_bytes(const std::string& path, const std::string& bytes, std::string& error);

/// Reads the scene text stored in a checkpoint (to rebuild the Scene first).
bool read_checkpoint_scene(const std::string& path, std::string& scene_text, std::string& error);

/// Restores `run` (constructed from the checkpoint's scene) to the saved state.
bool load_checkpoint(const std::string& path, PenetrationRun& run, std::string& error);

}  // namespace malt::sim
