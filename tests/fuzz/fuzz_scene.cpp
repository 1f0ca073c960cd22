// libFuzzer target: arbitrary text as a DEM scene file. Never a crash; an
// accepted scene keeps what parse_scene promises (one ratio per diameter,
// some ratio > 0, a box that holds the grains and, unless it is a sand
// pile, the intruder), and a small penetration scene rains its bed and
// steps. Seeds: tests/fuzz/corpus/scenes, sim/scenes and tests/sim/data.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"
#include "sim_fuzz_helpers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace malt::sim;
  omp_set_num_threads(1);
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scene s;
  std::string error;
  if (!parse_scene(text, "fuzz.toml", s, error)) {
    if (error.empty()) std::abort();
    return 0;
  }
  const BedSpec& b = s.bed;
  double ratio = 0, d_max = 0;
  for (double x : b.number_ratio) ratio += x;
  for (double d : b.diameters) d_max = std::max(d_max, d * b.diameter_scale);
  const Vec3 half = IntruderSurface(s.penetration.intruder).half_extent();
  if (b.diameters.size() != b.number_ratio.size() || !(ratio > 0) ||
      b.size_x < kMinGrainsAcross * d_max || b.size_y < kMinGrainsAcross * d_max)
    std::abort();
  // A sand pile (malt-sim repose) has no intruder: the box need not hold one,
  // and it is not a penetration run.
  if (s.repose.present) return 0;
  if (!(2 * half.x() < b.size_x && 2 * half.y() < b.size_y)) std::abort();
  if (b.particles > 300) return 0;  // keep each input fast
  PenetrationRun run(s);
  run.start();
  fuzz::step_a_little(run.world());
  return 0;
}
