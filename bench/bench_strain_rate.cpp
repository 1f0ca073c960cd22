// What the strain-rate probe (protocols/strain_rate_probe.hpp) adds to a
// penetration run, on the settled bed of bench_sim (bench_bed.hpp):
//   bench_strain_rate SCENE.toml [--steps N] [--rounds R] [--every E]
// Times N engine steps on one thread without the probe and with it (a
// snapshot of the grains every E steps, default the scene's every_steps),
// the two taking turns R times, and reports the fastest of each; then the
// cost of closing a window (Eq. 12-13 on every cell and the failure rule).
// The probe's grid and settings are the scene's [strain_rate] ones, or
// their defaults. Measures; asserts nothing.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_bed.hpp"
#include "io/checkpoint.hpp"
#include "protocols/penetration_run.hpp"
#include "protocols/strain_rate_probe.hpp"
#include "scene/scene.hpp"

using namespace malt::sim;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// N steps, with a probe snapshot every `every` steps (0: none); wall seconds.
double time_steps(PenetrationRun& run, long steps, long every, StrainRateAccumulator& sums) {
  World& w = run.world();
  StepError err;
  const auto t0 = Clock::now();
  for (long k = 0; k < steps; ++k) {
    if (!w.step(err)) {
      std::fprintf(stderr, "bench_strain_rate: %s\n", err.message().c_str());
      std::exit(1);
    }
    if (every > 0 && w.steps() % every == 0) sums.add(w.particles());
  }
  return seconds_since(t0);
}

bool whole(const char* flag, const char* text, long lo, long hi, long& value) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi) {
    std::fprintf(stderr, "bench_strain_rate: %s: '%s' is not a whole number in [%ld, %ld]\n", flag, text, lo, hi);
    return false;
  }
  value = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
    std::fprintf(stderr, "usage: bench_strain_rate SCENE.toml [--steps N] [--rounds R] [--every E]\n");
    return argc < 2 ? 2 : 0;
  }
  long steps = 2000, rounds = 3, every = 0;
  for (int i = 2; i < argc; i += 2) {
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_strain_rate: %s needs a value\n", argv[i]);
      return 2;
    }
    bool ok = false;
    if (std::strcmp(argv[i], "--steps") == 0) ok = whole(argv[i], argv[i + 1], 10, 100000000, steps);
    else if (std::strcmp(argv[i], "--rounds") == 0) ok = whole(argv[i], argv[i + 1], 1, 1000, rounds);
    else if (std::strcmp(argv[i], "--every") == 0) ok = whole(argv[i], argv[i + 1], 1, 1000000, every);
    else std::fprintf(stderr, "bench_strain_rate: unknown option %s\n", argv[i]);
    if (!ok) return 2;
  }
  std::string text, error;
  Scene scene;
  if (!read_scene_text(argv[1], text, error) || !parse_scene(text, argv[1], scene, error)) {
    std::fprintf(stderr, "bench_strain_rate: %s\n", error.c_str());
    return 2;
  }
  if (every == 0) every = scene.strain_rate.every_steps;
  const std::string bed = bench::prepared_bench_bed(scene, text, "bench_strain_rate", error);
  if (bed.empty()) {
    std::fprintf(stderr, "bench_strain_rate: %s\n", error.c_str());
    return 1;
  }
  omp_set_num_threads(1);
  double plain = 1e300, probed = 1e300;
  std::size_t grains = 0;
  StrainRateAccumulator last;
  for (long round = 1; round <= rounds; ++round) {
    for (const bool with_probe : {false, true}) {
      PenetrationRun run(scene);
      if (!load_checkpoint(bed, run, error)) {
        std::fprintf(stderr, "bench_strain_rate: %s\n", error.c_str());
        return 1;
      }
      StrainRateAccumulator sums(strain_rate_grid(scene, run.state().bed.surface_height));
      time_steps(run, steps / 10, 0, sums);  // warm-up: caches, rebuilds
      const double wall = time_steps(run, steps, with_probe ? every : 0, sums);
      grains = run.world().particles().size();
      (with_probe ? probed : plain) = std::min(with_probe ? probed : plain, wall);
      std::printf("round %ld/%ld %s: %.1f ns per particle-step\n", round, rounds,
                  with_probe ? "with the probe   " : "without the probe", wall * 1e9 / (grains * steps));
      if (with_probe) last = sums;
    }
  }
  // A snapshot alone, timed over many: the probe's work per grain, which
  // the whole-step comparison above cannot resolve below its noise.
  PenetrationRun bed_run(scene);
  if (!load_checkpoint(bed, bed_run, error)) {
    std::fprintf(stderr, "bench_strain_rate: %s\n", error.c_str());
    return 1;
  }
  double snapshot_ns = 1e300;
  for (long round = 0; round < rounds; ++round) {
    StrainRateAccumulator sums(last.grid());
    const auto t_add = Clock::now();
    const int adds = 500;
    for (int k = 0; k < adds; ++k) sums.add(bed_run.world().particles());
    snapshot_ns = std::min(snapshot_ns, seconds_since(t_add) * 1e9 / (adds * static_cast<double>(grains)));
  }
  // Closing a window: the field of every cell and the failure rule.
  const StrainRateGrid grid = last.grid();
  const auto t0 = Clock::now();
  int closes = 0;
  double ignored = 0;
  while (closes < 3 || seconds_since(t0) < 0.2) {
    const StrainRateField f = last.field();
    FailureRule rule;
    rule.threshold = scene.strain_rate.threshold_factor * scene.penetration.velocity /
                     (2 * scene.penetration.intruder.base_half_width);
    rule.axis_x = 0.5 * scene.bed.size_x;
    rule.half_width = scene.penetration.intruder.base_half_width;
    rule.tip_z = 0;
    ignored += classify_failure(f, rule).surface_reach;
    ++closes;
  }
  const double close_ms = seconds_since(t0) * 1e3 / closes;
  const double per_step = 1e9 / (static_cast<double>(grains) * static_cast<double>(steps));
  std::printf("grains %zu, grid %d x %d cells of %.2f mm, a snapshot every %ld steps, %ld steps, fastest of %ld:\n",
              grains, grid.nx, grid.nz, grid.cell * 1e3, every, steps, rounds);
  std::printf("  without the probe %.1f, with it %.1f ns per particle-step (%+.2f %%)\n", plain * per_step,
              probed * per_step, 100.0 * (probed / plain - 1.0));
  std::printf("  one snapshot: %.2f ns per grain, so %.3f %% of a step's cost at one snapshot every %ld steps\n",
              snapshot_ns, 100.0 * snapshot_ns / (static_cast<double>(every) * plain * per_step), every);
  std::printf("  closing a window (Eq. 12-13 on %d cells + the rule): %.3f ms%s\n", grid.nx * grid.nz, close_ms,
              ignored == 12345.678 ? " " : "");
  return 0;
}
