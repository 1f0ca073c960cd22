// Validation outputs: a Markdown table shaped like the paper's Tables 4 and 5
// (rows: shape / μ_og / cohesion, columns: bed types, cells "k (R²)"), a
// per-run CSV, and the F_p(z) data of every run for the Fig. 2-like plot.
#pragma once
#include <string>
#include <vector>

#include "validate/run_collector.hpp"
#include "validate/validator.hpp"

namespace malt::validate {

std::string results_markdown(const std::vector<RunResult>& results, const Diagnostics& diagnostics);
std::string results_csv(const std::vector<RunResult>& results);
/// run_id, depth, F_DEM, F_unmodified, F_modified for every usable sample.
std::string curves_csv(const std::vector<const Run*>& runs);

}  // namespace malt::validate
