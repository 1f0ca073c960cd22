// Eq. 7-9, 14, 15 of Iikawa & Katsuragi (2025).
//
// Rearrangement used throughout (algebraically identical to Eq. 7): with
// P = (1 + sin φ)/(1 - sin φ) e^{π tan φ} (the punching K_φ of Eq. 14) and
// J' = (∫₀¹ η A dη - 1/2) / sin φ,
//   K_φ = P (1 + 2 sin φ J'),
//   K_c = (K_φ - 1) / tan φ = [(P - 1)/tan φ] (1 + 2 sin φ J') + 2 cos φ J',
// and (P - 1)/tan φ = [(1 + sin φ) π E(π tan φ) + 2 cos φ] / (1 - sin φ) with
// E(x) = expm1(x)/x. No term is 0/0 at φ = 0, so K_c reaches its limit
// without the cancellation of the literal (K_φ - 1) cot φ.
#include "malt/coefficients.hpp"

#include <cmath>
#include <limits>

#include "gauss_legendre.hpp"
#include "malt/limits.hpp"
#include "math_util.hpp"

namespace malt {
namespace {

using detail::expm1_over_x;
using detail::pi_v;

/// Trigonometric constants of one φ, shared by the integrands.
template <typename T>
struct SlipLineConstants {
  T s, c, t;       // sin, cos, tan of φ
  T beta, sb, cb;  // β and its sine, cosine
  T b, b2;         // tan β and its square
  T e_half;        // e^{(π/2) tan φ}
  T slope;         // d/dλ of [sin β + e^{λt} sin(λ - β)] at λ = 0 = cos(β + φ)/cos φ

  explicit SlipLineConstants(T phi) noexcept
      : s(std::sin(phi)), c(std::cos(phi)), t(std::tan(phi)), beta(stagnant_zone_angle(phi)),
        sb(std::sin(beta)), cb(std::cos(beta)), b(sb / cb), b2(b * b),
        e_half(std::exp(pi_v<T> / T(2) * t)), slope(std::cos(beta + phi) / c) {}
};

/// Z(η, φ) of Eq. 8. The denominator vanishes at λ = 0 as η → 0 (it equals
/// η sin β there), so λ = ε (e^w - 1) with ε the width of that near-pole maps
/// the peak onto a smooth integrand in w. The denominator is written as
/// η sin β + (1 - η) g(λ) with g(λ) = sin β + e^{λt} sin(λ - β) expanded so
/// that g(λ) → slope·λ without cancellation.
template <typename T>
T z_integral(const SlipLineConstants<T>& k, T eta, const detail::GaussRule& rule) noexcept {
  const T one_minus = T(1) - eta;
  const T tiny = T(1e-30);
  const T eps = eta * k.sb / std::fmax(one_minus * k.slope, tiny);
  const T w_max = std::log1p(pi_v<T> / T(2) / eps);
  auto integrand = [&](T w) noexcept {
    const T lam = eps * std::expm1(w);
    const T jac = eps + lam;  // dλ/dw
    const T grow = std::exp(lam * k.t);
    const T sin_half = std::sin(lam / T(2));
    const T g = grow * std::sin(lam) * k.cb - k.sb * std::expm1(lam * k.t) * std::cos(lam) +
                T(2) * k.sb * sin_half * sin_half;
    const T den = k.c * (eta * k.sb + one_minus * g);
    const T num = -one_minus * grow * std::cos(lam + k.beta);
    return num * jac / den;
  };
  return detail::integrate(rule, T(0), w_max, integrand);
}

/// J'(φ) over η in [0, 1]. Two features set the convergence of a fixed rule:
/// ln r1 = ln(1 + a(1 - η)) with a = 2 e^{(π/2)t}/tan β has a branch point
/// at η = 1 + 1/a, just past the end of the range for large φ, and ηA ~ η^α
/// times logarithms at η = 0. So 1 - η = expm1(w L)/a with L = ln(1 + a)
/// makes ln r1 = w L linear, and w = 1 - (1 - v)³ grades the η = 0 end.
template <typename T>
T slip_line_integral(T phi, const detail::GaussRule& outer, const detail::GaussRule& inner) noexcept {
  const SlipLineConstants<T> k(phi);
  const T a = T(2) * k.e_half / k.b;
  const T L = std::log1p(a);
  auto integrand = [&](T v) noexcept {
    const T q = T(1) - v;
    const T w = T(1) - q * q * q;
    const T xi = std::expm1(w * L) / a;  // 1 - η
    // η = (e^L - e^{wL})/a, written through 1 - w = q³ so that η keeps its
    // relative precision as η → 0 (1 - xi would cancel there).
    const T eta = -std::expm1(-q * q * q * L) * (T(1) + a) / a;
    const T deta_dv = L * (xi + T(1) / a) * T(3) * q * q;  // |dη/dw| |dw/dv|
    const T ln_r1 = w * L;                              // ln(r_1 / R_p)
    const T ln_r2 = std::log1p(a * xi / T(2));          // ln(r_2 / R_p)
    // ln of A^{1/sin φ}: ln[r1^{1+b²} / (r2^{b²} r3)] + b Z
    const T y = (T(1) + k.b2) * ln_r1 - k.b2 * ln_r2 - std::log(eta) + k.b * z_integral(k, eta, inner);
    // η (A - 1)/sin φ = η y E(s y)
    return eta * y * expm1_over_x(k.s * y) * deta_dv;
  };
  return detail::integrate(outer, T(0), T(1), integrand);
}

template <typename T>
BearingFactors<T> factors_from_integral(T phi, T j_prime) noexcept {
  const BearingFactors<T> punch = punching_factors(phi);
  const T s = std::sin(phi);
  const T c = std::cos(phi);
  const T scale = T(1) + T(2) * s * j_prime;  // 2 ∫₀¹ η A dη
  return BearingFactors<T>{punch.K_phi * scale, punch.K_c * scale + T(2) * c * j_prime};
}

#include "slip_line_chebyshev.inc"
// Accuracy::fast (the default) is a fit over [0, φ_max]: it must cover every
// φ configure() accepts, so that no accepted input is extrapolated.
static_assert(kChebyshevPhiMax == limits::friction_angle_max, "refit the Chebyshev series to the accepted φ range");

}  // namespace

template <typename T>
T stagnant_zone_angle(T phi) noexcept {
  return pi_v<T> / T(4) - phi / T(2);
}

template <typename T>
BearingFactors<T> punching_factors(T phi) noexcept {
  const T s = std::sin(phi);
  const T c = std::cos(phi);
  const T pt = pi_v<T> * std::tan(phi);
  const T K_phi = (T(1) + s) / (T(1) - s) * std::exp(pt);
  // (K_φ - 1)/tan φ = [(1 + s) π E(π t) + 2 cos φ] / (1 - s)
  const T K_c = ((T(1) + s) * pi_v<T> * expm1_over_x(pt) + T(2) * c) / (T(1) - s);
  return BearingFactors<T>{K_phi, K_c};
}

template <typename T>
T slip_line_integral_gauss(T phi, int outer_order, int inner_order) noexcept {
  const detail::GaussRule outer = detail::gauss_rule(outer_order);
  const detail::GaussRule inner = detail::gauss_rule(inner_order);
  if (outer.order == 0 || inner.order == 0) return std::numeric_limits<T>::quiet_NaN();
  return slip_line_integral(phi, outer, inner);
}

template <typename T>
T slip_line_integral_chebyshev(T phi) noexcept {
  // Clenshaw recurrence on x = 2 φ / φ_max - 1 in [-1, 1].
  const T x = T(2) * phi / static_cast<T>(kChebyshevPhiMax) - T(1);
  T b1 = T(0), b2 = T(0);
  for (int i = kChebyshevDegree; i >= 1; --i) {
    const T b0 = T(2) * x * b1 - b2 + static_cast<T>(kChebyshevCoefficients[i]);
    b2 = b1;
    b1 = b0;
  }
  return x * b1 - b2 + static_cast<T>(kChebyshevCoefficients[0]);
}

template <typename T>
BearingFactors<T> general_failure_factors_gauss(T phi, int outer_order, int inner_order) noexcept {
  return factors_from_integral(phi, slip_line_integral_gauss(phi, outer_order, inner_order));
}

template <typename T>
BearingFactors<T> general_failure_factors(T phi, Accuracy accuracy) noexcept {
  switch (accuracy) {
    case Accuracy::fast:
      return factors_from_integral(phi, slip_line_integral_chebyshev(phi));
    case Accuracy::low:
      return general_failure_factors_gauss(phi, 8, 8);
    case Accuracy::high:
      return general_failure_factors_gauss(phi, 20, 20);
    case Accuracy::standard:
    default:
      return general_failure_factors_gauss(phi, 12, 12);
  }
}

template <typename T>
T tip_correction(T theta, T phi) noexcept {
  const T beta = stagnant_zone_angle(phi);
  return theta > beta ? std::tan(theta) / std::tan(beta) : T(1);
}

template <typename T>
T interface_friction_factor(T mu_og, T phi, T* n_out, bool* clamped) noexcept {
  const T t = std::tan(phi);
  T n = T(0);
  bool cut = false;
  if (mu_og > T(0)) {
    if (mu_og >= t) {
      n = T(1);
      cut = mu_og > t;
    } else {
      n = mu_og / t;
    }
  }
  if (n_out != nullptr) *n_out = n;
  if (clamped != nullptr) *clamped = cut;
  return n + (T(1) - n * n) / T(2);
}

#define MALT_INSTANTIATE(T)                                                              \
  template BearingFactors<T> punching_factors<T>(T) noexcept;                            \
  template BearingFactors<T> general_failure_factors<T>(T, Accuracy) noexcept;           \
  template BearingFactors<T> general_failure_factors_gauss<T>(T, int, int) noexcept;     \
  template T slip_line_integral_gauss<T>(T, int, int) noexcept;                          \
  template T slip_line_integral_chebyshev<T>(T) noexcept;                                \
  template T stagnant_zone_angle<T>(T) noexcept;                                         \
  template T tip_correction<T>(T, T) noexcept;                                           \
  template T interface_friction_factor<T>(T, T, T*, bool*) noexcept;
MALT_INSTANTIATE(float)
MALT_INSTANTIATE(double)
#undef MALT_INSTANTIATE

}  // namespace malt
