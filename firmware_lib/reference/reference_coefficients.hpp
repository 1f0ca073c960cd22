// Independent high-precision reference for Eq. 7-8 (host only, not firmware).
//
// It evaluates Eq. 7-8 literally (A, r1, r2, r3 and Z as printed, K_c as
// (K_φ - 1) cot φ) in long double with adaptive Gauss-Kronrod (7, 15)
// quadrature, so it shares neither the substitutions, the rules nor the
// algebra of the firmware's fixed-order path. Tests and benchmarks measure the
// firmware's accuracy settings against it.
#pragma once

namespace malt::reference {

struct Factors {
  long double K_phi;
  long double K_c;
  long double integral;  ///< ∫₀¹ η A(η, φ) dη
  int evaluations;       ///< integrand evaluations used (A and Z)
};

/// Eq. 7-8 general failure at φ [rad], relative tolerance `tol` per integral.
Factors general_failure(long double phi, long double tol = 1e-10L);

/// Eq. 8's Z(η, φ) alone, for tests.
long double z_integral(long double eta, long double phi, long double tol = 1e-10L);

/// Adaptive G7-K15 on [a, b] to an absolute error estimate abs_tol.
long double adaptive_gauss_kronrod(long double (*f)(long double, const void*), const void* ctx,
                                   long double a, long double b, long double abs_tol,
                                   int* evaluations);

}  // namespace malt::reference
