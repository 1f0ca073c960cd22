// A sand pile's result as files and as an LCM message: result.json (φ, the
// fit, the scale, the cost), surface.csv (the fitted surface grains, for
// scripts/plot_pile.py), pile.csv (every grain on the saucer, ρ and z), and
// repose.lcm (one repose_result_t, channel MALT_REPOSE_RESULT), each written
// atomically.
#pragma once
#include <string>

#include "analysis/pile_slope.hpp"
#include "malt_rt/repose_result_t.hpp"
#include "protocols/repose_run.hpp"

namespace malt::sim {

/// repose_result_t.status.
namespace repose_status {
constexpr int stopped = 0;      ///< the discharge stopped, φ fitted
constexpr int not_stopped = 1;  ///< fitted, but discharge_time_max came first
constexpr int no_fit = 2;       ///< fewer than 3 surface grains in the fit range
}  // namespace repose_status

int repose_status_of(const ReposeRun& run, const PileSlope& fit);
/// Number-weighted mean grain diameter of the scene [m].
double mean_diameter(const Scene& s);
malt_rt::repose_result_t repose_message(const ReposeRun& run, const PileSlope& fit, double wall);
std::string repose_json(const ReposeRun& run, const PileSlope& fit, double wall);
bool write_repose_results(const ReposeRun& run, const PileSlope& fit, const std::string& dir, double wall,
                          std::string& error);

}  // namespace malt::sim
