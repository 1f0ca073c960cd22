// The contact law's effects, each written once as a small stateless function
// of the number type T (contact_law.hpp has the constants and their sources).
// Both hosts of the law call these same functions through one composition,
// contact_law() in contact_kernel.hpp: the block kernel (pair_block.hpp) lane
// by lane, grain_contact() and wall_contact() one contact at a time.
//
// n points from the partner to i; δ > 0 is overlap. Forces and torques are
// those on i; the partner gets -force and its own torque.
//   normal: Hertz, F_n = k_n δ - γ_n v_n
//   damping: the dashpots γ_n and γ_t from the restitution coefficient
//   tangential: spring history ξ += v_t Δt, then ξ -= (ξ·n) n, F_t = -k_t ξ
//     - γ_t v_t, Coulomb limited to μ |F_n| (LIGGGHTS 3.8 tangential history:
//     when sliding the spring is rescaled and no dashpot is added)
//   rolling, Eq. 2: M_r = min[0.525 |F_n| χ r*, 0.25 (χ r*)² |k_n δθ_r + γ_n ω_r|]
//   twisting, Eq. 2: M_s = min[0.65 μ |F_n| χ r*, 0.5 (χ r*)² |k_t δθ_s + γ_t ω_s|]
//     with μ the contact's friction (μ_gg between grains and on the floor, μ_og
//     on the intruder: Eq. 2's "between particles or between a particle and an
//     intruder surface") and r* as ContactMotion::r_roll says
//   cohesion, Eq. 3: F_c = (C/μ_gg)(r_i+r_j)² towards the partner in contact;
//     after separation (1 + δ/(Δx (r_i+r_j))) of it, for a bonded pair only,
//     until the gap reaches Δx (r_i+r_j) and the bond breaks.
// Each line below is rounded in the order written: changing the order
// changes the bits of every run.
#pragma once
#include <cmath>
#include <cstdint>

#include "engine/contact_law.hpp"
#include "engine/lane_math.hpp"

namespace malt::sim {

/// Where one contact is at this step, from i's side: all that decides
/// whether it acts.
template <class T>
struct ContactGeometry {
  V3<T> n;    ///< unit normal, from the partner to i
  T overlap;  ///< δ [m] (> 0 in contact)
  T rsum;     ///< r_i + r_j [m] (grain pairs; the cohesion of Eq. 3)
};

/// How one contact in contact moves, from i's side (what the elastic
/// effects need besides the geometry).
template <class T>
struct ContactMotion {
  T r_eff;             ///< R* [m]
  T r_roll;            ///< r* of Eq. 2 [m]: pair_rolling_radius() between grains, r_i at a wall
  T m_eff;             ///< m* [kg]
  T lever_i, lever_j;  ///< centre to contact point, r - δ/2 (LIGGGHTS) [m]
  V3<T> v;             ///< velocity of i's contact point relative to the partner's [m/s]
  V3<T> dw;            ///< ω_i - ω_j [rad/s]
};

/// r* of Eq. 2 between two grains of reduced radius R* (RollingRadius,
/// contact_law.hpp): R* itself, or 2 R* = 2 r_i r_j/(r_i+r_j). Both are
/// exact (a product by 1 or 2), so "reduced" keeps the bits it had.
template <class T>
MALT_SIM_INLINE T pair_rolling_radius(RollingRadius rolling, T r_eff) {
  return select(rolling == RollingRadius::grain, T(2.0) * r_eff, r_eff);
}

/// Normal: the Hertz stiffnesses from √(R* δ): k_n = 4/3 E* √(R* δ), and
/// k_t = 8 G* √(R* δ) for the tangential spring and the twisting of Eq. 2.
template <class T>
struct Stiffness {
  T root, kn, kt;
};
template <class T>
MALT_SIM_INLINE Stiffness<T> hertz_stiffness(const LawConstants& law, T r_eff, T overlap) {
  const T root = std::sqrt(r_eff * overlap);
  return {root, T(4.0 / 3.0 * law.e_star) * root, T(8.0 * law.g_star) * root};
}

/// Damping: γ_n and γ_t, with the one root √(m* √(R* δ)) they share.
template <class T>
struct Dashpots {
  T gn, gt;
};
template <class T>
MALT_SIM_INLINE Dashpots<T> dashpots(const LawConstants& law, T m_eff, T root) {
  const T sqrt_m_root = std::sqrt(m_eff * root);
  return {T(law.damp_n) * sqrt_m_root, T(law.damp_t) * sqrt_m_root};
}

/// Normal: F_n = k_n δ - γ_n v_n (v_n = v·n), along n.
template <class T>
MALT_SIM_INLINE T normal_force(T kn, T overlap, T gn, T vn) {
  return kn * overlap - gn * vn;
}

/// Tangential: the Mindlin spring ξ (advanced, turned with the contact
/// frame, held at the Coulomb limit f_max when sliding) and the force F_t.
template <Eval How, class T>
MALT_SIM_INLINE V3<T> tangential_force(const V3<T>& n, const V3<T>& v, T vn, T kt, T gt, T f_max, T dt,
                                       V3<T>& spring) {
  V3<T> vt = v - vn * n;
  V3<T> s = spring + vt * dt;
  s = s - dot(s, n) * n;  // LIGGGHTS 3.8: the normal part is dropped, |ξ| not rescaled
  V3<T> ft = -kt * s;
  const T f_el2 = dot(ft, ft);
  const bool sliding = f_el2 > f_max * f_max;
  // Sliding: the spring held at the limit; sticking: the dashpot added.
  V3<T> f = choose<How>(
      sliding, [&] { return ft * (f_max / std::sqrt(f_el2)); }, [&] { return ft - gt * vt; });
  spring = choose<How>(
      sliding, [&] { return f * (T(-1.0) / kt); }, [&] { return s; });  // one division, not three
  return f;
}

/// Rolling, Eq. 2: the rotation δθ_r (kept in the tangent plane like ξ)
/// and the torque M_r on i, limited to 0.525 |F_n| χ r*.
template <Eval How, class T>
MALT_SIM_INLINE V3<T> rolling_torque(const V3<T>& n, const V3<T>& dw, T chi_r, T kn, T gn, T fn_abs, T dt,
                                     V3<T>& rotation) {
  V3<T> wr = dw - dot(dw, n) * n;
  V3<T> h = rotation + wr * dt;
  h = h - dot(h, n) * n;
  const T c = T(0.25) * chi_r * chi_r;
  V3<T> m = c * (kn * h + gn * wr);
  const T m_max = T(0.525) * fn_abs * chi_r;
  const T m_abs2 = dot(m, m);
  const bool limited = m_abs2 > m_max * m_max;
  V3<T> m_kept = choose<How>(
      limited, [&] { return m * (m_max / std::sqrt(m_abs2)); }, [&] { return m; });
  // Limited: the rotation that gives the limit (none without stiffness).
  rotation = choose<How>(
      limited,
      [&] {
        return choose<How>(
            (c > T(0.0)) & (kn > T(0.0)), [&] { return (m_kept / c - gn * wr) / kn; }, [] { return V3<T>{}; });
      },
      [&] { return h; });
  return m_kept;
}

/// Twisting, Eq. 2: the rotation δθ_s about n and the torque M_s on i
/// (along n), limited to 0.65 μ |F_n| χ r*.
template <Eval How, class T>
MALT_SIM_INLINE T twisting_torque(T ws, T chi_r, T kt, T gt, T friction, T fn_abs, T dt, T& rotation) {
  const T h = rotation + ws * dt;
  const T c = T(0.5) * chi_r * chi_r;
  const T m = c * (kt * h + gt * ws);
  const T m_max = T(0.65) * friction * fn_abs * chi_r;
  const bool limited = std::fabs(m) > m_max;
  const T m_kept = select(limited, std::copysign(m_max, m), m);
  rotation = choose<How>(
      limited,
      [&] {
        return choose<How>(
            (c > T(0.0)) & (kt > T(0.0)), [&] { return (m_kept / c - gt * ws) / kt; }, [] { return T(0.0); });
      },
      [&] { return h; });
  return m_kept;
}

/// Cohesion, Eq. 3, in contact (δ > 0): the full attraction on i, towards
/// the partner. (The block kernel's pairs all touch: this is all it needs.)
template <class T>
MALT_SIM_INLINE V3<T> cohesion_in_contact(const GrainInteraction& g, const V3<T>& n, T rsum) {
  const T f0 = T(g.cohesion / g.friction) * rsum * rsum;
  return V3<T>{} - f0 * n;
}

/// Cohesion, Eq. 3: the attraction on i (towards the partner). In contact
/// the pair bonds; apart, a bonded pair keeps the tail.
template <class T>
MALT_SIM_INLINE V3<T> cohesion_force(const GrainInteraction& g, const V3<T>& n, T overlap, T rsum,
                                     std::uint16_t& bonded) {
  if (overlap > 0.0) {
    bonded = 1;
    return cohesion_in_contact(g, n, rsum);
  }
  const T f0 = g.cohesion / g.friction * rsum * rsum;
  const V3<T> zero{};
  if (bonded) return zero - f0 * (1.0 + overlap / (g.cohesion_range * rsum)) * n;
  return zero;
}

}  // namespace malt::sim
