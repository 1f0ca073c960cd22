// Fixed Gauss-Legendre rules (tables in gauss_legendre_rules.inc) and a
// templated integrator over [a, b]. No allocation; the integrand is any
// callable T(T).
#pragma once

namespace malt::detail {

struct GaussNode {
  double x;  ///< node on [-1, 1], x >= 0
  double w;  ///< weight
};
struct GaussRuleIndex {
  int order;
  int offset;  ///< first node of this rule in kGaussNodes
};
struct GaussRule {
  const GaussNode* nodes{nullptr};
  int order{0};
};

/// The stored rule of exactly this order, or a rule with order 0 if none.
GaussRule gauss_rule(int order) noexcept;

/// Orders stored in the table (ascending), for benchmarks and tests.
int gauss_rule_count() noexcept;
int gauss_rule_order(int index) noexcept;

template <typename T, typename F>
T integrate(const GaussRule& rule, T a, T b, F&& f) noexcept {
  const T half = (b - a) / T(2);
  const T mid = (a + b) / T(2);
  T sum = T(0);
  const int pairs = rule.order / 2;
  for (int i = 0; i < pairs; ++i) {
    const T dx = half * static_cast<T>(rule.nodes[i].x);
    sum += static_cast<T>(rule.nodes[i].w) * (f(mid - dx) + f(mid + dx));
  }
  if (rule.order % 2 == 1) sum += static_cast<T>(rule.nodes[pairs].w) * f(mid);
  return sum * half;
}

}  // namespace malt::detail
