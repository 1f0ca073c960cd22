// The paper's Table 6 ANOVA over condition groups: the factors shape,
// cohesion, type and interface friction of each group's |k − 1|, and the
// paper's model (the main effects and type:friction) or all estimable
// pairwise interactions.
#pragma once
#include <vector>

#include "paper/paper_tables.hpp"
#include "validate/anova.hpp"

namespace malt::validate {

struct GroupResponse {
  paper::GroupKey group;
  double abs_k_minus_1{0};
};

/// Factors in Table 6's order: shape, cohesion, type, friction.
enum StudyFactor : std::size_t { kShapeFactor = 0, kCohesionFactor = 1, kTypeFactor = 2, kFrictionFactor = 3 };
AnovaData study_anova_data(const std::vector<GroupResponse>& groups);
/// shape + cohesion + type + friction + type:friction (Sec. 3.4).
std::vector<AnovaTerm> paper_anova_terms();
/// The SS type that reproduces Table 6 from Table 5 (tests/estimator/test_study_anova.cpp).
inline constexpr SumsOfSquares kPaperSumsOfSquares = SumsOfSquares::type2;
/// Table 5's 56 groups as responses (modified model's |k − 1|).
std::vector<GroupResponse> paper_table5_responses();
std::vector<GroupResponse> paper_table4_responses();

}  // namespace malt::validate
