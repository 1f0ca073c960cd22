#include "io/prepared_bed.hpp"

#include "io/checkpoint.hpp"
#include "protocols/bed_reuse.hpp"

namespace malt::sim {

bool open_prepared_bed(const std::string& bytes, const std::string& name, const Scene& scene, PenetrationRun& run,
                       std::string& error) {
  std::string bed_text;
  Scene bed_scene;
  if (!checkpoint_scene_from_bytes(bytes, name, bed_text, error) ||
      !parse_scene(bed_text, name + " (scene)", bed_scene, error))
    return false;
  error = bed_mismatch(bed_scene, scene);
  if (!error.empty()) return false;
  if (!load_checkpoint_from_bytes(bytes, name, run, error, CheckpointUse::prepared_bed)) return false;
  run.restart_penetration();
  return true;
}

}  // namespace malt::sim
