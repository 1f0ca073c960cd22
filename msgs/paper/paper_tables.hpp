// The paper's results as data (Iikawa & Katsuragi 2025): Table 4 (k and R² of
// Eq. 10, unmodified model), Table 5 (the same, modified model, Table 7),
// Table 6 (ANOVA of |k − 1| of Table 5) and the numbers Sec. 2.2.2 and 3.4
// quote from them, so a study report can put our numbers beside the paper's.
//
// One row of Tables 4/5 is a condition GROUP: shape, μ_og, C/μ_gg (0 or
// 1 kPa) and bed type. The five tip angles Θ of a group share one k: the
// tables have 7 × 2 rows × 4 types = 56 cells while the study has 280
// conditions (Sec. 2.1), so each cell pools its five Θ in one regression.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "malt/malt.hpp"

namespace malt::paper {

/// Identifies one cell of Tables 4 and 5.
struct GroupKey {
  Shape shape{Shape::cone};
  double interface_friction{0.3};  ///< μ_og [-]
  bool cohesive{false};            ///< C/μ_gg = 1 kPa (else 0)
  std::string type{"A"};           ///< bed type: A-D in the paper, any name in a custom study
};
bool operator<(const GroupKey& a, const GroupKey& b);
bool operator==(const GroupKey& a, const GroupKey& b);
/// "cone mu0.3 dry A".
std::string group_label(const GroupKey& g);

struct PaperCell {
  GroupKey group;
  double k_unmodified{0}, r2_unmodified{0};  ///< Table 4
  double k_modified{0}, r2_modified{0};      ///< Table 5
};

/// The 56 cells in the tables' order: rows (cone μ_og 0, 0.1, 0.3; SP 0.3;
/// TP 0.3; cone 0.5, 0.7), within a row dry then cohesive, then types A-D.
const std::vector<PaperCell>& paper_cells();
/// The cell of `g`, or nullptr when the paper has no such group.
const PaperCell* find_paper_cell(const GroupKey& g);

/// One row of the tables' layout: a shape at one μ_og.
struct TableRow {
  Shape shape;
  double interface_friction;
};
const std::vector<TableRow>& paper_table_rows();

/// Table 6, in its order: shape, cohesion, type, friction, type:friction, residual.
struct AnovaRow {
  const char* factor;  ///< the paper's name
  double sum_sq;
  double df;
  double f_value;      ///< NaN for the residual
  double p_value;      ///< NaN for the residual
  double eta_p2;       ///< partial η², NaN for the residual
};
const std::vector<AnovaRow>& paper_table6();

/// Numbers the text quotes.
struct PaperQuotes {
  double unmodified_mean = 0.486, unmodified_std = 0.521;  ///< Sec. 2.2.2, from Table 4
  double modified_mean = 0.208, modified_std = 0.155;      ///< Sec. 3.4, from Table 5
  double anova_r2 = 0.708, anova_p = 0.000423;             ///< Sec. 3.4, the whole ANOVA model
  /// Sec. 3.4: |k − 1| of Table 5 per shape at μ_og = 0.3 ("same conditions").
  double cone_mean = 0.165, cone_std = 0.151;
  double sp_mean = 0.182, sp_std = 0.157;
  double tp_mean = 0.199, tp_std = 0.125;
};
inline constexpr PaperQuotes kQuotes{};

}  // namespace malt::paper
