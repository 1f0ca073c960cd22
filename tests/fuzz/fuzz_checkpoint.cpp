// libFuzzer target: arbitrary bytes as a checkpoint to resume (malt-sim run
// --resume). Never a crash, in the loader or in the steps after it; an
// accepted checkpoint holds the scene's grain count. See sim_fuzz_helpers.hpp
// for how the bytes become a file. Seeds: tests/fuzz/corpus/checkpoints.
#include <omp.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/checkpoint.hpp"
#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"
#include "sim_fuzz_helpers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace malt::sim;
  omp_set_num_threads(1);
  const std::string file = fuzz::as_checkpoint_file(data, size);
  std::string text, error;
  Scene scene;
  if (!checkpoint_scene_from_bytes(file, "fuzz.bin", text, error) ||
      !parse_scene(text, "fuzz.bin (scene)", scene, error)) {
    if (error.empty()) std::abort();  // a refusal says why
    return 0;
  }
  if (scene.bed.particles > 2000) return 0;  // the loader bounds counts by the bytes; keep runs short
  PenetrationRun run(scene);
  if (!load_checkpoint_from_bytes(file, "fuzz.bin", run, error)) {
    if (error.empty() || run.world().particles().size() != 0) std::abort();  // said why, run untouched
    return 0;
  }
  if (static_cast<long>(run.world().particles().size()) != scene.bed.particles) std::abort();
  fuzz::step_a_little(run.world());
  return 0;
}
