// The contact law as one composition of its effects (contact_effects.hpp),
// and its hosts for one contact at a time: grain_contact() (the pairs of
// the Eq. 3 tail, tests) and wall_contact() (floor, intruder, any analytic
// wall: every effect but cohesion, Eq. 2's moments included). The block
// kernel (pair_block.hpp) runs the same composition for the pairs of the
// force loop, so an effect added to contact_law() acts everywhere.
//
// Each pair is evaluated once (the neighbour list holds it once), from the
// side of particle i; the partner gets -force and torque_partner. Effects are
// compile-time (effects.hpp): an absent one has no code here.
#pragma once
#include <cmath>
#include <cstdint>

#include "engine/contact_effects.hpp"
#include "engine/contact_law.hpp"
#include "engine/effects.hpp"
#include "engine/history.hpp"
#include "engine/lane_math.hpp"
#include "engine/particles.hpp"

namespace malt::sim {

/// Grain i against grain j: d = x_i - x_j (minimum image), dist2 = |d|² > 0.
template <class T>
MALT_SIM_INLINE ContactGeometry<T> grain_geometry(const V3<T>& d, T dist2, T ri, T rj) {
  const T dist = std::sqrt(dist2);
  const T rsum = ri + rj;
  return {d * (T(1.0) / dist), rsum - dist, rsum};  // one division for n, not three
}
/// ... and how it moves: dv = v_i - v_j; `rolling` chooses r* of Eq. 2.
template <class T>
MALT_SIM_INLINE ContactMotion<T> grain_motion(const ContactGeometry<T>& c, const V3<T>& dv, const V3<T>& wi,
                                              const V3<T>& wj, T ri, T rj, T mi, T mj, RollingRadius rolling) {
  // Contact point at the middle of the overlap (LIGGGHTS: r - δ/2).
  const T li = ri - T(0.5) * c.overlap, lj = rj - T(0.5) * c.overlap;
  const T r_eff = ri * rj / c.rsum;
  return {r_eff, pair_rolling_radius(rolling, r_eff), mi * mj / (mi + mj), li, lj,
          dv - cross(li * wi + lj * wj, c.n), wi - wj};
}

/// Grain i against a rigid wall, a body of infinite radius and mass (R* =
/// r_i, m* = m_i) that does not turn: `gap` from i's centre to the surface,
/// dv = v_i - v_wall (the surface's velocity at the contact point). r* of
/// Eq. 2 is the grain's radius r_i whichever RollingRadius the scene chose:
/// the reduced radius tends to r_i as r_j grows without bound, and "grain"
/// names the radius of the grain that touches (Jiang's 2 r_i r_j/(r_i+r_j)
/// would tend to 2 r_i: it is written for two grains, docs/simulator.md).
template <class T>
MALT_SIM_INLINE ContactMotion<T> wall_motion(const ContactGeometry<T>& c, T ri, T mi, const V3<T>& dv,
                                             const V3<T>& wi) {
  const T li = ri - 0.5 * c.overlap;
  return {ri, ri, mi, li, T(0.0), dv - cross(li * wi, c.n), wi};
}

template <class T>
struct ContactForces {
  V3<T> force{};           ///< on i (the partner gets -force)
  V3<T> torque{};          ///< on i
  V3<T> torque_partner{};  ///< on the partner
};

/// The law: every effect of E, in the order that fixes the rounding.
/// `motion()` gives the contact's ContactMotion, asked for only in contact;
/// `friction` is μ of this contact (μ_gg between grains and on the floor,
/// μ_og on the intruder), for the Coulomb limit and Eq. 2's twisting limit;
/// `h` holds the parts of the history E uses. In contact (δ > 0) unless E
/// has cohesion and How is kBranches (one contact at a time: the tail too).
template <class E, Eval How, class T, class Motion, class History>
MALT_SIM_INLINE ContactForces<T> contact_law(const LawConstants& law, const GrainInteraction& g,
                                             const ContactGeometry<T>& c, Motion motion, T friction, T dt,
                                             History& h) {
  ContactForces<T> out;
  if constexpr (E::cohesion && How == Eval::kLanes) {
    // The block kernel's pairs all touch (its tail pairs come one by one):
    // each bonds, with Eq. 3's full attraction, as cohesion_force() gives.
    out.force = cohesion_in_contact(g, c.n, c.rsum);
    h.bonded = 1;
  } else if constexpr (E::cohesion) {
    out.force = cohesion_force(g, c.n, c.overlap, c.rsum, h.bonded);
    if (c.overlap <= 0.0) {  // the tail of a bond alone: no elastic contact to remember
      h.shear = {};
      h.roll = {};
      h.twist = 0.0;
      return out;
    }
  }
  ContactMotion<T> m = motion();
  Stiffness<T> k = hertz_stiffness(law, m.r_eff, c.overlap);
  Dashpots<T> d{T(0.0), T(0.0)};
  if constexpr (E::damping) d = dashpots(law, m.m_eff, k.root);
  // The tangential dashpot comes with the tangential spring: twisting
  // without it has none.
  if constexpr (!E::tangential) d.gt = T(0.0);
  const T vn = dot(m.v, c.n);
  const T fn = normal_force(k.kn, c.overlap, d.gn, vn);
  const T fn_abs = std::fabs(fn);
  if constexpr (E::cohesion) {
    out.force = out.force + fn * c.n;
  } else {
    out.force = fn * c.n;
  }
  if constexpr (E::tangential) {
    V3<T> ft = tangential_force<How>(c.n, m.v, vn, k.kt, d.gt, friction * fn_abs, dt, h.shear);
    out.force = out.force + ft;
    // i's contact point is at -lever_i n from its centre, the partner's at
    // +lever_j n, and the partner feels -ft.
    V3<T> nxf = cross(c.n, ft);
    out.torque = out.torque - m.lever_i * nxf;
    out.torque_partner = out.torque_partner - m.lever_j * nxf;
  }
  const T chi_r = T(g.rolling_shape) * m.r_roll;  // χ r* of Eq. 2
  if constexpr (E::rolling) {
    V3<T> mr = rolling_torque<How>(c.n, m.dw, chi_r, k.kn, d.gn, fn_abs, dt, h.roll);
    out.torque = out.torque - mr;
    out.torque_partner = out.torque_partner + mr;
  }
  if constexpr (E::twisting) {
    const T ms = twisting_torque<How>(dot(m.dw, c.n), chi_r, k.kt, d.gt, friction, fn_abs, dt, h.twist);
    out.torque = out.torque - ms * c.n;
    out.torque_partner = out.torque_partner + ms * c.n;
  }
  return out;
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

struct ContactResult {
  Vec3 force{Vec3::Zero()};
  Vec3 torque{Vec3::Zero()};
  Vec3 torque_partner{Vec3::Zero()};  ///< on the other grain (the force on it is -force)
  double overlap{0};  ///< δ [m] (for blow-up checks)
  bool active{false};
};

MALT_SIM_INLINE ContactResult contact_result(const ContactForces<double>& f, double overlap) {
  ContactResult out;
  out.force = vec3(f.force);
  out.torque = vec3(f.torque);
  out.torque_partner = vec3(f.torque_partner);
  out.overlap = overlap;
  out.active = true;
  return out;
}

/// Grain i against grain j, in range (interacts<E>() holds): d = x_i - x_j
/// (minimum image), dist2 = |d|².
template <class E>
MALT_SIM_INLINE ContactResult grain_contact_in_range(const LawConstants& law, const GrainInteraction& g, const Vec3& d,
                                                     double dist2, double ri, double rj, double mi, double mj,
                                                     const Vec3& vi, const Vec3& vj, const Vec3& wi, const Vec3& wj,
                                                     double dt, PairHistory& h) {
  ContactGeometry<double> c = grain_geometry(v3(d), dist2, ri, rj);
  auto motion = [&] { return grain_motion(c, v3(vi - vj), v3(wi), v3(wj), ri, rj, mi, mj, g.rolling_radius); };
  return contact_result(contact_law<E, Eval::kBranches>(law, g, c, motion, g.friction, dt, h), c.overlap);
}

/// Grain i against grain j. `d` = x_i - x_j (minimum image).
template <class E>
MALT_SIM_INLINE ContactResult grain_contact(const LawConstants& law, const GrainInteraction& g, const Vec3& d,
                                            double ri, double rj, double mi, double mj, const Vec3& vi, const Vec3& vj,
                                            const Vec3& wi, const Vec3& wj, double dt, PairHistory& h) {
  const double dist2 = d.squaredNorm();
  if (!interacts<E>(g, dist2, ri + rj)) {
    forget(h);  // out of range: the contact and its bond are over
    return {};
  }
  h.touched = 1;
  return grain_contact_in_range<E>(law, g, d, dist2, ri, rj, mi, mj, vi, vj, wi, wj, dt, h);
}

/// The effects of E that act at a wall: all but cohesion (Eq. 3 is written
/// for two grains, r_i + r_j). The rolling and twisting moments of Eq. 2 act
/// there too: its μ is the friction "between particles or between a particle
/// and an intruder surface".
template <class E>
using WallEffects = Effects<E::mask & ~std::uint32_t{kCohesion}>;

/// Grain i against a rigid wall that does not turn (the floor, the intruder,
/// any analytic wall): the law of WallEffects<E> (Hertz-Mindlin, and Eq. 2's
/// rolling and twisting moments with χ of `g`, r* = r_i and μ = `friction`)
/// with h, the history of this grain's contact with this wall (the same
/// parts as a pair's, engine/history.hpp). `n` points from the wall into i,
/// `gap` is the distance from i's centre to the surface, `v_wall` the
/// surface velocity at the contact point; `friction` is the wall's μ
/// (μ_gg for the floor, μ_og for the intruder).
template <class E>
MALT_SIM_INLINE ContactResult wall_contact(const LawConstants& law, const GrainInteraction& g, const Vec3& n,
                                           double gap, double ri, double mi, const Vec3& vi, const Vec3& wi,
                                           const Vec3& v_wall, double friction, double dt, PairHistory& h) {
  if (ri - gap <= 0.0) {
    forget(h);
    return {};
  }
  h.touched = 1;
  ContactGeometry<double> c{v3(n), ri - gap, ri};
  auto motion = [&] { return wall_motion(c, ri, mi, v3(vi - v_wall), v3(wi)); };
  return contact_result(contact_law<WallEffects<E>, Eval::kBranches>(law, g, c, motion, friction, dt, h), c.overlap);
}

}  // namespace malt::sim
