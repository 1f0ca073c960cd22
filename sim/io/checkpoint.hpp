// Checkpoints of a penetration run: the scene text, the run's progress and
// the whole engine state (grains, contact histories, neighbour lists in their
// current order, intruder, clock), so a resumed run continues bit for bit.
//
// Format (little-endian, version 4):
//   "MALTCKPT" | u32 version | u64 payload bytes | payload | u64 FNV-1a of payload
// The payload starts with the layout of a contact history as this build
// declares it (engine/history.hpp: "shear:3,roll:3,twist:1,bonded:flag,..."),
// and every history in it is written in that layout; then the absolute
// output directory of the run that wrote it (where --resume writes) and the
// scene text; the run's progress includes the strain-rate windows (version
// 4). A checkpoint of another version (version 1 had no layout, version 2
// no output directory, version 3 no strain-rate windows) or layout is
// refused, naming both. A
// wrong magic, version, size, checksum or layout is a clear error; the file is
// written to <path>.tmp, flushed and renamed, so a crash never leaves a torn
// checkpoint under the real name.
#pragma once
#include <cstdint>
#include <string>

#include "protocols/penetration_run.hpp"

namespace malt::sim {

/// Written as version 5 (4 and the pinned grains); version 4 is read too.
constexpr unsigned kCheckpointVersion = 5;

/// `output_dir`: the absolute output directory of the run, recorded for
/// --resume ("": none recorded; resuming it then needs --out).
bool save_checkpoint(const std::string& path, const std::string& scene_text, const PenetrationRun& run,
                     std::string& error, const std::string& output_dir = {});
/// The same checkpoint in memory (a snapshot of the last good state), and
/// writing such bytes to a file atomically.
std::string checkpoint_bytes(const std::string& scene_text, const PenetrationRun& run,
                             const std::string& output_dir = {});
/// The same into `bytes`, reusing its memory (what it held is replaced).
void checkpoint_bytes_into(std::string& bytes, const std::string& scene_text, const PenetrationRun& run,
                           const std::string& output_dir = {});
bool write_checkpoint_bytes(const std::string& path, const std::string& bytes, std::string& error);

/// Where a checkpoint came from: the scene text (to rebuild the Scene
/// first) and the output directory of the run that wrote it.
struct CheckpointOrigin {
  std::string scene_text;
  std::string output_dir;  ///< absolute; "" if none was recorded
};
bool read_checkpoint_origin(const std::string& path, CheckpointOrigin& origin, std::string& error);
/// The scene text only.
bool read_checkpoint_scene(const std::string& path, std::string& scene_text, std::string& error);

/// Restores `run` (constructed from the checkpoint's scene) to the saved
/// state. Every count, offset, index and physical value is checked before
/// any is used (io/saved_run.hpp): a forged or damaged checkpoint is refused
/// with the first bad field named, and `run` is then left as it was.
bool load_checkpoint(const std::string& path, PenetrationRun& run, std::string& error);

/// What a checkpoint is loaded for: resuming its run, or as a prepared bed
/// (malt-sim prepare's bed.bin), which must be in phase penetrate with no
/// samples yet.
enum class CheckpointUse { resume, prepared_bed };

/// The whole file's bytes (the one place checkpoints and beds are read from
/// disk): a regular file (common/input_file.hpp), never a directory or FIFO.
bool read_checkpoint_file(const std::string& path, std::string& bytes, std::string& error);
/// The scene text and the state from a checkpoint's bytes in memory; `name`
/// is for messages (the file's path).
bool checkpoint_scene_from_bytes(const std::string& bytes, const std::string& name, std::string& scene_text,
                                 std::string& error);
bool checkpoint_origin_from_bytes(const std::string& bytes, const std::string& name, CheckpointOrigin& origin,
                                  std::string& error);
bool load_checkpoint_from_bytes(const std::string& bytes, const std::string& name, PenetrationRun& run,
                                std::string& error, CheckpointUse use = CheckpointUse::resume);

/// For files that carry a checkpoint inside them (io/repose_checkpoint.hpp):
/// one contact history in this format's layout, read back from `at` (false
/// past the end), and the format's checksum.
void append_history_bytes(std::string& bytes, const PairHistory& h);
bool read_history_bytes(const std::string& bytes, std::size_t& at, PairHistory& h);
std::uint64_t checkpoint_checksum(const std::string& bytes);

}  // namespace malt::sim
