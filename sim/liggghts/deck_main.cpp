// malt-sim-deck SCENE.toml OUTDIR: writes the LIGGGHTS deck of a scene (see
// deck_writer.hpp) and prints its step plan, one key=value per line, for
// scripts (scripts/run_liggghts_bench.sh reads it).
// malt-sim-deck --forces FORCE.dat: reads what such a deck wrote with our
// reader and prints "depth_m fz_N" per sample (the liggghts ctest uses it).
// Exit status (cli/exit_codes.hpp): done, bad_input for a wrong command line,
// failed for anything else (a bad scene included).
#include <cstdio>
#include <array>
#include <string>
#include <vector>

#include "cli/exit_codes.hpp"
#include "liggghts/deck_writer.hpp"
#include "scene/scene.hpp"

using malt::sim::ExitCode;
using malt::sim::exit_status;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s SCENE.toml OUTDIR\n       %s --forces FORCE.dat\n", argv[0], argv[0]);
    return exit_status(ExitCode::bad_input);
  }
  std::string error;
  if (std::string(argv[1]) == "--forces") {
    std::vector<malt::sim::LiggghtsForce> df;
    if (!malt::sim::read_liggghts_forces(argv[2], df, error)) {
      std::fprintf(stderr, "malt-sim-deck: %s\n", error.c_str());
      return exit_status(ExitCode::failed);
    }
    for (const auto& s : df) std::printf("%.9g %.9g\n", s.depth, s.fz);
    std::fprintf(stderr, "malt-sim-deck: %zu samples\n", df.size());
    return exit_status(ExitCode::done);
  }
  malt::sim::Scene scene;
  if (!malt::sim::load_scene(argv[1], scene, error)) {
    std::fprintf(stderr, "malt-sim-deck: %s\n", error.c_str());
    return exit_status(ExitCode::failed);
  }
  malt::sim::LiggghtsDeckPlan plan;
  if (!malt::sim::write_liggghts_deck(scene, argv[2], plan, error)) {
    std::fprintf(stderr, "malt-sim-deck: %s\n", error.c_str());
    return exit_status(ExitCode::failed);
  }
  std::printf("deck=%s/in.penetration\nparticles=%ld\nsettle_chunk=%ld\nsettle_min=%ld\nsettle_max=%ld\n"
              "relax_steps=%ld\npen_steps=%ld\nsample_every=%ld\n",
              argv[2], scene.bed.particles, plan.settle_chunk_steps, plan.settle_min_chunks, plan.settle_max_chunks,
              plan.relax_steps, plan.penetration_steps, plan.sample_every);
  return exit_status(ExitCode::done);
}
