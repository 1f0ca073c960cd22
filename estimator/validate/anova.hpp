// Analysis of variance of one response (|k − 1| in the study) on categorical
// factors, as the paper's Table 6: a linear model with dummy-coded main
// effects and pairwise interactions, fitted by rank-revealing QR (Eigen), so
// an unbalanced, partly crossed design (the paper's shapes exist only at
// μ_og = 0.3) gets each term's degrees of freedom from the rank it adds.
// F tests use Boost.Math's F distribution.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace malt::validate {

/// Observations: one response and one level label per factor each.
struct AnovaData {
  std::vector<std::string> factor_names;
  std::vector<std::vector<std::string>> levels;  ///< levels[factor][observation]
  std::vector<double> response;
};

/// A main effect (one factor) or a pairwise interaction (two).
struct AnovaTerm {
  std::vector<std::size_t> factors;
};

/// Which sums of squares a term gets (docs/validation.md says which
/// reproduces the paper's Table 6 and why):
///   type1: sequential, each term after the ones listed before it;
///   type2: each term after every other term that does not contain it;
///   type3: each term after all other terms (sum-to-zero coding).
enum class SumsOfSquares { type1, type2, type3 };
const char* sums_of_squares_name(SumsOfSquares t);

struct AnovaTermResult {
  std::string name;     ///< "type", "type:friction"
  double sum_sq{0};
  double df{0};         ///< rank the term adds; 0: not estimable in this design
  double f_value{0};    ///< NaN when df is 0
  double p_value{0};    ///< NaN when df is 0
  double eta_p2{0};     ///< partial η² = SS / (SS + SS_residual)
};

struct AnovaResult {
  bool ok{false};
  std::string error;
  SumsOfSquares sums{SumsOfSquares::type2};
  std::vector<AnovaTermResult> terms;
  double residual_sum_sq{0}, residual_df{0};
  double total_sum_sq{0};  ///< about the mean
  double r_squared{0};     ///< of the whole model
  double model_f{0}, model_p{0};  ///< whole model against the mean only
  std::size_t observations{0};
};

/// F = (SS/df) / (SS_res/df_res), its upper-tail p (Boost.Math fisher_f) and
/// partial η² = SS / (SS + SS_res); NaN where df or SS_res is not positive.
struct FTest {
  double f_value, p_value, eta_p2;
};
FTest f_test(double sum_sq, double df, double residual_sum_sq, double residual_df);

/// Fits `terms` (in order: the order matters for type1 only). Errors (no
/// observations, a factor index out of range, no residual degrees of freedom)
/// come back in `error`, never as numbers.
AnovaResult anova(const AnovaData& data, const std::vector<AnovaTerm>& terms, SumsOfSquares sums);

/// Every main effect, then every pairwise interaction that adds rank to the
/// main effects and the interactions before it, while leaving residual
/// degrees of freedom.
std::vector<AnovaTerm> all_estimable_pairwise_terms(const AnovaData& data);

/// "a", "a:b".
std::string term_name(const AnovaData& data, const AnovaTerm& term);

}  // namespace malt::validate
