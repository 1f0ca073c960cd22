#include "io/phase_costs_output.hpp"

#include <nlohmann/json.hpp>

#include "atomic_file.hpp"

namespace malt::sim {

bool write_phase_costs_json(const PenetrationRun& run, const std::string& dir, int threads, std::string& error) {
  nlohmann::json phases = nlohmann::json::array();
  long steps = 0;
  for (std::size_t k = 0; k < run.phase_costs().size(); ++k) {
    const PhaseCost& c = run.phase_costs()[k];
    if (c.steps == 0) continue;
    steps += c.steps;
    const double particle_steps = static_cast<double>(c.steps) * static_cast<double>(c.grains);
    const BuildTimes& b = c.rebuild;
    nlohmann::json j{{"phase", phase_name(static_cast<Phase>(k))},
                     {"steps", c.steps},
                     {"grains", c.grains},
                     {"rebuilds", c.rebuilds},
                     {"seconds", c.seconds},
                     {"output_seconds", c.output_seconds},
                     {"rebuild_seconds", {{"sort", b.sort}, {"search", b.search}, {"file", b.file},
                                          {"carry", b.carry}, {"store", b.store}, {"total", b.total()}}},
                     {"rebuild_share", c.seconds > 0 ? b.total() / c.seconds : 0.0},
                     {"ns_per_particle_step_per_core",
                      particle_steps > 0 ? c.seconds * 1e9 * threads / particle_steps : 0.0}};
    // Grains are fewer than the bed while the rain still falls: per grain at the phase's end.
    if (c.rebuilds > 0) {
      j["steps_per_rebuild"] = static_cast<double>(c.steps) / static_cast<double>(c.rebuilds);
      j["ns_per_grain_per_rebuild"] =
          c.grains > 0 ? b.total() * 1e9 / (static_cast<double>(c.rebuilds) * static_cast<double>(c.grains)) : 0.0;
    }
    phases.push_back(j);
  }
  if (steps == 0) return true;
  const nlohmann::json out{{"threads", threads},
                           {"note", "wall time of this process (a resumed run counts from its resumption)"},
                           {"phases", phases}};
  return write_file_atomically(dir + "/phase_costs.json", out.dump(2) + "\n", error);
}

}  // namespace malt::sim
