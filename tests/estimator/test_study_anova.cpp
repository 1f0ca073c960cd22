// The paper's tables as data, and the study ANOVA against them: Tables 4
// and 5 give the quoted |k − 1| means, and Table 5's 56 k values give
// Table 6 (docs/validation.md, "Reading a study like the paper's tables").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "paper/paper_tables.hpp"
#include "validate/study.hpp"
#include "validate/study_anova.hpp"

using namespace malt::validate;
namespace paper = malt::paper;

namespace {

std::vector<double> values(const std::vector<GroupResponse>& g) {
  std::vector<double> v;
  for (const auto& x : g) v.push_back(x.abs_k_minus_1);
  return v;
}

const LevelStat& level(const std::vector<LevelStat>& b, const std::string& factor, const std::string& lvl) {
  for (const LevelStat& s : b)
    if (s.factor == factor && s.level == lvl) return s;
  ADD_FAILURE() << "no " << factor << " " << lvl;
  static const LevelStat none{};
  return none;
}

/// The paper prints k to two decimals; the ANOVA it ran used unrounded k.
/// The range of each output over `draws` tables whose k are the printed ones
/// plus U(-0.005, 0.005) is how far rounding alone can move it.
struct Envelope {
  std::vector<double> lo, hi;  ///< per Table 6 row (5 terms, residual), then R², then model p
};
Envelope rounding_envelope(SumsOfSquares sums, int draws) {
  Envelope e{std::vector<double>(8, 1e300), std::vector<double>(8, -1e300)};
  std::mt19937_64 rng(20250101);
  std::uniform_real_distribution<double> u(-0.005, 0.005);
  for (int d = 0; d < draws; ++d) {
    std::vector<GroupResponse> g;
    for (const auto& c : paper::paper_cells()) g.push_back({c.group, std::fabs(c.k_modified + u(rng) - 1.0)});
    const AnovaResult r = anova(study_anova_data(g), paper_anova_terms(), sums);
    std::vector<double> out;
    for (const auto& t : r.terms) out.push_back(t.sum_sq);
    out.push_back(r.residual_sum_sq);
    out.push_back(r.r_squared);
    out.push_back(r.model_p);
    for (std::size_t i = 0; i < 8; ++i) {
      e.lo[i] = std::min(e.lo[i], out[i]);
      e.hi[i] = std::max(e.hi[i], out[i]);
    }
  }
  return e;
}

std::vector<double> paper_outputs() {
  std::vector<double> v;
  for (const auto& row : paper::paper_table6()) v.push_back(row.sum_sq);
  v.push_back(paper::kQuotes.anova_r2);
  v.push_back(paper::kQuotes.anova_p);
  return v;
}

}  // namespace

TEST(PaperTables, FiftySixGroupsSevenRowsTimesCohesionTimesType) {
  const auto& cells = paper::paper_cells();
  ASSERT_EQ(cells.size(), 56u);
  std::set<paper::GroupKey> keys;
  for (const auto& c : cells) keys.insert(c.group);
  EXPECT_EQ(keys.size(), 56u);
  for (const auto& row : paper::paper_table_rows())
    for (bool coh : {false, true})
      for (const char* t : {"A", "B", "C", "D"})
        EXPECT_NE(paper::find_paper_cell({row.shape, row.interface_friction, coh, t}), nullptr);
  EXPECT_EQ(paper::find_paper_cell({malt::Shape::square_pyramid, 0.5, false, "A"}), nullptr);  // SP only at 0.3
  // Spot checks against the printed tables.
  const auto* c = paper::find_paper_cell({malt::Shape::cone, 0.0, false, "C"});
  ASSERT_NE(c, nullptr);
  EXPECT_DOUBLE_EQ(c->k_unmodified, 3.35);
  EXPECT_DOUBLE_EQ(c->k_modified, 1.67);
  const auto* tp = paper::find_paper_cell({malt::Shape::triangular_prism, 0.3, false, "D"});
  ASSERT_NE(tp, nullptr);
  EXPECT_DOUBLE_EQ(tp->r2_modified, 0.92);
}

TEST(PaperTables, Table4GivesTheQuotedUnmodifiedMeanAndStd) {
  const Stat s = stat_of(values(paper_table4_responses()));
  EXPECT_EQ(s.n, 56u);
  EXPECT_NEAR(s.mean, paper::kQuotes.unmodified_mean, 5e-4);  // 0.48643
  EXPECT_NEAR(s.std, paper::kQuotes.unmodified_std, 5e-4);    // 0.52117
}

TEST(PaperTables, Table5GivesTheQuotedModifiedMeanAndItsStdWithinRounding) {
  const Stat s = stat_of(values(paper_table5_responses()));
  EXPECT_NEAR(s.mean, paper::kQuotes.modified_mean, 5e-4);  // 0.20821
  // The printed k give 0.15409, the paper quotes 0.155: the k it averaged
  // were not rounded. Moving each |k - 1| by at most 0.005 moves a sample
  // std by at most 0.005 sqrt(n / (n - 1)) = 0.00505 (the std is the norm of
  // the centred vector over sqrt(n - 1)), so 0.155 is within rounding.
  EXPECT_NEAR(s.std, 0.15409, 5e-5);
  EXPECT_NEAR(s.std, paper::kQuotes.modified_std, 0.005 * std::sqrt(56.0 / 55.0));
}

TEST(PaperTables, Table5GivesTheQuotedShapeMeansAtTheSameConditions) {
  const auto b = breakdown(paper_table5_responses());
  const auto& cone = level(b, "shape at mu_og 0.3", "cone").stat;
  const auto& sp = level(b, "shape at mu_og 0.3", "sp").stat;
  const auto& tp = level(b, "shape at mu_og 0.3", "tp").stat;
  EXPECT_EQ(cone.n, 8u);
  EXPECT_NEAR(cone.mean, paper::kQuotes.cone_mean, 5e-4);
  EXPECT_NEAR(cone.std, paper::kQuotes.cone_std, 5e-4);
  EXPECT_NEAR(sp.mean, paper::kQuotes.sp_mean, 5e-4);
  EXPECT_NEAR(sp.std, paper::kQuotes.sp_std, 5e-4);
  EXPECT_NEAR(tp.mean, paper::kQuotes.tp_mean, 5e-4);
  EXPECT_NEAR(tp.std, paper::kQuotes.tp_std, 5e-4);
  EXPECT_EQ(level(b, "all", "all groups").stat.n, 56u);
}

TEST(Anova, OneWayByHandAndBoostsTail) {
  AnovaData d;
  d.factor_names = {"g"};
  d.levels = {{"a", "a", "a", "b", "b", "b", "c", "c", "c"}};
  d.response = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  for (auto sums : {SumsOfSquares::type1, SumsOfSquares::type2, SumsOfSquares::type3}) {
    const AnovaResult r = anova(d, {AnovaTerm{{0}}}, sums);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_NEAR(r.terms[0].sum_sq, 54.0, 1e-12);
    EXPECT_EQ(r.terms[0].df, 2.0);
    EXPECT_NEAR(r.residual_sum_sq, 6.0, 1e-12);
    EXPECT_EQ(r.residual_df, 6.0);
    EXPECT_NEAR(r.terms[0].f_value, 27.0, 1e-10);
    EXPECT_NEAR(r.terms[0].p_value, 1e-3, 1e-12);  // F(2, 6) tail: (1 + 2F/6)^-3 = 10^-3
    EXPECT_NEAR(r.terms[0].eta_p2, 0.9, 1e-12);
    EXPECT_NEAR(r.r_squared, 0.9, 1e-12);
  }
}

TEST(Anova, BadInputIsAnErrorNotNumbers) {
  AnovaData d;
  d.factor_names = {"g"};
  d.levels = {{}};
  EXPECT_FALSE(anova(d, {AnovaTerm{{0}}}, SumsOfSquares::type2).ok);
  d.levels = {{"a", "b"}};
  d.response = {1, 2};
  const AnovaResult saturated = anova(d, {AnovaTerm{{0}}}, SumsOfSquares::type2);
  EXPECT_FALSE(saturated.ok);
  EXPECT_NE(saturated.error.find("no residual degrees of freedom"), std::string::npos);
  EXPECT_FALSE(anova(d, {AnovaTerm{{3}}}, SumsOfSquares::type2).ok);
}

TEST(AnovaTable6, DegreesOfFreedomFromRankAsPrinted) {
  const AnovaResult r = anova(study_anova_data(paper_table5_responses()), paper_anova_terms(), kPaperSumsOfSquares);
  ASSERT_TRUE(r.ok) << r.error;
  const auto& t6 = paper::paper_table6();
  ASSERT_EQ(r.terms.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(r.terms[i].df, t6[i].df) << t6[i].factor;
  EXPECT_EQ(r.residual_df, t6[5].df);
  EXPECT_EQ(r.observations, 56u);
}

TEST(AnovaTable6, FTestsOfThePapersSumsOfSquaresGiveItsFPAndEta) {
  // Boost's F distribution and our F and partial eta², fed Table 6's own
  // Sum Sq and df, give its printed F, p and eta_p². The tolerance is the
  // printing: each Sum Sq is given to 1e-6 (0.004558 is only 4 digits), so F
  // and p are known to what +-5e-7 on both sums of squares moves them, plus
  // half the last printed digit.
  const auto& t6 = paper::paper_table6();
  const double h = 5e-7;
  for (std::size_t i = 0; i < 5; ++i) {
    const FTest t = f_test(t6[i].sum_sq, t6[i].df, t6[5].sum_sq, t6[5].df);
    const FTest hi = f_test(t6[i].sum_sq + h, t6[i].df, t6[5].sum_sq - h, t6[5].df);
    const FTest lo = f_test(t6[i].sum_sq - h, t6[i].df, t6[5].sum_sq + h, t6[5].df);
    EXPECT_NEAR(t.f_value, t6[i].f_value, (hi.f_value - lo.f_value) / 2 + 5e-7) << t6[i].factor;
    EXPECT_NEAR(t.p_value, t6[i].p_value, (lo.p_value - hi.p_value) / 2 + 5e-7) << t6[i].factor;
    EXPECT_NEAR(t.eta_p2, t6[i].eta_p2, (hi.eta_p2 - lo.eta_p2) / 2 + 5e-5) << t6[i].factor;
  }
  // Where the sums are printed to 6 significant digits the tolerance is tight:
  const FTest type = f_test(t6[2].sum_sq, t6[2].df, t6[5].sum_sq, t6[5].df);
  EXPECT_NEAR(type.f_value, 5.445086, 3e-5);
  EXPECT_NEAR(type.p_value, 0.003737, 5e-7);
}

TEST(AnovaTable6, TypeTwoSumsFromTable5AsFarAsTheRoundedKAllow) {
  // What the printed (two-decimal) k give. Intruder shape matches Table 6 to
  // the printed digits; the other rows are 0.3-6% off, which is what rounding
  // the k can do (next test). Pinned so a change in the ANOVA shows.
  const AnovaResult r = anova(study_anova_data(paper_table5_responses()), paper_anova_terms(), SumsOfSquares::type2);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.terms[0].sum_sq, paper::paper_table6()[0].sum_sq, 5e-7);  // 0.004558, as printed
  EXPECT_NEAR(r.terms[1].sum_sq, 0.001607, 5e-7);  // paper 0.001716
  EXPECT_NEAR(r.terms[2].sum_sq, 0.185950, 5e-7);  // paper 0.190434
  EXPECT_NEAR(r.terms[3].sum_sq, 0.127860, 5e-7);  // paper 0.125140
  EXPECT_NEAR(r.terms[4].sum_sq, 0.600050, 5e-7);  // paper 0.605229
  EXPECT_NEAR(r.residual_sum_sq, 0.382368, 5e-7);  // paper 0.384709
  EXPECT_NEAR(r.r_squared, 0.7072, 5e-5);          // paper 0.708
  EXPECT_NEAR(r.model_p, 0.000429, 5e-7);          // paper 0.000423
}

TEST(AnovaTable6, OnlyTypeTwoExplainsEveryRowByRoundingOfK) {
  const std::vector<double> paper = paper_outputs();
  auto inside = [&](const Envelope& e, std::size_t i) { return paper[i] >= e.lo[i] && paper[i] <= e.hi[i]; };
  const Envelope two = rounding_envelope(SumsOfSquares::type2, 2000);
  for (std::size_t i = 0; i < paper.size(); ++i)
    EXPECT_TRUE(inside(two, i)) << "output " << i << ": paper " << paper[i] << " outside [" << two.lo[i] << ", "
                                << two.hi[i] << "]";
  // Sequential sums put shape first, before the factors it is confounded
  // with; type III (sum coding) takes type after type:friction.
  EXPECT_FALSE(inside(rounding_envelope(SumsOfSquares::type1, 2000), 0));  // Intruder Shape
  EXPECT_FALSE(inside(rounding_envelope(SumsOfSquares::type3, 2000), 2));  // Granular Type
}

TEST(AnovaTable6, AllEstimablePairwiseLeavesOutShapeByFriction) {
  const AnovaData d = study_anova_data(paper_table5_responses());
  const auto terms = all_estimable_pairwise_terms(d);
  std::set<std::string> names;
  for (const auto& t : terms) names.insert(term_name(d, t));
  EXPECT_EQ(names.count("shape:friction"), 0u);  // shapes other than the cone exist at mu_og 0.3 only
  EXPECT_EQ(names.count("type:friction"), 1u);
  EXPECT_EQ(names.count("shape"), 1u);
  const AnovaResult r = anova(d, terms, SumsOfSquares::type2);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(r.residual_df, 0);
  for (const auto& t : r.terms) EXPECT_GT(t.df, 0) << t.name;
}
