// The dimensionless coefficients of extended MALT: bearing factors K_φ and
// K_c (Eq. 7-8 general failure, Eq. 14 punching), the tip correction f(Θ)
// (Eq. 9) and the interface-friction factor (Eq. 15). All functions expect
// validated input (model.hpp validates) and never allocate or throw.
#pragma once
#include "malt/params.hpp"

namespace malt {

template <typename T>
struct BearingFactors {
  T K_phi{};  ///< friction bearing factor K_φ [-]
  T K_c{};    ///< cohesion bearing factor K_c [-]
};

/// Eq. 14, punching failure (A = 1, Z = 0). K_c = (K_φ - 1) cot φ is written
/// without cancellation, so φ → 0 gives its limit 2 + π exactly.
template <typename T>
BearingFactors<T> punching_factors(T phi) noexcept;

/// Eq. 7-8, general failure, at the given accuracy.
template <typename T>
BearingFactors<T> general_failure_factors(T phi, Accuracy accuracy) noexcept;

/// Eq. 7-8 with explicit Gauss-Legendre orders for the η (outer) and λ
/// (inner) integrals; orders must be ones gauss_legendre stores
/// (4, 6, 8, 12, 16, 20, 24, 32, 48, 64). Used by the accuracy benchmark.
template <typename T>
BearingFactors<T> general_failure_factors_gauss(T phi, int outer_order, int inner_order) noexcept;

/// The slip-line integral J'(φ) = (∫₀¹ η A dη - 1/2) / sin φ that carries all
/// of Eq. 8's quadrature; smooth in φ and finite at φ = 0.
template <typename T>
T slip_line_integral_gauss(T phi, int outer_order, int inner_order) noexcept;
template <typename T>
T slip_line_integral_chebyshev(T phi) noexcept;

/// β = π/4 - φ/2, tip angle of the stagnant zone [rad].
template <typename T>
T stagnant_zone_angle(T phi) noexcept;

/// Eq. 9: f(Θ) = tan Θ / tan β if Θ > β, else 1.
template <typename T>
T tip_correction(T theta, T phi) noexcept;

/// Eq. 15: the factor n + (1 - n²)/2 with n = μ_og / tan φ clamped to [0, 1].
/// μ_og = 0 gives n = 0 for every φ (factor 1/2); otherwise μ_og ≥ tan φ
/// gives n = 1. *n_out receives the clamped n; *clamped whether it was cut.
template <typename T>
T interface_friction_factor(T mu_og, T phi, T* n_out = nullptr, bool* clamped = nullptr) noexcept;

}  // namespace malt
