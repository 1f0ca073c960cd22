#include "validate/anova.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/distributions/fisher_f.hpp>
#include <cmath>
#include <limits>
#include <map>

namespace malt::validate {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Coding { treatment, sum };

/// Levels of one factor as indices 0..L-1 in order of first appearance.
struct CodedFactor {
  std::vector<int> index;  ///< per observation
  int levels{0};
};

CodedFactor code_factor(const std::vector<std::string>& labels) {
  CodedFactor f;
  std::map<std::string, int> seen;
  for (const std::string& l : labels) {
    const auto it = seen.emplace(l, static_cast<int>(seen.size())).first;
    f.index.push_back(it->second);
  }
  f.levels = static_cast<int>(seen.size());
  return f;
}

/// Dummy columns of one factor: level j > 0 against level 0 (treatment), or
/// level j < L-1 against the last (sum to zero).
Eigen::MatrixXd factor_columns(const CodedFactor& f, Coding coding) {
  const Eigen::Index n = static_cast<Eigen::Index>(f.index.size());
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, std::max(0, f.levels - 1));
  for (Eigen::Index i = 0; i < n; ++i) {
    const int l = f.index[static_cast<std::size_t>(i)];
    if (coding == Coding::treatment) {
      if (l > 0) x(i, l - 1) = 1;
    } else if (l < f.levels - 1) {
      x(i, l) = 1;
    } else {
      x.row(i).setConstant(-1);
    }
  }
  return x;
}

Eigen::MatrixXd term_columns(const std::vector<CodedFactor>& factors, const AnovaTerm& t, Coding coding) {
  Eigen::MatrixXd x = factor_columns(factors[t.factors[0]], coding);
  for (std::size_t k = 1; k < t.factors.size(); ++k) {  // interaction: every product of the factors' columns
    const Eigen::MatrixXd y = factor_columns(factors[t.factors[k]], coding);
    Eigen::MatrixXd p(x.rows(), x.cols() * y.cols());
    for (Eigen::Index a = 0; a < x.cols(); ++a)
      for (Eigen::Index b = 0; b < y.cols(); ++b) p.col(a * y.cols() + b) = x.col(a).cwiseProduct(y.col(b));
    x = p;
  }
  return x;
}

struct Fitted {
  double rss{0};
  Eigen::Index rank{0};
};

class Design {
 public:
  Design(const AnovaData& data, const std::vector<AnovaTerm>& terms, Coding coding) : y_(data.response.size()) {
    for (std::size_t i = 0; i < data.response.size(); ++i) y_(static_cast<Eigen::Index>(i)) = data.response[i];
    std::vector<CodedFactor> factors;
    for (const auto& l : data.levels) factors.push_back(code_factor(l));
    for (const AnovaTerm& t : terms) columns_.push_back(term_columns(factors, t, coding));
  }
  /// Least squares on the intercept and the terms flagged in `use`.
  Fitted fit(const std::vector<bool>& use) const {
    Eigen::Index cols = 1;
    for (std::size_t t = 0; t < columns_.size(); ++t)
      if (use[t]) cols += columns_[t].cols();
    Eigen::MatrixXd x(y_.size(), cols);
    x.col(0).setOnes();
    Eigen::Index c = 1;
    for (std::size_t t = 0; t < columns_.size(); ++t) {
      if (!use[t]) continue;
      x.middleCols(c, columns_[t].cols()) = columns_[t];
      c += columns_[t].cols();
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
    qr.setThreshold(1e-10);  // dummy columns are 0/±1: a dependent one is exactly dependent
    Fitted f;
    f.rank = qr.rank();
    f.rss = (y_ - x * qr.solve(y_)).squaredNorm();
    return f;
  }
  std::size_t terms() const { return columns_.size(); }

 private:
  Eigen::VectorXd y_;
  std::vector<Eigen::MatrixXd> columns_;
};

/// U contains T: T's factors are a proper subset of U's (an interaction contains its main effects).
bool contains(const AnovaTerm& u, const AnovaTerm& t) {
  if (u.factors.size() <= t.factors.size()) return false;
  for (std::size_t f : t.factors)
    if (std::find(u.factors.begin(), u.factors.end(), f) == u.factors.end()) return false;
  return true;
}

std::string check(const AnovaData& data, const std::vector<AnovaTerm>& terms) {
  if (data.response.empty()) return "no observations";
  if (data.levels.size() != data.factor_names.size()) return "factor names and levels differ in number";
  for (const auto& l : data.levels)
    if (l.size() != data.response.size()) return "a factor's levels and the responses differ in number";
  for (double y : data.response)
    if (!std::isfinite(y)) return "a response is not finite";
  for (const AnovaTerm& t : terms) {
    if (t.factors.empty() || t.factors.size() > 2) return "a term needs one or two factors";
    for (std::size_t f : t.factors)
      if (f >= data.levels.size()) return "a term names factor " + std::to_string(f) + ", which does not exist";
  }
  return "";
}

}  // namespace

FTest f_test(double sum_sq, double df, double residual_sum_sq, double residual_df) {
  FTest t{kNaN, kNaN, kNaN};
  if (!(df > 0) || !(residual_df > 0) || !(residual_sum_sq > 0) || !(sum_sq >= 0)) return t;
  t.f_value = (sum_sq / df) / (residual_sum_sq / residual_df);
  t.p_value = boost::math::cdf(boost::math::complement(boost::math::fisher_f(df, residual_df), t.f_value));
  t.eta_p2 = sum_sq / (sum_sq + residual_sum_sq);
  return t;
}

const char* sums_of_squares_name(SumsOfSquares t) {
  switch (t) {
    case SumsOfSquares::type1: return "type I (sequential)";
    case SumsOfSquares::type2: return "type II";
    case SumsOfSquares::type3: return "type III";
  }
  return "?";
}

std::string term_name(const AnovaData& data, const AnovaTerm& term) {
  std::string s;
  for (std::size_t f : term.factors) s += (s.empty() ? "" : ":") + data.factor_names.at(f);
  return s;
}

AnovaResult anova(const AnovaData& data, const std::vector<AnovaTerm>& terms, SumsOfSquares sums) {
  AnovaResult r;
  r.sums = sums;
  r.error = check(data, terms);
  if (!r.error.empty()) return r;
  r.observations = data.response.size();
  const Design design(data, terms, sums == SumsOfSquares::type3 ? Coding::sum : Coding::treatment);
  const std::size_t nt = terms.size();
  const Fitted full = design.fit(std::vector<bool>(nt, true));
  const Fitted mean_only = design.fit(std::vector<bool>(nt, false));
  r.residual_sum_sq = full.rss;
  r.residual_df = static_cast<double>(static_cast<Eigen::Index>(r.observations) - full.rank);
  r.total_sum_sq = mean_only.rss;
  if (!(r.residual_df > 0)) {
    r.error = "no residual degrees of freedom (" + std::to_string(r.observations) + " observations, model rank " +
              std::to_string(full.rank) + ")";
    return r;
  }
  for (std::size_t t = 0; t < nt; ++t) {
    std::vector<bool> base(nt, false);
    for (std::size_t u = 0; u < nt; ++u) {
      if (u == t) continue;
      switch (sums) {
        case SumsOfSquares::type1: base[u] = u < t; break;
        case SumsOfSquares::type2: base[u] = !contains(terms[u], terms[t]); break;
        case SumsOfSquares::type3: base[u] = true; break;
      }
    }
    const Fitted without = design.fit(base);
    base[t] = true;
    const Fitted with = design.fit(base);
    AnovaTermResult tr;
    tr.name = term_name(data, terms[t]);
    tr.df = static_cast<double>(with.rank - without.rank);
    tr.sum_sq = tr.df > 0 ? std::max(0.0, without.rss - with.rss) : 0.0;
    const FTest ft = f_test(tr.sum_sq, tr.df, r.residual_sum_sq, r.residual_df);
    tr.f_value = ft.f_value;
    tr.p_value = ft.p_value;
    tr.eta_p2 = ft.eta_p2;
    r.terms.push_back(tr);
  }
  r.r_squared = r.total_sum_sq > 0 ? 1.0 - r.residual_sum_sq / r.total_sum_sq : kNaN;
  const FTest whole = f_test(std::max(0.0, r.total_sum_sq - r.residual_sum_sq),
                             static_cast<double>(full.rank - mean_only.rank), r.residual_sum_sq, r.residual_df);
  r.model_f = whole.f_value;
  r.model_p = whole.p_value;
  r.ok = true;
  return r;
}

std::vector<AnovaTerm> all_estimable_pairwise_terms(const AnovaData& data) {
  std::vector<AnovaTerm> terms;
  for (std::size_t f = 0; f < data.levels.size(); ++f) terms.push_back(AnovaTerm{{f}});
  if (!check(data, terms).empty()) return terms;
  const std::size_t n = data.response.size();
  for (std::size_t a = 0; a < data.levels.size(); ++a)
    for (std::size_t b = a + 1; b < data.levels.size(); ++b) {
      std::vector<AnovaTerm> trial = terms;
      trial.push_back(AnovaTerm{{a, b}});
      const Design d(data, trial, Coding::treatment);
      std::vector<bool> use(trial.size(), true);
      const Fitted with = d.fit(use);
      use.back() = false;
      const Fitted without = d.fit(use);
      if (with.rank > without.rank && static_cast<std::size_t>(with.rank) < n) terms = trial;
    }
  return terms;
}

}  // namespace malt::validate
