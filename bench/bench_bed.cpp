#include "bench_bed.hpp"

#include <atomic>
#include <cstdio>

#include "atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "protocols/penetration_run.hpp"

namespace malt::sim::bench {

std::string prepared_bench_bed(const Scene& scene, const std::string& scene_text, const char* tool,
                               std::string& error) {
  if (!malt::ensure_directory("out", error)) return "";
  const std::string bed = "out/bench_sim_bed_" + scene.name + ".bin";  // cache, outside docs/
  PenetrationRun probe(scene);
  std::string why;
  if (load_checkpoint(bed, probe, why)) return bed;
  std::fprintf(stderr, "%s: preparing the bed (%s)\n", tool, why.c_str());
  PenetrationRun prep(scene);
  prep.start();
  std::atomic<bool> stop{false};
  RunHooks hooks;
  hooks.on_progress = [&](const World&, const RunState& st) {
    if (st.phase == Phase::penetrate && prep.depth() > scene.penetration.target_depth / 3) stop = true;
  };
  if (prep.run(stop, hooks, error) == RunStatus::failed || !save_checkpoint(bed, scene_text, prep, error)) return "";
  return bed;
}

}  // namespace malt::sim::bench
