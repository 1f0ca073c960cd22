// A study's report beside the paper's: study.md (Tables 4 and 5 cell by
// cell, ours and the paper's, group summaries, Table 6, the seed spread),
// groups.csv, runs.csv, anova.csv and curves.csv (the F_p(z) of every
// run for scripts/plot_study.py).
#pragma once
#include <string>

#include "validate/anova.hpp"
#include "validate/study.hpp"

namespace malt::validate {

struct StudyReportOptions {
  bool all_pairwise{false};  ///< all estimable pairwise interactions instead of the paper's model
  SumsOfSquares sums{kPaperSumsOfSquares};
};

/// The ANOVA of one variant's group |k − 1| under `options`.
AnovaResult study_anova(const Study& study, Variant variant, const StudyReportOptions& options);

std::string study_markdown(const Study& study, const Diagnostics& diagnostics, const StudyReportOptions& options);
std::string study_groups_csv(const Study& study);
std::string study_runs_csv(const Study& study);
std::string study_anova_csv(const Study& study, const StudyReportOptions& options);
/// run_id, group, seed, theta_deg, z_m, F_DEM, F_model_unmodified, F_model_modified.
std::string study_curves_csv(const Study& study);

}  // namespace malt::validate
