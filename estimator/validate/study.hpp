// A study read like the paper's Tables 4 and 5: runs grouped by condition
// group (shape, μ_og, cohesion, type: paper::GroupKey), one Eq. 10 fit per
// group over the samples of all its runs (every tip angle Θ and every seed
// pooled), per-seed group fits for the seed spread, and |k − 1| summaries
// over groups, overall and per factor level.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "paper/paper_tables.hpp"
#include "validate/run_collector.hpp"
#include "validate/study_anova.hpp"
#include "validate/validator.hpp"

namespace malt::validate {

inline constexpr std::array<Variant, 2> kVariants{Variant::unmodified, Variant::modified};
inline std::size_t variant_index(Variant v) { return v == Variant::unmodified ? 0 : 1; }

struct StudyRun {
  const Run* run{nullptr};
  paper::GroupKey group;
  std::string seed;                     ///< "N" of a run id "NAME-seedN"; "" without one
  std::array<RunResult, 2> result;      ///< by variant_index
};

struct StudyGroup {
  paper::GroupKey group;
  const paper::PaperCell* paper{nullptr};  ///< nullptr: a custom group, not in the paper's tables
  std::vector<std::size_t> runs;           ///< indices into Study::runs, complete or not
  std::array<std::size_t, 2> runs_pooled{};  ///< complete, fitted runs whose samples were pooled
  std::vector<double> tip_angles_deg;      ///< distinct Θ of the pooled runs
  std::array<Fit, 2> pooled;               ///< Eq. 10 over all pooled samples, by variant_index
  std::array<std::map<std::string, Fit>, 2> per_seed;  ///< pooled per seed, when >= 2 seeds
};

struct Study {
  std::vector<StudyRun> runs;      ///< in the order the headers arrived
  std::vector<StudyGroup> groups;  ///< in GroupKey order
  std::size_t complete_runs() const;
};

/// Groups `runs` and fits them; rejections are noted in `diagnostics`.
Study build_study(const std::vector<const Run*>& runs, Diagnostics& diagnostics);
/// "N" of "NAME-seedN", "" when the id has no such suffix.
std::string seed_of(const std::string& run_id);

/// Mean and sample standard deviation (n − 1; NaN below 2 values).
struct Stat {
  std::size_t n{0};
  double mean{0}, std{0};
};
Stat stat_of(const std::vector<double>& values);

/// |k − 1| of every group with a pooled fit for `variant`.
std::vector<GroupResponse> group_responses(const Study& study, Variant variant);

/// One line of a breakdown: all groups, or those with one level of a factor.
struct LevelStat {
  std::string factor;  ///< "all", "type", "shape", "cohesion", "mu_og", "shape at mu_og 0.3"
  std::string level;
  Stat stat;
};
/// Overall, then per type, shape, cohesion and μ_og, then per shape at
/// μ_og = 0.3 (the paper's "same conditions" shape comparison, Sec. 3.4).
std::vector<LevelStat> breakdown(const std::vector<GroupResponse>& groups);

}  // namespace malt::validate
