// One contact, evaluated once per pair from the side of particle i (the
// neighbour list holds each pair once); the partner gets -force and
// torque_partner.
//
// n points from the partner to i; δ > 0 is overlap, δ < 0 a gap. Forces and
// torques returned are those on i. Effects are compile-time (effects.hpp).
//   normal: Hertz, F_n = k_n δ - γ_n v_n                   (contact_law.hpp)
//   tangential: spring history ξ += v_t Δt, then ξ -= (ξ·n) n, F_t = -k_t ξ
//     - γ_t v_t, Coulomb limited to μ |F_n| (LIGGGHTS 3.8 tangential history:
//     when sliding the spring is rescaled and no dashpot is added)
//   rolling, Eq. 2: M_r = min[0.525 |F_n| χ r*, 0.25 (χ r*)² |k_n δθ_r + γ_n ω_r|]
//   twisting, Eq. 2: M_s = min[0.65 μ |F_n| χ r*, 0.5 (χ r*)² |k_t δθ_s + γ_t ω_s|]
//   cohesion, Eq. 3: F_c = (C/μ_gg)(r_i+r_j)² towards the partner in contact;
//     after separation (1 + δ/(Δx (r_i+r_j))) of it, for a bonded pair only,
//     until the gap reaches Δx (r_i+r_j) and the bond breaks.
#pragma once
#include <cmath>
#include <cstdint>

#include "engine/contact_law.hpp"
#include "engine/effects.hpp"
#include "engine/particles.hpp"

namespace malt::sim {

// The kernel is a handful of small functions; force them inline so that each
// effect combination compiles to one loop body (GCC otherwise keeps calls).
#define MALT_SIM_INLINE [[gnu::always_inline]] inline

/// What a contact remembers between steps (per pair).
struct PairHistory {
  Vec3 shear{Vec3::Zero()};  ///< tangential spring ξ [m]
  Vec3 roll{Vec3::Zero()};   ///< rolling rotation δθ_r [rad]
  double twist{0};           ///< twisting rotation δθ_s [rad]
  // Flags are 16-bit on purpose: a store through a byte type may alias any
  // object, which would make the compiler reload every array pointer of the
  // force loop after each one.
  std::uint16_t bonded{0};   ///< Eq. 3: was in contact, the tail applies (0/1)
  std::uint16_t touched{0};  ///< holds state (cheap test before clearing it) (0/1)
};

/// The kernel's view of one history, wherever its parts are stored: one
/// PairHistory (walls, tests), or the neighbour list's arrays, one per part,
/// so that a kernel reads and writes only the parts its effects use.
struct HistoryRef {
  Vec3& shear;
  Vec3& roll;
  double& twist;
  std::uint16_t& bonded;
  std::uint16_t& touched;
  HistoryRef(Vec3& s, Vec3& r, double& t, std::uint16_t& b, std::uint16_t& c)
      : shear(s), roll(r), twist(t), bonded(b), touched(c) {}
  HistoryRef(PairHistory& h)  // NOLINT: implicit on purpose, a wall's history is one struct
      : shear(h.shear), roll(h.roll), twist(h.twist), bonded(h.bonded), touched(h.touched) {}
};

/// Forgets a contact that is over (most neighbour entries are not in
/// contact: test one flag instead of rewriting the history every step).
/// With a combination of effects E only the parts E uses are cleared: the
/// others are never written (World clears a part when its effect is
/// switched off); without, every part.
template <class E>
MALT_SIM_INLINE void forget(HistoryRef h) {
  if (h.touched) {
    if constexpr (E::tangential) h.shear.setZero();
    if constexpr (E::rolling) h.roll.setZero();
    if constexpr (E::twisting) h.twist = 0.0;
    if constexpr (E::cohesion) h.bonded = 0;
    h.touched = 0;
  }
}
MALT_SIM_INLINE void forget(HistoryRef h) { forget<Effects<kAllEffects>>(h); }

struct ContactResult {
  Vec3 force{Vec3::Zero()};
  Vec3 torque{Vec3::Zero()};
  Vec3 torque_partner{Vec3::Zero()};  ///< on the other grain (the force on it is -force)
  double overlap{0};  ///< δ [m] (for blow-up checks)
  bool active{false};
};

/// Drops the normal part of a history vector after it was advanced: the
/// contact frame turns with the pair. This is LIGGGHTS 3.8's order (add
/// v_t Δt, then remove the component along n, no rescaling of the length).
MALT_SIM_INLINE void to_tangent_plane(Vec3& h, const Vec3& n) { h -= h.dot(n) * n; }

/// Normal + tangential part, shared by grain pairs and walls.
/// `v_rel` is the velocity of i's contact point relative to the partner's.
template <class E>
MALT_SIM_INLINE void hertz_mindlin(const LawConstants& law, const Vec3& n, double overlap, double r_eff, double m_eff,
                          const Vec3& v_rel, double lever_i, double lever_j, double friction, double dt,
                          HistoryRef h,
                          ContactResult& out, double& fn_abs, double& kn, double& gn, double& kt, double& gt) {
  const double root = std::sqrt(r_eff * overlap);
  kn = 4.0 / 3.0 * law.e_star * root;
  const double vn = v_rel.dot(n);
  gn = 0.0;
  [[maybe_unused]] double sqrt_m_root = 0.0;  // √(m* √(R* δ)), shared by both dashpots
  if constexpr (E::damping) {
    sqrt_m_root = std::sqrt(m_eff * root);
    gn = law.damp_n * sqrt_m_root;
  }
  const double fn = kn * overlap - gn * vn;
  fn_abs = std::fabs(fn);
  out.force += fn * n;
  kt = 8.0 * law.g_star * root;
  gt = 0.0;
  if constexpr (E::tangential) {
    if constexpr (E::damping) gt = law.damp_t * sqrt_m_root;
    const Vec3 vt = v_rel - vn * n;
    h.shear += vt * dt;
    to_tangent_plane(h.shear, n);
    Vec3 ft = -kt * h.shear;
    const double f_max = friction * fn_abs;
    const double f_el2 = ft.squaredNorm();
    if (f_el2 > f_max * f_max) {  // sliding: spring held at the Coulomb limit
      const double f_el = std::sqrt(f_el2);
      if (f_el > 0.0) {
        ft *= f_max / f_el;
        h.shear = ft * (-1.0 / kt);  // one division (the block kernel does the same)
      } else {
        ft.setZero();
      }
    } else {
      ft -= gt * vt;
    }
    out.force += ft;
    const Vec3 nxf = n.cross(ft);
    out.torque -= lever_i * nxf;          // i's contact point is at -lever_i n from its centre,
    out.torque_partner -= lever_j * nxf;  // the partner's at +lever_j n, and it feels -ft
  }
}

/// Whether a pair at squared distance `dist2` interacts: in contact, or
/// (with cohesion) within the tail of Eq. 3. Coincident centres do not.
template <class E>
MALT_SIM_INLINE bool interacts(const GrainInteraction& g, double dist2, double rsum) {
  double reach = rsum;
  if constexpr (E::cohesion) reach = rsum * (1.0 + g.cohesion_range);
  // dist2 is a sum of squares: != 0 is > 0. One branch, not two (&).
  return (dist2 < reach * reach) & (dist2 > 0.0);
}

/// Grain i against grain j. `d` = x_i - x_j (minimum image).
template <class E>
MALT_SIM_INLINE ContactResult grain_contact(const LawConstants& law, const GrainInteraction& g, const Vec3& d, double ri,
                                   double rj, double mi, double mj, const Vec3& vi, const Vec3& vj, const Vec3& wi,
                                   const Vec3& wj, double dt, HistoryRef h) {
  ContactResult out;
  const double dist2 = d.squaredNorm();
  const double rsum = ri + rj;
  if (!interacts<E>(g, dist2, rsum)) {
    forget(h);  // out of range: the contact and its bond are over
    return out;
  }
  h.touched = 1;
  const double dist = std::sqrt(dist2);
  const Vec3 n = d * (1.0 / dist);  // one division, not three
  const double overlap = rsum - dist;
  out.overlap = overlap;
  out.active = true;
  if constexpr (E::cohesion) {
    const double f0 = g.cohesion / g.friction * rsum * rsum;
    if (overlap > 0.0) {
      h.bonded = 1;
      out.force -= f0 * n;
    } else if (h.bonded) {
      out.force -= f0 * (1.0 + overlap / (g.cohesion_range * rsum)) * n;
    }
    if (overlap <= 0.0) {
      h.shear.setZero();
      h.roll.setZero();
      h.twist = 0.0;
      return out;
    }
  }
  const double r_eff = ri * rj / rsum;
  const double m_eff = mi * mj / (mi + mj);
  // Contact point at the middle of the overlap (LIGGGHTS: r - δ/2).
  const double li = ri - 0.5 * overlap, lj = rj - 0.5 * overlap;
  const Vec3 v_rel = vi - vj - (li * wi + lj * wj).cross(n);
  double fn_abs, kn, gn, kt, gt;
  hertz_mindlin<E>(law, n, overlap, r_eff, m_eff, v_rel, li, lj, g.friction, dt, h, out, fn_abs, kn, gn, kt, gt);
  const double chi_r = g.rolling_shape * r_eff;
  if constexpr (E::rolling) {
    const Vec3 dw = wi - wj;
    const Vec3 wr = dw - dw.dot(n) * n;
    h.roll += wr * dt;
    to_tangent_plane(h.roll, n);
    const double c = 0.25 * chi_r * chi_r;
    Vec3 m = c * (kn * h.roll + gn * wr);
    const double m_max = 0.525 * fn_abs * chi_r;
    const double m_abs2 = m.squaredNorm();
    if (m_abs2 > m_max * m_max) {
      m *= m_max / std::sqrt(m_abs2);
      h.roll = (c > 0.0 && kn > 0.0) ? Vec3((m / c - gn * wr) / kn) : Vec3::Zero();
    }
    out.torque -= m;
    out.torque_partner += m;
  }
  if constexpr (E::twisting) {
    const double ws = (wi - wj).dot(n);
    h.twist += ws * dt;
    const double c = 0.5 * chi_r * chi_r;
    double m = c * (kt * h.twist + gt * ws);
    const double m_max = 0.65 * g.friction * fn_abs * chi_r;
    if (std::fabs(m) > m_max) {
      m = std::copysign(m_max, m);
      h.twist = (c > 0.0 && kt > 0.0) ? (m / c - gt * ws) / kt : 0.0;
    }
    out.torque -= m * n;
    out.torque_partner += m * n;
  }
  return out;
}

/// Grain i against a rigid wall (floor or intruder surface). `n` points from
/// the wall into i, `gap` is the distance from i's centre to the surface,
/// `v_wall` the surface velocity at the contact point.
template <class E>
MALT_SIM_INLINE ContactResult wall_contact(const LawConstants& law, const Vec3& n, double gap, double ri, double mi,
                                  const Vec3& vi, const Vec3& wi, const Vec3& v_wall, double friction, double dt,
                                  HistoryRef h) {
  ContactResult out;
  const double overlap = ri - gap;
  if (overlap <= 0.0) {
    forget(h);
    return out;
  }
  h.touched = 1;
  out.overlap = overlap;
  out.active = true;
  const double li = ri - 0.5 * overlap;
  const Vec3 v_rel = vi - v_wall - (li * wi).cross(n);
  double fn_abs, kn, gn, kt, gt;
  hertz_mindlin<E>(law, n, overlap, ri, mi, v_rel, li, 0.0, friction, dt, h, out, fn_abs, kn, gn, kt, gt);
  return out;
}

}  // namespace malt::sim
