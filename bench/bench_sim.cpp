// What each physical effect costs in the DEM inner loop, and the engine's
// throughput, on one fixed settled bed. A plain program (each measurement is
// thousands of steps, not a micro-benchmark):
//   bench_sim SCENE.toml [--steps N] [--rounds R] [--json OUT.json] [--mask EFFECT_BITS] [--threads N]
// The bed is prepared once (settle + relax, as the run does) and kept as a
// checkpoint (out/bench_sim_bed_<scene name>.bin) so reruns skip it. Then, for
// each effect combination, the engine is restored to that state and timed
// over N steps with 1 thread and with all threads; the intruder is in the bed
// (its tip one third of the target depth down) so its contacts are counted.
// Reports ns per particle-step per core: wall time × threads / (grains × steps).
// With --rounds R the whole sweep is repeated R times, the combinations taking
// turns, and each row reports its fastest run: the host slows runs in bursts
// of tens of seconds, and the fastest run is the least disturbed one.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "bench_bed.hpp"
#include "io/checkpoint.hpp"
#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"

using namespace malt::sim;

namespace {

double time_steps(PenetrationRun& run, long steps) {
  World& w = run.world();
  StepError err;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    if (!w.step(err)) {
      std::fprintf(stderr, "bench_sim: %s\n", err.message().c_str());
      std::exit(1);
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Where a row's steps went, in µs per step: the step's parts on the
/// calling thread, then each force-pass thread's parts and waits.
void print_step_times(const World& w, double wall, long steps, double rebuild) {
  const World::StepTimes& t = w.step_times();
  const double us = 1e6 / static_cast<double>(steps);
  std::printf("    per step [us]: %.1f in all: drift %.1f, rebuilds %.1f, force pass %.1f (of it the plan %.1f), "
              "the rest %.1f\n", wall * us, t.drift * us, rebuild * us, t.forces * us, t.plan * us,
              (wall - t.drift - rebuild - t.forces) * us);
  for (std::size_t k = 0; k < t.threads.size(); ++k) {
    const World::PassTimes& p = t.threads[k];
    std::printf("    thread %zu [us]: pairs %.1f, waits %.1f, sums %.1f, grains %.1f, waits at the end %.1f\n", k,
                p.pairs * us, p.wait_pairs * us, p.sums * us, p.grains * us, p.wait_end * us);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::fprintf(stderr,
                 "usage: bench_sim SCENE.toml [--steps N] [--rounds R] [--json OUT.json] [--mask EFFECT_BITS] [--threads N]\n");
    return argc < 2 ? 2 : 0;
  }
  const std::string scene_path = argv[1];
  long steps = 2000;
  long rounds = 1;
  long only_mask = -1;  // --mask M: just this combination (profiling)
  long only_threads = 0;  // --threads N: just this thread count (profiling)
  std::string json = "out/bench_sim.json";
  // A value that is not a whole number in its range is an error, not a default.
  auto whole = [](const char* flag, const char* text, long lo, long hi, long& value) {
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || v < lo || v > hi) {
      std::fprintf(stderr, "bench_sim: %s: '%s' is not a whole number in [%ld, %ld]\n", flag, text, lo, hi);
      return false;
    }
    value = v;
    return true;
  };
  for (int i = 2; i < argc; i += 2) {
    const char* flag = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_sim: %s needs a value\n", flag);
      return 2;
    }
    const char* value = argv[i + 1];
    bool ok = true;
    if (std::strcmp(flag, "--steps") == 0) ok = whole(flag, value, 10, 100000000, steps);
    else if (std::strcmp(flag, "--rounds") == 0) ok = whole(flag, value, 1, 1000, rounds);
    else if (std::strcmp(flag, "--mask") == 0) ok = whole(flag, value, 0, 0xffff, only_mask);
    else if (std::strcmp(flag, "--threads") == 0) ok = whole(flag, value, 1, 1024, only_threads);
    else if (std::strcmp(flag, "--json") == 0) json = value;
    else {
      std::fprintf(stderr, "bench_sim: unknown option %s (see --help)\n", flag);
      return 2;
    }
    if (!ok) return 2;
  }
  std::string text;
  Scene scene;
  std::string error;
  // A missing file, or a directory, must not benchmark a default scene.
  if (!read_scene_text(scene_path, text, error) || !parse_scene(text, scene_path, scene, error)) {
    std::fprintf(stderr, "bench_sim: %s\n", error.c_str());
    return 2;
  }
  const std::string bed = bench::prepared_bench_bed(scene, text, "bench_sim", error);
  if (bed.empty()) {
    std::fprintf(stderr, "bench_sim: %s\n", error.c_str());
    return 1;
  }
  const int cores = omp_get_num_procs();
  struct Row {
    std::string effects;
    int threads;
    double ns_per_particle_step_core;  ///< the fastest of its runs
    double contacts_per_grain;
    std::vector<double> runs;  ///< ns of each round, in order
  };
  std::vector<Row> rows;
  const std::uint32_t masks[] = {0,
                                 kDamping,
                                 kDamping | kTangential,
                                 kDamping | kTangential | kRolling,
                                 kDamping | kTangential | kRolling | kTwisting,
                                 kDamping | kTangential | kRolling | kTwisting | kCohesion};
  std::size_t grains = 0;
  std::size_t bytes = 0;
  for (long round = 1; round <= rounds; ++round) {
    std::size_t row = 0;
    for (std::uint32_t mask : masks) {
      if (only_mask >= 0 && mask != static_cast<std::uint32_t>(only_mask)) continue;
      for (int threads : cores > 1 ? std::vector<int>{1, cores} : std::vector<int>{1}) {
        if (only_threads > 0 && threads != only_threads) continue;
        PenetrationRun run(scene);
        if (!load_checkpoint(bed, run, error)) {
          std::fprintf(stderr, "bench_sim: %s\n", error.c_str());
          return 1;
        }
        run.world().set_effects(mask);
        if (mask & kCohesion) {
          GrainInteraction g = run.world().settings().grains;
          if (g.cohesion == 0) g.cohesion = 100;  // a cohesive bed of the same grains
          run.world().set_grains(g);
          run.world().rebuild();  // the tail widens the neighbour cut-off
        }
        omp_set_num_threads(threads);
        time_steps(run, steps / 10);  // warm-up: caches, rebuilds
        const long builds0 = run.world().neighbors().builds();
        const BuildTimes rebuilt0 = run.world().neighbors().build_times();
        run.world().reset_step_times();
        const double wall = time_steps(run, steps);
        const long builds = run.world().neighbors().builds() - builds0;
        grains = run.world().particles().size();
        bytes = std::max(bytes, run.world().memory_bytes());
        const double ns = wall * 1e9 * threads / (static_cast<double>(grains) * static_cast<double>(steps));
        const double contacts = static_cast<double>(run.world().neighbors().entry_count()) / static_cast<double>(grains);
        if (row == rows.size()) rows.push_back({effect_list(mask), threads, ns, contacts, {}});
        Row& r = rows[row++];
        r.runs.push_back(ns);
        r.ns_per_particle_step_core = std::min(r.ns_per_particle_step_core, ns);
        if (rounds > 1) std::printf("round %ld/%ld  ", round, rounds);
        std::printf("%-48s threads %d: %7.1f ns per particle-step per core (%.1f neighbour entries per grain, "
                    "%ld list rebuilds, %.0f bytes per grain)\n", effect_list(mask).c_str(), threads, ns, contacts, builds,
                    static_cast<double>(run.world().memory_bytes()) / static_cast<double>(grains));
        print_step_times(run.world(), wall, steps, run.world().neighbors().build_times().total() - rebuilt0.total());
        std::fflush(stdout);
      }
    }
  }
  if (rounds > 1) {
    std::printf("fastest of %ld rounds:\n", rounds);
    for (const Row& r : rows) {
      std::printf("%-48s threads %d: %7.1f ns per particle-step per core (runs:", r.effects.c_str(), r.threads,
                  r.ns_per_particle_step_core);
      for (double ns : r.runs) std::printf(" %.1f", ns);
      std::printf(")\n");
    }
  }
  std::printf("grains %zu, memory at most %.0f bytes per grain\n", grains, static_cast<double>(bytes) / grains);
  const bool written = malt::write_file_atomically(
      json,
      [&](std::ostream& out, std::string&) {
        out << "{\n  \"scene\": \"" << scene_path << "\",\n  \"grains\": " << grains << ",\n  \"steps\": " << steps
            << ",\n  \"rounds\": " << rounds << ",\n  \"bytes_per_grain\": " << static_cast<double>(bytes) / grains
            << ",\n  \"rows\": [\n";
        for (std::size_t k = 0; k < rows.size(); ++k) {
          out << "    {\"effects\": \"" << rows[k].effects << "\", \"threads\": " << rows[k].threads
              << ", \"ns_per_particle_step_per_core\": " << rows[k].ns_per_particle_step_core
              << ", \"neighbour_entries_per_grain\": " << rows[k].contacts_per_grain << ", \"runs\": [";
          for (std::size_t q = 0; q < rows[k].runs.size(); ++q) out << (q ? ", " : "") << rows[k].runs[q];
          out << "]}" << (k + 1 < rows.size() ? "," : "") << "\n";
        }
        out << "  ]\n}\n";
        return true;
      },
      error);
  if (!written) {
    std::fprintf(stderr, "bench_sim: %s\n", error.c_str());
    return 1;
  }
  return 0;
}
