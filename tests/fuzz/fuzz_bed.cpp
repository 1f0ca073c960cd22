// libFuzzer target: arbitrary bytes as a prepared bed for a run of a fixed
// scene (malt-sim run SCENE --bed bed.bin). Never a crash; a refused bed
// leaves the run untouched; an accepted one is in phase penetrate with the
// run's intruder and steps. See sim_fuzz_helpers.hpp for how the bytes
// become a file. Seeds: genuine files of kScene below (20 grains), made with
//   malt-sim prepare SCENE.toml --out bed --quiet      -> corpus/beds/bed_20_grains.bin
//   malt-sim run SCENE.toml --out run --quiet --stop-after-steps 1000
//                                                      -> corpus/checkpoints/settle_20_grains.bin
// and, with "[strain_rate] enabled = true, cell = 0.0012, window_depth =
// 0.0004, every_steps = 2" added (name "fuzz-strain") and --stop-after-steps
// 3400, corpus/checkpoints/strain_windows_20_grains.bin (strain-rate windows
// done and in progress); each also as *.payload: the file without its
// 20-byte header and 8-byte checksum. Make them again when the checkpoint
// format changes.
#include <omp.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/prepared_bed.hpp"
#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"
#include "sim_fuzz_helpers.hpp"

namespace {
// The scene of the seed beds (tests/fuzz/corpus/beds/README).
const char* kScene = R"([scene]
name = "fuzz-bed"
seed = 7
[material]
youngs_modulus = 1e7
[bed]
size_x = 0.005
size_y = 0.005
particles = 20
[engine]
timestep = 2e-5
[preparation]
settle_speed = 0.05
settle_time_max = 0.05
relax_time = 0.002
[intruder]
base_half_width = 0.0015
body_length = 0.003
[penetration]
target_depth = 0.001
[output]
directory = "fuzz-bed"
)";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace malt::sim;
  omp_set_num_threads(1);
  static const Scene scene = [] {
    Scene s;
    std::string error;
    if (!parse_scene(kScene, "fuzz-bed.toml", s, error)) std::abort();
    return s;
  }();
  const std::string file = fuzz::as_checkpoint_file(data, size);
  PenetrationRun run(scene);
  std::string error;
  if (!open_prepared_bed(file, "fuzz.bin", scene, run, error)) {
    if (error.empty() || run.world().particles().size() != 0) std::abort();
    return 0;
  }
  if (run.state().phase != Phase::penetrate || !run.world().intruder().present) std::abort();
  fuzz::step_a_little(run.world());
  return 0;
}
