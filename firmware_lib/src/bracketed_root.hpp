// A bracketed root of a continuous function on [lo, hi] whose values at the
// ends have opposite signs: the Illinois variant of regula falsi, with a
// bisection step whenever the bracket fails to halve. Always inside the
// bracket, at most max_iterations evaluations, no heap. firmware_lib keeps
// its own because its only dependency is libm (Boost.Math's toms748 needs
// exceptions or a throw handler, which the Cortex-M4F build has neither of).
#pragma once
#include <cmath>

namespace malt::detail {

template <typename T>
struct Root {
  T x;
  int iterations;
};

/// f(lo) and f(hi) must have opposite signs (or one be zero): the caller
/// checks. Stops when the bracket is narrower than tolerance.
template <typename T, typename F>
Root<T> bracketed_root(F&& f, T lo, T hi, T f_lo, T f_hi, T tolerance, int max_iterations) noexcept {
  if (f_lo == T(0)) return {lo, 0};
  if (f_hi == T(0)) return {hi, 0};
  int side = 0;  // which end was kept last time (Illinois halving)
  int it = 0;
  T previous = T(4) * (hi - lo);  // bracket width one step ago
  for (; it < max_iterations && hi - lo > tolerance; ++it) {
    const T current = hi - lo;
    T x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    // A step after one that did not halve the bracket, or one that lands
    // on an end through rounding, becomes a bisection.
    if (!(x > lo && x < hi) || current > T(0.5) * previous) x = T(0.5) * (lo + hi);
    previous = current;
    const T fx = f(x);
    if (fx == T(0)) return {x, it + 1};
    if ((fx < T(0)) == (f_lo < T(0))) {
      lo = x;
      f_lo = fx;
      if (side == -1) f_hi *= T(0.5);
      side = -1;
    } else {
      hi = x;
      f_hi = fx;
      if (side == 1) f_lo *= T(0.5);
      side = 1;
    }
  }
  return {std::fabs(f_lo) < std::fabs(f_hi) ? lo : hi, it};
}

}  // namespace malt::detail
