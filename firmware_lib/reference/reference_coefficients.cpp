#include "reference_coefficients.hpp"

#include <cmath>

namespace malt::reference {
namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

// Gauss-Kronrod (7, 15) nodes and weights on [-1, 1] (non-negative half).
constexpr long double kXk[8] = {
    0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
    0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
    0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
    0.207784955007898467600689403773245L, 0.0L};
constexpr long double kWk[8] = {
    0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
    0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
    0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
    0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
// Gauss 7-point weights at kXk[1], kXk[3], kXk[5] and the centre.
constexpr long double kWg[4] = {
    0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
    0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};

struct Segment {
  long double kronrod;
  long double error;
};

Segment gk15(long double (*f)(long double, const void*), const void* ctx, long double a,
             long double b, int* evaluations) {
  const long double half = (b - a) / 2, mid = (a + b) / 2;
  const long double fc = f(mid, ctx);
  long double k = kWk[7] * fc, g = kWg[3] * fc;
  for (int i = 0; i < 7; ++i) {
    const long double dx = half * kXk[i];
    const long double pair = f(mid - dx, ctx) + f(mid + dx, ctx);
    k += kWk[i] * pair;
    if (i % 2 == 1) g += kWg[i / 2] * pair;
  }
  if (evaluations != nullptr) *evaluations += 15;
  return Segment{k * half, std::fabs((k - g) * half)};
}

long double adapt(long double (*f)(long double, const void*), const void* ctx, long double a,
                  long double b, long double abs_tol, int depth, int* evaluations) {
  const Segment s = gk15(f, ctx, a, b, evaluations);
  if (s.error <= abs_tol || depth >= 40) return s.kronrod;
  const long double m = (a + b) / 2;
  return adapt(f, ctx, a, m, abs_tol / 1.414L, depth + 1, evaluations) +
         adapt(f, ctx, m, b, abs_tol / 1.414L, depth + 1, evaluations);
}

struct PhiContext {
  long double phi, beta, tol;
  int* evaluations;
  long double eta;  // set per Z evaluation
};

long double z_integrand(long double lam, const void* p) {
  const auto& c = *static_cast<const PhiContext*>(p);
  const long double t = std::tan(c.phi);
  const long double e = std::exp(lam * t);
  return (c.eta - 1) * e * std::cos(lam + c.beta) /
         (std::cos(c.phi) * (std::sin(c.beta) + (1 - c.eta) * e * std::sin(lam - c.beta)));
}

// Integrates over consecutive pieces [cuts[i], cuts[i+1]]: one G-K pass
// sizes the whole integral (sum of |pieces|), then every piece is refined to
// the same absolute tolerance tol * size, so roundoff in a tiny piece cannot
// demand more digits than the whole needs.
long double graded(long double (*f)(long double, const void*), const void* ctx,
                   const long double* cuts, int count, long double tol, int* evaluations) {
  long double size = 0;
  for (int i = 0; i + 1 < count; ++i)
    size += std::fabs(gk15(f, ctx, cuts[i], cuts[i + 1], evaluations).kronrod);
  const long double abs_tol = tol * (size > 0 ? size : 1e-300L);
  long double total = 0;
  for (int i = 0; i + 1 < count; ++i)
    total += adaptive_gauss_kronrod(f, ctx, cuts[i], cuts[i + 1], abs_tol, evaluations);
  return total;
}

long double z_of(PhiContext ctx) {
  // Split at λ = β (the sign change of sin(λ - β)) and grade towards λ = 0,
  // where the integrand peaks with width ~η, by splitting at η·10^k.
  long double cuts[64];
  int n = 0;
  cuts[n++] = 0;
  for (long double cut = ctx.eta; cut < ctx.beta && n < 60; cut *= 10) cuts[n++] = cut;
  cuts[n++] = ctx.beta;
  cuts[n++] = kPi / 2;
  return graded(z_integrand, &ctx, cuts, n, ctx.tol, ctx.evaluations);
}

// η A(η, φ) with η = v², times dη/dv = 2v.
long double outer_integrand(long double v, const void* p) {
  PhiContext ctx = *static_cast<const PhiContext*>(p);
  const long double eta = v * v;
  if (eta <= 0) return 0;
  ctx.eta = eta;
  const long double s = std::sin(ctx.phi), tb = std::tan(ctx.beta);
  const long double ex = std::exp(kPi / 2 * std::tan(ctx.phi));
  const long double r1 = 1 + 2 * (1 - eta) / tb * ex;
  const long double r2 = 1 + (1 - eta) / tb * ex;
  const long double r3 = eta;
  const long double a = std::pow(std::pow(r1, 1 + tb * tb) / (std::pow(r2, tb * tb) * r3), s) *
                        std::exp(s * tb * z_of(ctx));
  return eta * a * 2 * v;
}

}  // namespace

long double adaptive_gauss_kronrod(long double (*f)(long double, const void*), const void* ctx,
                                   long double a, long double b, long double abs_tol,
                                   int* evaluations) {
  if (!(b > a)) return 0;
  return adapt(f, ctx, a, b, abs_tol, 0, evaluations);
}

long double z_integral(long double eta, long double phi, long double tol) {
  int evals = 0;
  PhiContext ctx{phi, kPi / 4 - phi / 2, tol, &evals, eta};
  return z_of(ctx);
}

Factors general_failure(long double phi, long double tol) {
  int evals = 0;
  PhiContext ctx{phi, kPi / 4 - phi / 2, tol, &evals, 0};
  // Grade the outer integral towards η = 0 (v = 0) as well.
  const long double cuts[] = {0, 1e-4L, 1e-3L, 1e-2L, 1e-1L, 1};
  const long double integral = graded(outer_integrand, &ctx, cuts, 6, tol, &evals);
  const long double s = std::sin(phi);
  const long double K_phi = 2 * (1 + s) / (1 - s) * std::exp(kPi * std::tan(phi)) * integral;
  const long double K_c = (K_phi - 1) / std::tan(phi);
  return Factors{K_phi, K_c, integral, evals};
}

}  // namespace malt::reference
