// Small numerically careful helpers shared by the coefficient code.
#pragma once
#include <cmath>

namespace malt::detail {

template <typename T>
constexpr T pi_v = T(3.14159265358979323846264338327950288L);

/// expm1(x) / x, continuous through x = 0 (value 1), no cancellation.
template <typename T>
T expm1_over_x(T x) noexcept {
  if (std::fabs(x) < T(1e-5)) return T(1) + x * (T(0.5) + x * T(1.0 / 6.0));
  return std::expm1(x) / x;
}

}  // namespace malt::detail
