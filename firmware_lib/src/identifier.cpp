// Identifier<T>: the online inversion of Eq. 4 (method in malt/identifier.hpp
// and docs/identifier.md).
#include "malt/identifier.hpp"

#include <cmath>
#include <limits>

#include "bracketed_root.hpp"
#include "malt/coefficients.hpp"
#include "malt/model.hpp"

namespace malt {
namespace {

template <typename T>
constexpr T phi_max = static_cast<T>(limits::friction_angle_max);

/// Solve tolerance in φ, and the step of the finite differences of the
/// delta method: both well above the type's rounding of the coefficients.
template <typename T>
constexpr T phi_tolerance() noexcept {
  return sizeof(T) >= sizeof(double) ? T(1e-9) : T(2e-6);
}
template <typename T>
constexpr T phi_step() noexcept {
  return sizeof(T) >= sizeof(double) ? T(1e-5) : T(2e-3);
}

template <typename T>
bool finite_positive(T v) noexcept {
  return std::isfinite(v) && v > T(0);
}

/// Index of (i, j), i <= j, in the upper triangle of an n x n symmetric
/// matrix stored row by row.
constexpr int pair_index(int i, int j, int n) noexcept { return i * n - i * (i - 1) / 2 + (j - i); }

/// Inverse of a symmetric 3 x 3 matrix (upper triangle a00 a01 a02 a11 a12
/// a22 in, the same out) by cofactors; false if singular to rounding.
template <typename T>
bool invert_symmetric3(const T a[6], T inv[6]) noexcept {
  const T c00 = a[3] * a[5] - a[4] * a[4];
  const T c01 = a[2] * a[4] - a[1] * a[5];
  const T c02 = a[1] * a[4] - a[2] * a[3];
  const T c11 = a[0] * a[5] - a[2] * a[2];
  const T c12 = a[1] * a[2] - a[0] * a[4];
  const T c22 = a[0] * a[3] - a[1] * a[1];
  const T det = a[0] * c00 + a[1] * c01 + a[2] * c02;
  const T scale = a[0] * a[3] * a[5];
  if (!(a[0] > T(0)) || !(a[3] > T(0)) || !(a[5] > T(0)) ||
      !(det > scale * T(64) * std::numeric_limits<T>::epsilon()))
    return false;
  inv[0] = c00 / det;
  inv[1] = c01 / det;
  inv[2] = c02 / det;
  inv[3] = c11 / det;
  inv[4] = c12 / det;
  inv[5] = c22 / det;
  return true;
}

}  // namespace

/// The 2-parameter fit at one f: regressors u = f V_tip + V_body and S.
template <typename T>
struct Identifier<T>::Fit {
  T c{}, b{};            // scaled gains [N]
  T rss{};               // residual sum of squares [N²]
  T n11{}, n12{}, n22{};  // information matrix
  T det{};
  bool ok{false};
};

/// The 3-parameter fit at one grid point z_k and one f: F ≈ c u + b S +
/// δ (∂F/∂z0) at z0 = z_k + δ ℓ, linearised at z_k (Gauss-Newton). u = f
/// V_tip + V_body and S as in Fit; ∂F/∂z0 = -(c (f tip_rate + body_rate) +
/// b area_slope), its c and b from the previous pass (two passes).
template <typename T>
struct Identifier<T>::OffsetFit {
  T c{}, b{};   // scaled gains [N]
  T dz{};       // z0 - z_k in units of ℓ [-]
  T rss{};      // residual sum of squares [N²]
  T cov[6]{};   // (N³)⁻¹ of (c, b, δ), upper triangle: the covariance over σ²
  bool ok{false};
};

const char* identifier_setting_name(IdentifierSetting s) noexcept {
  switch (s) {
    case IdentifierSetting::none: return "none";
    case IdentifierSetting::forgetting_factor: return "identifier.forgetting_factor";
    case IdentifierSetting::offset_half_range: return "identifier.offset_half_range";
    case IdentifierSetting::offset_count: return "identifier.offset_count";
    case IdentifierSetting::min_depth_range: return "identifier.min_depth_range";
    case IdentifierSetting::min_samples: return "identifier.min_samples";
    case IdentifierSetting::condition_limit: return "identifier.condition_limit";
    case IdentifierSetting::gate_sigmas: return "identifier.gate_sigmas";
    case IdentifierSetting::force_floor: return "identifier.force_floor";
    case IdentifierSetting::force_max: return "identifier.force_max";
    case IdentifierSetting::mode_boundary: return "identifier.mode_boundary";
    case IdentifierSetting::mode: return "identifier.mode";
  }
  return "unknown setting";
}

template <typename T>
IdentifierConfigResult Identifier<T>::configure(const SoilT<T>& soil, const IntruderT<T>& intruder,
                                                const Options& options, const IdentifierConfigT<T>& config,
                                                Identifier& out) noexcept {
  const ConfigResult model = Model<T>::validate(soil, intruder, options);
  if (!model.ok()) return IdentifierConfigResult{model.status, model.field, IdentifierSetting::none};
  auto bad = [](Status s, IdentifierSetting which) { return IdentifierConfigResult{s, Field::none, which}; };
  auto check = [&](T v, T lo, T hi, bool lo_open, IdentifierSetting which, IdentifierConfigResult& r) {
    if (!r.ok()) return;
    if (!std::isfinite(v)) r = bad(Status::not_finite, which);
    else if (!(lo_open ? v > lo : v >= lo) || !(v <= hi)) r = bad(Status::out_of_range, which);
  };
  IdentifierConfigResult r;
  const auto& c = config;
  check(c.forgetting_factor, T(0.5), T(1), true, IdentifierSetting::forgetting_factor, r);
  check(c.offset_half_range, T(0), T(1), false, IdentifierSetting::offset_half_range, r);
  if (r.ok() && (c.offset_count < 1 || c.offset_count > kMaxOffsetCandidates || c.offset_count % 2 == 0))
    r = bad(Status::out_of_range, IdentifierSetting::offset_count);
  if (r.ok() && c.offset_half_range > T(0) && c.offset_count < 3)
    r = bad(Status::inconsistent, IdentifierSetting::offset_count);
  check(c.min_depth_range, T(0), T(limits::depth_max), false, IdentifierSetting::min_depth_range, r);
  if (r.ok() && c.min_samples < 3) r = bad(Status::out_of_range, IdentifierSetting::min_samples);
  check(c.condition_limit, T(1), T(1e12), true, IdentifierSetting::condition_limit, r);
  check(c.gate_sigmas, T(0), T(1e3), false, IdentifierSetting::gate_sigmas, r);
  check(c.force_floor, T(0), T(1e9), true, IdentifierSetting::force_floor, r);
  check(c.force_max, T(0), T(1e12), true, IdentifierSetting::force_max, r);
  check(c.mode_boundary, T(0), phi_max<T>, false, IdentifierSetting::mode_boundary, r);
  if (r.ok() && static_cast<unsigned>(c.mode) > static_cast<unsigned>(ModeChoice::punching))
    r = bad(Status::out_of_range, IdentifierSetting::mode);
  if (!r.ok()) return r;

  Identifier id;
  id.config_ = config;
  if (id.config_.offset_half_range == T(0)) id.config_.offset_count = 1;
  id.geometry_.configure(intruder);
  id.scale_ = intruder.base_half_width;
  const T teeth = static_cast<T>(intruder.tooth_count);
  const T l3 = id.scale_ * id.scale_ * id.scale_;
  id.gains_.theta = intruder.tip_half_angle;
  id.gains_.mu_og = intruder.interface_friction;
  id.gains_.eq15 = options.interface_friction;
  id.gains_.tool_gain = teeth * soil.grain_density * soil.packing_fraction * soil.gravity * l3;
  id.gains_.cohesion_scale = teeth * id.scale_ * id.scale_;
  const Geometry<T>& geo = id.geometry_;
  Unit& u = id.unit_;
  u.inv_l = T(1) / id.scale_;
  u.inv_l2 = u.inv_l * u.inv_l;
  u.inv_l3 = u.inv_l2 * u.inv_l;
  u.tip_volume = geo.tip_volume() * u.inv_l3;
  u.base_area = geo.base_area() * u.inv_l2;
  const T body = geo.total_length() - geo.tip_height();
  u.body_volume_max = std::isfinite(body) ? geo.base_area() * body * u.inv_l3 : T(0);
  const int n = id.config_.offset_count;
  for (int k = 0; k < n; ++k)
    id.offsets_[k] = n <= 1 ? T(0)
                            : id.config_.offset_half_range *
                                  (T(2) * static_cast<T>(k) / static_cast<T>(n - 1) - T(1));
  id.configured_ = true;
  out = id;
  return r;
}

template <typename T>
void Identifier<T>::reset() noexcept {
  if (!configured_) return;
  Identifier fresh;
  fresh.config_ = config_;
  fresh.geometry_ = geometry_;
  fresh.gains_ = gains_;
  fresh.scale_ = scale_;
  fresh.unit_ = unit_;
  for (int k = 0; k < kMaxOffsetCandidates; ++k) fresh.offsets_[k] = offsets_[k];
  fresh.configured_ = true;
  *this = fresh;
}

template <typename T>
T Identifier<T>::offset_at(int k) const noexcept {
  return offsets_[k];
}

template <typename T>
T Identifier<T>::predict(T z) const noexcept {
  if (!pred_ok_) return T(0);
  const Section<T> s = geometry_.at(z - pred_z0_);
  const T l = scale_;
  const T u = (pred_f_ * s.tip_volume + s.body_volume) / (l * l * l);
  return pred_c_ * u + pred_b_ * s.area / (l * l);
}

template <typename T>
SampleStatus Identifier<T>::update(T z, T force) noexcept {
  if (!configured_) return SampleStatus::not_configured;
  if (!std::isfinite(z) || !std::isfinite(force) || !(std::fabs(z) <= T(limits::depth_max)) ||
      !(std::fabs(force) <= config_.force_max)) {
    ++rejected_;
    return last_ = SampleStatus::rejected_input;
  }
  // Only the virgin curve: a sample no deeper than the deepest one so far
  // is the tool retracting, standing, or re-entering its own hole.
  if (any_ && !(z > z_max_)) {
    ++ignored_;
    return last_ = SampleStatus::ignored_motion;
  }
  const bool first = !any_;
  any_ = true;
  z_max_ = z;
  if (first) z_min_ = z;

  // Outlier gate on the relative residual against the last estimate.
  if (pred_ok_ && config_.gate_sigmas > T(0)) {
    const T predicted = predict(z);
    const T e = (force - predicted) / std::fmax(std::fabs(predicted), config_.force_floor);
    const T limit = config_.gate_sigmas * std::fmax(gate_scale_, T(0.01));
    // A long run of rejections means the prediction, not the data, is off.
    if (std::fabs(e) > limit && gate_run_ < 8) {
      ++gate_run_;
      ++outliers_;
      return last_ = SampleStatus::rejected_outlier;
    }
    gate_run_ = 0;
    // Running σ of e: mean |e| times sqrt(π/2) for a normal residual.
    gate_scale_ += T(0.02) * (T(1.2533141) * std::fmin(std::fabs(e), T(1)) - gate_scale_);
  }

  accumulate(z, force);
  weight_ = config_.forgetting_factor * weight_ + T(1);
  ++accepted_;
  return last_ = SampleStatus::accepted;
}

template <typename T>
void Identifier<T>::accumulate(T z, T force) noexcept {
  const T lambda = config_.forgetting_factor;
  if (lambda != T(1)) {
    for (auto& row : sums_)
      for (T& v : row) v *= lambda;
  }
  force_squares_ = lambda * force_squares_ + force * force;
  const Unit& u = unit_;
  const int n = config_.offset_count;
  for (int k = 0; k < n; ++k) {
    const T zeta = z - offsets_[k];
    if (!(zeta > T(0))) continue;  // above the surface: every regressor is 0
    const Section<T> g = geometry_.at(zeta);  // Eq. 5-6
    if (g.flags & flag_past_body) {  // the machine, not the tool, would be in the bed
      sums_[past_n][k] += T(1);
      sums_[past_f][k] += force;
    } else if (g.flags & flag_past_tip) {
      const T v = g.body_volume * u.inv_l3;
      sums_[body_n][k] += T(1);
      sums_[body_v][k] += v;
      sums_[body_vv][k] += v * v;
      sums_[body_f][k] += force;
      sums_[body_vf][k] += v * force;
    } else {  // in the tip: tip_rate is S
      const T p = g.tip_volume * u.inv_l3, q = g.area * u.inv_l2, r = g.area_slope * u.inv_l;
      sums_[tip_pp][k] += p * p;
      sums_[tip_pq][k] += p * q;
      sums_[tip_pr][k] += p * r;
      sums_[tip_qq][k] += q * q;
      sums_[tip_qr][k] += q * r;
      sums_[tip_rr][k] += r * r;
      sums_[tip_pf][k] += p * force;
      sums_[tip_qf][k] += q * force;
      sums_[tip_rf][k] += r * force;
    }
  }
}

template <typename T>
typename Identifier<T>::Stats Identifier<T>::stats_at(int k) const noexcept {
  constexpr int n = kRegressors;
  const T P = unit_.tip_volume, Q = unit_.base_area, V = unit_.body_volume_max;
  auto at = [&](Sum which) { return sums_[which][k]; };
  const T bn = at(body_n), pn = at(past_n);
  Stats s{};
  T* m = s.m;
  m[pair_index(0, 0, n)] = at(tip_pp) + P * P * (bn + pn);
  m[pair_index(0, 1, n)] = P * at(body_v) + P * V * pn;
  m[pair_index(0, 2, n)] = at(tip_pq) + P * Q * (bn + pn);
  m[pair_index(0, 3, n)] = at(tip_pq);
  m[pair_index(0, 4, n)] = P * Q * bn;
  m[pair_index(0, 5, n)] = at(tip_pr);
  m[pair_index(1, 1, n)] = at(body_vv) + V * V * pn;
  m[pair_index(1, 2, n)] = Q * at(body_v) + V * Q * pn;
  m[pair_index(1, 4, n)] = Q * at(body_v);
  m[pair_index(2, 2, n)] = at(tip_qq) + Q * Q * (bn + pn);
  m[pair_index(2, 3, n)] = at(tip_qq);
  m[pair_index(2, 4, n)] = Q * Q * bn;
  m[pair_index(2, 5, n)] = at(tip_qr);
  m[pair_index(3, 3, n)] = at(tip_qq);
  m[pair_index(3, 5, n)] = at(tip_qr);
  m[pair_index(4, 4, n)] = Q * Q * bn;
  m[pair_index(5, 5, n)] = at(tip_rr);
  s.y[0] = at(tip_pf) + P * (at(body_f) + at(past_f));
  s.y[1] = at(body_vf) + V * at(past_f);
  s.y[2] = at(tip_qf) + Q * (at(body_f) + at(past_f));
  s.y[3] = at(tip_qf);
  s.y[4] = Q * at(body_f);
  s.y[5] = at(tip_rf);
  s.yy = force_squares_;
  // With the surface known z0 is not fitted: the derivatives' sums stay 0.
  if (config_.offset_count <= 1) {
    for (int i = 0; i < n; ++i)
      for (int j = i > 3 ? i : 3; j < n; ++j) m[pair_index(i, j, n)] = T(0);
    for (int i = 3; i < n; ++i) s.y[i] = T(0);
  }
  return s;
}

template <typename T>
typename Identifier<T>::Stats Identifier<T>::interpolated(int mid, T t) const noexcept {
  // Quadratic (Lagrange) interpolation in z0 through grid points mid - 1,
  // mid, mid + 1; t in steps from mid.
  const T w[3] = {T(0.5) * t * (t - T(1)), (T(1) - t) * (T(1) + t), T(0.5) * t * (t + T(1))};
  const Stats a = stats_at(mid - 1);
  const Stats b = stats_at(mid);
  const Stats c = stats_at(mid + 1);
  Stats s;
  for (int i = 0; i < kPairs; ++i) s.m[i] = w[0] * a.m[i] + w[1] * b.m[i] + w[2] * c.m[i];
  for (int i = 0; i < kRegressors; ++i) s.y[i] = w[0] * a.y[i] + w[1] * b.y[i] + w[2] * c.y[i];
  s.yy = w[0] * a.yy + w[1] * b.yy + w[2] * c.yy;
  return s;
}

template <typename T>
typename Identifier<T>::Fit Identifier<T>::fit_at(const Stats& s, T f) const noexcept {
  // x = (f, 1, 0) c + (0, 0, 1) b: project M and y on those two columns.
  Fit r;
  constexpr int n = kRegressors;
  r.n11 = f * f * s.m[pair_index(0, 0, n)] + T(2) * f * s.m[pair_index(0, 1, n)] + s.m[pair_index(1, 1, n)];
  r.n12 = f * s.m[pair_index(0, 2, n)] + s.m[pair_index(1, 2, n)];
  r.n22 = s.m[pair_index(2, 2, n)];
  const T y1 = f * s.y[0] + s.y[1];
  const T y2 = s.y[2];
  r.det = r.n11 * r.n22 - r.n12 * r.n12;
  // Singular (no depth yet, or one repeated depth): no fit.
  const T scale = r.n11 * r.n22;
  if (!(r.n11 > T(0)) || !(r.n22 > T(0)) || !(r.det > scale * T(16) * std::numeric_limits<T>::epsilon())) {
    return r;
  }
  r.c = (r.n22 * y1 - r.n12 * y2) / r.det;
  r.b = (r.n11 * y2 - r.n12 * y1) / r.det;
  r.rss = std::fmax(s.yy - (r.c * y1 + r.b * y2), T(0));
  r.ok = std::isfinite(r.c) && std::isfinite(r.b);
  return r;
}

template <typename T>
typename Identifier<T>::OffsetFit Identifier<T>::offset_fit_at(const Stats& s, T f) const noexcept {
  OffsetFit r;
  const Fit two = fit_at(s, f);
  if (!two.ok) return r;
  constexpr int n = kRegressors;
  T c = two.c, b = two.b;
  for (int pass = 0; pass < 2; ++pass) {
    // The three columns as combinations of the six regressors.
    const T w[3][n] = {{f, T(1), T(0), T(0), T(0), T(0)},
                       {T(0), T(0), T(1), T(0), T(0), T(0)},
                       {T(0), T(0), T(0), -c * f, -c, -b}};
    T mw[n][3];  // M W
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) {
        T sum = T(0);
        for (int j = 0; j < n; ++j) sum += s.m[i <= j ? pair_index(i, j, n) : pair_index(j, i, n)] * w[a][j];
        mw[i][a] = sum;
      }
    T normal[6], g[3];
    int at = 0;
    for (int a = 0; a < 3; ++a) {
      for (int c2 = a; c2 < 3; ++c2, ++at) {
        T sum = T(0);
        for (int i = 0; i < n; ++i) sum += w[a][i] * mw[i][c2];
        normal[at] = sum;
      }
      T sum = T(0);
      for (int i = 0; i < n; ++i) sum += w[a][i] * s.y[i];
      g[a] = sum;
    }
    if (!invert_symmetric3(normal, r.cov)) return OffsetFit{};
    const T* v = r.cov;
    const T theta[3] = {v[0] * g[0] + v[1] * g[1] + v[2] * g[2], v[1] * g[0] + v[3] * g[1] + v[4] * g[2],
                        v[2] * g[0] + v[4] * g[1] + v[5] * g[2]};
    c = theta[0];
    b = theta[1];
    r.dz = theta[2];
    r.rss = std::fmax(s.yy - (theta[0] * g[0] + theta[1] * g[1] + theta[2] * g[2]), T(0));
  }
  r.c = c;
  r.b = b;
  r.ok = std::isfinite(r.c) && std::isfinite(r.b) && std::isfinite(r.dz);
  return r;
}

namespace {
/// Eq. 7-8 or 14 at φ, and Eq. 15's factor (1 where the options leave it out).
template <typename T>
struct ModeFactors {
  BearingFactors<T> k;
  T eq15;
};
template <typename T>
ModeFactors<T> mode_factors(FailureMode mode, T phi, bool eq15, T mu_og) noexcept {
  return {mode == FailureMode::punching ? punching_factors(phi) : general_failure_factors(phi, Accuracy::fast),
          eq15 ? interface_friction_factor(mu_og, phi) : T(1)};
}
}  // namespace

template <typename T>
T Identifier<T>::model_gain(FailureMode mode, T phi) const noexcept {
  const ModeFactors<T> m = mode_factors(mode, phi, gains_.eq15, gains_.mu_og);
  return gains_.tool_gain * m.eq15 * m.k.K_phi;
}

template <typename T>
T Identifier<T>::cohesion_factor(FailureMode mode, T phi) const noexcept {
  const ModeFactors<T> m = mode_factors(mode, phi, gains_.eq15, gains_.mu_og);
  return gains_.cohesion_scale * m.eq15 * m.k.K_c;
}

template <typename T>
SoilCandidate<T> Identifier<T>::invert(const Stats& s, FailureMode mode, T sigma2, bool with_offset,
                                       bool& ok) const noexcept {
  SoilCandidate<T> out;
  ok = false;
  // The fitted gains at one φ and their covariance over σ²: from the
  // 2-parameter fit (z0 fixed at this grid point), or from the 3-parameter
  // one (z0 fitted too; its correlation with c and b is in the c, b block).
  struct Gain {
    T c, b, var_c, var_b, cov_cb;
    bool ok;
  };
  auto gain_at = [&](T phi) noexcept {
    const T f = tip_correction(gains_.theta, phi);
    if (with_offset) {
      const OffsetFit o = offset_fit_at(s, f);
      return Gain{o.c, o.b, o.cov[0], o.cov[3], o.cov[1], o.ok};
    }
    const Fit two = fit_at(s, f);
    return Gain{two.c, two.b, two.n22 / two.det, two.n11 / two.det, -two.n12 / two.det, two.ok};
  };
  // r(φ) = c_model(φ) - c_fit(φ): c_model grows with φ (K_φ does), c_fit
  // depends on φ only through f(Θ, φ) on the tip's volume.
  auto residual = [&](T phi) noexcept {
    const Gain g = gain_at(phi);
    return g.ok ? model_gain(mode, phi) - g.c : std::numeric_limits<T>::quiet_NaN();
  };
  const T lo = T(0), hi = phi_max<T>;
  const T r_lo = residual(lo), r_hi = residual(hi);
  if (std::isnan(r_lo) || std::isnan(r_hi)) return out;
  T phi;
  if (r_lo >= T(0)) {  // less friction than φ = 0 gives
    phi = lo;
    out.outside_model = r_lo > T(0);
  } else if (r_hi <= T(0)) {  // more than φ = 60° gives
    phi = hi;
    out.outside_model = r_hi < T(0);
  } else {
    phi = detail::bracketed_root(residual, lo, hi, r_lo, r_hi, phi_tolerance<T>(), 80).x;
  }
  const T f = tip_correction(gains_.theta, phi);
  const Gain fit = gain_at(phi);
  if (!fit.ok) return out;
  ok = true;
  const T g = cohesion_factor(mode, phi);
  T cohesion = fit.b / g;  // Table 7's C' (bulk) [Pa]
  // Delta method. δφ = δc / r'(φ) (the root moves with the fitted c);
  // C' = b_fit(φ) / g(φ) moves with b directly and with φ through both.
  const T h = phi_step<T>();
  const T p0 = std::fmax(phi - h, lo), p1 = std::fmin(phi + h, hi);
  const T dr = (residual(p1) - residual(p0)) / (p1 - p0);
  auto cohesion_at = [&](T p) noexcept { return gain_at(p).b / cohesion_factor(mode, p); };
  const T dcoh = (cohesion_at(p1) - cohesion_at(p0)) / (p1 - p0);
  // Covariance of the scaled (c, b): σ² N⁻¹ (the (c, b) block of it with z0 fitted).
  const T var_c = sigma2 * fit.var_c;
  const T var_b = sigma2 * fit.var_b;
  const T cov_cb = sigma2 * fit.cov_cb;
  const T dphi_dc = (dr != T(0) && std::isfinite(dr)) ? T(1) / dr : T(0);
  const T j_c = dcoh * dphi_dc, j_b = T(1) / g;
  const T var_coh = j_c * j_c * var_c + T(2) * j_c * j_b * cov_cb + j_b * j_b * var_b;
  const T l = scale_;
  out.friction_angle = phi;
  out.friction_angle_sigma = std::sqrt(std::fmax(dphi_dc * dphi_dc * var_c, T(0)));
  if (out.outside_model && dr != T(0)) out.friction_angle_sigma = std::sqrt(std::fmax(var_c, T(0))) / std::fabs(dr);
  const T coh_sigma = std::sqrt(std::fmax(var_coh, T(0)));
  // 1 Pa below -3σ: a fit of noise-free dry data lands a rounding below 0.
  if (cohesion < -T(3) * coh_sigma - T(1) || cohesion > T(limits::cohesion_max)) out.outside_model = true;
  out.bulk_cohesion = std::fmin(std::fmax(cohesion, T(0)), T(limits::cohesion_max));
  out.bulk_cohesion_sigma = coh_sigma;
  out.a = f * fit.c / (l * l * l);
  out.b = fit.b / (l * l);
  out.a_sigma = f * std::sqrt(std::fmax(var_c, T(0))) / (l * l * l);
  out.b_sigma = std::sqrt(std::fmax(var_b, T(0))) / (l * l);
  const bool below = phi < config_.mode_boundary;
  out.in_regime = mode == FailureMode::punching ? below : !below;
  return out;
}

template <typename T>
SoilEstimate<T> Identifier<T>::estimate() noexcept {
  SoilEstimate<T> e;
  e.accepted = accepted_;
  e.ignored = ignored_;
  e.rejected = rejected_;
  e.outliers = outliers_;
  e.depth_range = any_ ? z_max_ - z_min_ : T(0);
  if (last_ == SampleStatus::ignored_motion) e.flags |= id_flag_motion_ignored;
  if (last_ == SampleStatus::rejected_input || last_ == SampleStatus::rejected_outlier) e.flags |= id_flag_input_rejected;
  if (accepted_ < config_.min_samples || e.depth_range < config_.min_depth_range) e.flags |= id_flag_depth_range;
  if (!configured_) return e;

  // z0: the grid point of least residual at the current f; from there
  // Gauss-Newton steps in z0 (each from the grid point nearest the last
  // solution) make z0 a third fitted parameter. Where it is not fitted
  // (within the tip, a dry bed, no solution inside the range, σ(z0) above
  // min(w/2, step), or a failed inversion) z0 comes from a parabola
  // through the grid's residuals and its share of σ is added below as
  // uncorrelated (docs/identifier.md, "Where z0 is not fitted").
  const T f_guess = pred_f_ >= T(1) ? pred_f_ : tip_correction(gains_.theta, config_.mode_boundary);
  const int n = config_.offset_count;
  const T w = config_.offset_half_range;
  Stats s = stats_at(0);
  T z0 = T(0), z0_sigma = T(0), z0_t = T(0), z0_dt = T(0);
  int z0_mid = 0;
  bool with_offset = false;
  const T dof = std::fmax(weight_ - T(n > 1 ? 3 : 2), T(1));
  bool ok[2] = {false, false};
  T sigma2 = T(0);
  const std::uint16_t flags_in = e.flags;
  // Two attempts: with z0 fitted where it may be, and, should that fit or
  // its inversion fail, with the parabola's z0.
  for (int attempt = 0; attempt < 2; ++attempt) {
    const bool may_fit = attempt == 0;
    e.flags = flags_in;
    s = stats_at(0);
    z0 = z0_sigma = z0_t = z0_dt = T(0);
    z0_mid = 0;
    with_offset = false;
    if (n > 1) {
      T rss[kMaxOffsetCandidates];
      int best = -1;
      for (int k = 0; k < n; ++k) {
        const Fit f = fit_at(stats_at(k), f_guess);
        rss[k] = f.ok ? f.rss : std::numeric_limits<T>::infinity();
        if (f.ok && (best < 0 || rss[k] < rss[best])) best = k;
      }
      if (best < 0) return e;
      const T step = offset_at(1) - offset_at(0);
      int k = best;
      OffsetFit o;
      T z = offset_at(k);
      for (int pass = 0; pass < n; ++pass) {
        o = offset_fit_at(stats_at(k), f_guess);
        if (!o.ok) break;
        z = offset_at(k) + o.dz * scale_;
        const T at = std::round((z - offset_at(0)) / step);
        const int nearest = at < T(0) ? 0 : (at > static_cast<T>(n - 1) ? n - 1 : static_cast<int>(at));
        if (nearest == k) break;
        k = nearest;
      }
      // One more step from the statistics interpolated (Lagrange, as the
      // parabola's path does) at that z0, and the inversion from those: the
      // grid point's linearisation misses the second-order term, which moved
      // φ by about 1σ where the surface lies between grid points.
      const int mid = k == 0 ? 1 : (k == n - 1 ? n - 2 : k);
      T t_at = T(0);
      if (o.ok) {
        t_at = (z - offset_at(mid)) / step;
        if (std::fabs(t_at) <= T(1)) {
          const OffsetFit again = offset_fit_at(interpolated(mid, t_at), f_guess);
          if (again.ok) {
            o = again;
            z = offset_at(mid) + t_at * step + o.dz * scale_;
          }
        }
      }
      const T sigma = o.ok ? scale_ * std::sqrt(std::fmax(o.rss / dof * o.cov[5], T(0))) : T(0);
      // A dry bed's surface shift is to first order a cohesion term: z0 is
      // fitted only where the cohesion gain is significant.
      const bool cohesive = o.ok && std::fabs(o.b) > T(6) * std::sqrt(std::fmax(o.rss / dof * o.cov[3], T(0)));
      // Within the tip z0 and b part only through b's own term (b dS/dz),
      // which a fit of a dry bed can make up: z0 is fitted once the tip is
      // buried wherever in the range the surface lies.
      const bool past_tip = z_max_ - w > geometry_.tip_height();
      const bool inside = std::fabs(z) <= w && std::fabs(t_at) <= T(1);
      if (may_fit && cohesive && past_tip && inside && sigma <= std::fmin(T(0.5) * w, step)) {
        with_offset = true;
        z0_mid = mid;
        z0_t = t_at;
        s = interpolated(mid, t_at);
        z0 = z;
        z0_sigma = sigma;
      } else {
        // The parabola through the residuals of the best grid point and its
        // neighbours; the statistics interpolated at its minimum.
        const int centre = best == 0 ? 1 : (best == n - 1 ? n - 2 : best);
        const T r0 = rss[centre - 1], r1 = rss[centre], r2 = rss[centre + 1];
        const T curvature = r0 - T(2) * r1 + r2;
        T t = T(0);  // refined offset, in steps from the middle point
        bool separable = best != 0 && best != n - 1 && std::isfinite(curvature) && curvature > T(0);
        if (separable) {
          t = std::fmin(std::fmax(T(0.5) * (r0 - r2) / curvature, T(-1)), T(1));
          z0_sigma = step * std::sqrt(T(2) * (r1 / dof) / curvature);
          if (!(z0_sigma <= T(0.5) * w)) separable = false;
        } else {
          // No interior minimum: z0 is anywhere in the range as far as the data
          // tell (a uniform σ), and that share of φ's and C"s σ is added below.
          t = static_cast<T>(best - centre);
          z0_sigma = w / std::sqrt(T(3));
        }
        if (!separable) e.flags |= id_flag_offset_not_separable;
        z0 = offset_at(centre) + t * step;
        s = interpolated(centre, t);
        z0_mid = centre;
        z0_t = t;
        z0_dt = z0_sigma / step;
      }
    }

    // The noise variance from the residual at the chosen z0 (first pass at f_guess).
    if (with_offset) {
      const OffsetFit guess = offset_fit_at(s, f_guess);
      if (!guess.ok) continue;
      sigma2 = guess.rss / dof;
    } else {
      const Fit guess = fit_at(s, f_guess);
      if (!guess.ok) return e;
      sigma2 = guess.rss / dof;
    }

    for (int m = 0; m < 2; ++m) {
      e.candidates[m] = invert(s, static_cast<FailureMode>(m), sigma2, with_offset, ok[m]);
    }
    if (ok[0] && ok[1]) break;
    if (!with_offset) return e;
  }
  if (!ok[0] || !ok[1]) return e;
  // Where z0 was not fitted: its own uncertainty, through the secant of the
  // inversion over z0 ± σ(z0), added in quadrature to the (a, b) part.
  if (z0_dt > T(0)) {
    const T dt = std::fmin(z0_dt, T(1));
    const Stats up = interpolated(z0_mid, std::fmin(z0_t + dt, T(1.5)));
    const Stats down = interpolated(z0_mid, std::fmax(z0_t - dt, T(-1.5)));
    for (int m = 0; m < 2; ++m) {
      bool ok_up = false, ok_down = false;
      const SoilCandidate<T> cu = invert(up, static_cast<FailureMode>(m), sigma2, false, ok_up);
      const SoilCandidate<T> cd = invert(down, static_cast<FailureMode>(m), sigma2, false, ok_down);
      if (!ok_up || !ok_down) continue;
      const T scale = z0_dt / (std::fmin(z0_t + dt, T(1.5)) - std::fmax(z0_t - dt, T(-1.5)));
      const T dphi = (cu.friction_angle - cd.friction_angle) * scale;
      const T dcoh = (cu.bulk_cohesion - cd.bulk_cohesion) * scale;
      SoilCandidate<T>& c = e.candidates[m];
      c.friction_angle_sigma = std::sqrt(c.friction_angle_sigma * c.friction_angle_sigma + dphi * dphi);
      c.bulk_cohesion_sigma = std::sqrt(c.bulk_cohesion_sigma * c.bulk_cohesion_sigma + dcoh * dcoh);
    }
  }
  const SoilCandidate<T>& general = e.candidates[0];
  const SoilCandidate<T>& punching = e.candidates[1];
  switch (config_.mode) {
    case ModeChoice::general: e.mode = FailureMode::general; break;
    case ModeChoice::punching: e.mode = FailureMode::punching; break;
    case ModeChoice::automatic:
    default:
      if (general.in_regime && !punching.in_regime) {
        e.mode = FailureMode::general;
      } else if (punching.in_regime && !general.in_regime) {
        e.mode = FailureMode::punching;
      } else {
        e.flags |= id_flag_mode_ambiguous;
        const T dg = std::fabs(general.friction_angle - config_.mode_boundary);
        const T dp = std::fabs(punching.friction_angle - config_.mode_boundary);
        e.mode = dg <= dp ? FailureMode::general : FailureMode::punching;
      }
  }
  const SoilCandidate<T>& chosen = e.candidates[static_cast<int>(e.mode)];
  e.valid = true;
  e.friction_angle = chosen.friction_angle;
  e.friction_angle_sigma = chosen.friction_angle_sigma;
  e.bulk_cohesion = chosen.bulk_cohesion;
  e.bulk_cohesion_sigma = chosen.bulk_cohesion_sigma;
  if (chosen.outside_model) e.flags |= id_flag_outside_model;
  const T f = tip_correction(gains_.theta, chosen.friction_angle);
  const Fit fit = fit_at(s, f);
  T c_fit = fit.c, b_fit = fit.b, rss_fit = fit.rss;
  if (with_offset) {  // z0 and its σ at the chosen candidate's f
    const OffsetFit o = offset_fit_at(s, f);
    if (o.ok) {
      z0 = offset_at(z0_mid) + z0_t * (offset_at(1) - offset_at(0)) + o.dz * scale_;
      z0_sigma = scale_ * std::sqrt(std::fmax(sigma2 * o.cov[5], T(0)));
      c_fit = o.c;
      b_fit = o.b;
      rss_fit = o.rss;
    }
  }
  e.surface_offset = z0;
  e.surface_offset_sigma = z0_sigma;
  const T corr = fit.n12 / std::sqrt(fit.n11 * fit.n22);
  const T ac = std::fmin(std::fabs(corr), T(1));
  e.condition = ac < T(1) ? (T(1) + ac) / (T(1) - ac) : std::numeric_limits<T>::infinity();
  if (!(e.condition <= config_.condition_limit)) e.flags |= id_flag_not_separable;
  e.residual_rms = std::sqrt(rss_fit / std::fmax(weight_, T(1)));

  // The gate predicts with this fit once it is trusted.
  pred_c_ = c_fit;
  pred_b_ = b_fit;
  pred_f_ = f;
  pred_z0_ = z0;
  pred_ok_ = (e.flags & (id_flag_depth_range | id_flag_not_separable)) == 0;
  return e;
}

template class Identifier<float>;
template class Identifier<double>;

}  // namespace malt
