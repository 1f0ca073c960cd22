#include "cli/import_liggghts.hpp"

#include <array>
#include <cstdio>
#include <vector>

#include "output_directory.hpp"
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
  std::vector<std::array<double, 2>> depth_force;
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
  st.settled = true;
  st.bed.packing_fraction = o.packing;
  st.bed.surface_height = o.surface;
  for (const auto& [depth, fz] : depth_force) {
    Sample s;
    s.depth = depth;
    s.time = (depth + scene.penetration.start_gap) / scene.penetration.velocity;
    s.force = Vec3(0, 0, fz);
    st.samples.push_back(s);
  }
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
  if (!write_results(run, dir, run_end_status::complete, 0.0, "imported from LIGGGHTS: " + o.forces_path, error,
                     "liggghts")) {
    std::fprintf(stderr, "malt-sim import-liggghts: %s\n", error.c_str());
    return ExitCode::failed;
  }
  std::printf("imported %zu LIGGGHTS samples into %s/run.lcm and %s/samples.csv\n", depth_force.size(), dir.c_str(),
              dir.c_str());
  return ExitCode::done;
}

}  // namespace malt::sim
