#include "cli/import_liggghts.hpp"

#include <array>
#include <cstdio>
#include <vector>

#include "output_directory.hpp"
#include "io/liggghts_result.hpp"
#include "io/run_log.hpp"
#include "io/run_messages.hpp"
#include "liggghts/deck_writer.hpp"
#include "protocols/penetration_run.hpp"

namespace malt::sim {

ExitCode import_liggghts(const ImportOptions& o) {
  Scene scene;
  std::string error;
  if (!load_scene(o.scene_path, scene, error)) {
    std::fprintf(stderr, "malt-sim import-liggghts: %s\n", error.c_str());
    return ExitCode::bad_input;
  }
  std::vector<LiggghtsForce> depth_force;
  if (!read_liggghts_forces(o.forces_path, depth_force, error)) {
    std::fprintf(stderr, "malt-sim import-liggghts: %s\n", error.c_str());
    return ExitCode::bad_input;
  }
  if (!(o.packing > 0 && o.packing < 1)) {
    std::fprintf(stderr, "malt-sim import-liggghts: --packing must be in (0, 1) (the bed's psi, from the LIGGGHTS log)\n");
    return ExitCode::bad_input;
  }
  PenetrationRun run(scene);  // no grains: a carrier for the header and the samples
  RunState& st = run.state();
  st.phase = Phase::done;
  set_liggghts_bed(st, o.packing, o.surface);
  for (const LiggghtsForce& f : depth_force) st.samples.push_back(liggghts_sample(scene, f));
  // A force file that stops before the target depth is never a complete run.
  const std::string shortfall = liggghts_shortfall(scene, st.samples);
  if (o.out_given && o.out_dir.empty()) {
    std::fprintf(stderr, "malt-sim import-liggghts: --out: an empty output directory name\n");
    return ExitCode::bad_input;
  }
  OutputDirectory directory;  // created and locked; held to the end
  if (!directory.open(o.out_given ? o.out_dir : scene.output.directory + "-liggghts", "malt-sim import-liggghts",
                      error)) {
    std::fprintf(stderr, "malt-sim import-liggghts: %s\n", error.c_str());
    return directory.in_use() ? ExitCode::in_use : ExitCode::failed;
  }
  const std::string& dir = directory.path();
  const int status = shortfall.empty() ? run_end_status::complete : run_end_status::failed;
  const std::string message =
      "imported from LIGGGHTS: " + o.forces_path + (shortfall.empty() ? "" : "; " + shortfall);
  if (!write_results(run, dir, status, 0.0, message, error, "liggghts")) {
    std::fprintf(stderr, "malt-sim import-liggghts: %s\n", error.c_str());
    return ExitCode::failed;
  }
  std::printf("imported %zu LIGGGHTS samples into %s/run.lcm and %s/samples.csv\n", depth_force.size(), dir.c_str(),
              dir.c_str());
  if (!shortfall.empty()) {
    std::fprintf(stderr, "malt-sim import-liggghts: %s: %s; the run is marked failed, not complete\n",
                 o.forces_path.c_str(), shortfall.c_str());
    return ExitCode::failed;
  }
  return ExitCode::done;
}

}  // namespace malt::sim
