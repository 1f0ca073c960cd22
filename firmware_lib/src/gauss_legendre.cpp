#include "gauss_legendre.hpp"

namespace malt::detail {
namespace {
#include "gauss_legendre_rules.inc"
constexpr int kRuleCount = static_cast<int>(sizeof(kGaussRuleIndex) / sizeof(kGaussRuleIndex[0]));
}  // namespace

GaussRule gauss_rule(int order) noexcept {
  for (const GaussRuleIndex& r : kGaussRuleIndex) {
    if (r.order == order) return GaussRule{&kGaussNodes[r.offset], r.order};
  }
  return GaussRule{};
}

int gauss_rule_count() noexcept { return kRuleCount; }

int gauss_rule_order(int index) noexcept {
  return (index >= 0 && index < kRuleCount) ? kGaussRuleIndex[index].order : 0;
}

}  // namespace malt::detail
