// Grain pairs in contact, evaluated a block at a time.
//
// The force loop first finds which neighbour entries touch (a branch per
// entry) and collects those into a block; the block is then evaluated in one
// loop without branches, pair after pair independent of each other, so the
// processor overlaps the square roots and divisions of many contacts (and
// the compiler may use vector instructions). The law is exactly that of
// grain_contact() in contact_kernel.hpp, operation for operation, so both
// give the same bits (tests/sim/test_pair_block.cpp); grain_contact() stays
// the readable statement of the law and serves walls and tests.
#pragma once
#include <cmath>
#include <cstdint>

#include "engine/contact_kernel.hpp"
#include "engine/contact_law.hpp"
#include "engine/effects.hpp"
#include "engine/particles.hpp"

namespace malt::sim {

/// No slot: the partner's share is added to it directly (partner_plan.hpp).
constexpr std::uint32_t kNoSlot = 0xffffffffU;

struct PairBlock {
  static constexpr std::uint32_t kCapacity = 64;  ///< small enough to stay in the L1 cache
  std::uint32_t count{0};
  // Inputs, copied in when a pair is added so that the evaluation reads
  // contiguous arrays only (no gathers: vectorisable on any x86-64): entry,
  // grain, partner, the partner's slot (or kNoSlot), d = x_i - x_j (minimum
  // image) and |d|², v_i - v_j, ω_i, ω_j, radii, masses, and the histories
  // (updated in place by evaluate_block, written back by the caller).
  // Each array is a whole number of cache lines and the first starts one,
  // so every array does (vector loads never straddle two lines).
  alignas(64) std::uint32_t k[kCapacity];
  std::uint32_t i[kCapacity], j[kCapacity], slot[kCapacity];
  double dx[kCapacity], dy[kCapacity], dz[kCapacity], dist2[kCapacity];
  double dvx[kCapacity], dvy[kCapacity], dvz[kCapacity];
  double wix[kCapacity], wiy[kCapacity], wiz[kCapacity], wjx[kCapacity], wjy[kCapacity], wjz[kCapacity];
  double ri[kCapacity], rj[kCapacity], mi[kCapacity], mj[kCapacity];
  double sx[kCapacity], sy[kCapacity], sz[kCapacity];  ///< tangential spring ξ
  double hx[kCapacity], hy[kCapacity], hz[kCapacity];  ///< rolling rotation δθ_r
  double tw[kCapacity];                                ///< twisting rotation δθ_s
  // Results: force on i (the partner gets -f), torques on i and on the partner, overlap δ.
  double fx[kCapacity], fy[kCapacity], fz[kCapacity];
  double tx[kCapacity], ty[kCapacity], tz[kCapacity];
  double px[kCapacity], py[kCapacity], pz[kCapacity];
  double overlap[kCapacity];
  static_assert(kCapacity * sizeof(std::uint32_t) % 64 == 0, "arrays of whole cache lines");

  bool full() const { return count == kCapacity; }

  /// Appends pair (i, j) of entry k: d = x_i - x_j (minimum image), dist2 =
  /// |d|², and the parts of its history that E uses.
  template <class E>
  MALT_SIM_INLINE void add(std::uint32_t entry, std::uint32_t grain, std::uint32_t partner, std::uint32_t partner_slot,
                           const Vec3& d, double d2, const Vec3& vi, const Vec3& vj, const Vec3& wi, const Vec3& wj,
                           double r_i, double r_j, double m_i, double m_j, HistoryRef h) {
    const std::uint32_t q = count++;
    k[q] = entry;
    i[q] = grain;
    j[q] = partner;
    slot[q] = partner_slot;
    dx[q] = d.x();
    dy[q] = d.y();
    dz[q] = d.z();
    dist2[q] = d2;
    const Vec3 dv = vi - vj;
    dvx[q] = dv.x();
    dvy[q] = dv.y();
    dvz[q] = dv.z();
    wix[q] = wi.x();
    wiy[q] = wi.y();
    wiz[q] = wi.z();
    wjx[q] = wj.x();
    wjy[q] = wj.y();
    wjz[q] = wj.z();
    ri[q] = r_i;
    rj[q] = r_j;
    mi[q] = m_i;
    mj[q] = m_j;
    if constexpr (E::tangential) {
      sx[q] = h.shear.x();
      sy[q] = h.shear.y();
      sz[q] = h.shear.z();
    }
    if constexpr (E::rolling) {
      hx[q] = h.roll.x();
      hy[q] = h.roll.y();
      hz[q] = h.roll.z();
    }
    if constexpr (E::twisting) tw[q] = h.twist;
  }
  /// Hands pair q's updated history back to where it is kept.
  template <class E>
  MALT_SIM_INLINE void store_history(std::uint32_t q, HistoryRef h) const {
    if constexpr (E::tangential) h.shear = Vec3(sx[q], sy[q], sz[q]);
    if constexpr (E::rolling) h.roll = Vec3(hx[q], hy[q], hz[q]);
    if constexpr (E::twisting) h.twist = tw[q];
  }
};

/// Evaluates every pair of the block (all touch: δ > 0; no cohesion).
/// Mirrors grain_contact<E>() and hertz_mindlin<E>() step by step.
// A generic x86-64 build still runs this loop with the widest vectors the
// machine has: GCC compiles it for AVX-512 and AVX2 as well and picks one
// when the program starts (target_clones). The engine has no fused
// multiply-adds (-ffp-contract=off), so every version gives the same bits.
#if defined(__x86_64__) && !defined(__AVX2__) && !defined(MALT_SIM_NO_CLONES)
#define MALT_SIM_WIDEST_VECTORS __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define MALT_SIM_WIDEST_VECTORS
#endif

template <class E>
MALT_SIM_WIDEST_VECTORS void evaluate_block(PairBlock& b, const LawConstants& law, const GrainInteraction& g,
                                            double dt) {
  static_assert(!E::cohesion, "cohesive pairs go through grain_contact()");
  const std::uint32_t count = b.count;
#pragma omp simd
  for (std::uint32_t q = 0; q < count; ++q) {
    const double ri = b.ri[q], rj = b.rj[q], mi = b.mi[q], mj = b.mj[q];
    const double dist = std::sqrt(b.dist2[q]);
    const double inv = 1.0 / dist;
    const double nx = b.dx[q] * inv, ny = b.dy[q] * inv, nz = b.dz[q] * inv;
    const double rsum = ri + rj;
    const double overlap = rsum - dist;
    const double r_eff = ri * rj / rsum;
    const double m_eff = mi * mj / (mi + mj);
    const double li = ri - 0.5 * overlap, lj = rj - 0.5 * overlap;
    // v_rel = vi - vj - (li wi + lj wj) × n
    const double ax = li * b.wix[q] + lj * b.wjx[q];
    const double ay = li * b.wiy[q] + lj * b.wjy[q];
    const double az = li * b.wiz[q] + lj * b.wjz[q];
    const double vx = b.dvx[q] - (ay * nz - az * ny);
    const double vy = b.dvy[q] - (az * nx - ax * nz);
    const double vz = b.dvz[q] - (ax * ny - ay * nx);
    // Normal: Hertz with the dashpot.
    const double root = std::sqrt(r_eff * overlap);
    const double kn = 4.0 / 3.0 * law.e_star * root;
    const double vn = vx * nx + vy * ny + vz * nz;
    double gn = 0.0;
    [[maybe_unused]] double sqrt_m_root = 0.0;
    if constexpr (E::damping) {
      sqrt_m_root = std::sqrt(m_eff * root);
      gn = law.damp_n * sqrt_m_root;
    }
    const double fn = kn * overlap - gn * vn;
    const double fn_abs = std::fabs(fn);
    double fx = fn * nx, fy = fn * ny, fz = fn * nz;
    double tx = 0.0, ty = 0.0, tz = 0.0, px = 0.0, py = 0.0, pz = 0.0;
    const double kt = 8.0 * law.g_star * root;
    double gt = 0.0;
    if constexpr (E::tangential) {
      if constexpr (E::damping) gt = law.damp_t * sqrt_m_root;
      const double vtx = vx - vn * nx, vty = vy - vn * ny, vtz = vz - vn * nz;
      double sx = b.sx[q] + vtx * dt, sy = b.sy[q] + vty * dt, sz = b.sz[q] + vtz * dt;
      const double sn = sx * nx + sy * ny + sz * nz;  // onto the turning tangent plane
      sx -= sn * nx;
      sy -= sn * ny;
      sz -= sn * nz;
      double ftx = -kt * sx, fty = -kt * sy, ftz = -kt * sz;
      const double f_max = g.friction * fn_abs;
      const double f_el2 = ftx * ftx + fty * fty + ftz * ftz;
      // Sliding (spring held at the Coulomb limit) or sticking (dashpot added),
      // both computed, one kept: no branch.
      const bool sliding = f_el2 > f_max * f_max;
      const double scale = f_max / std::sqrt(f_el2);
      const double slx = ftx * scale, sly = fty * scale, slz = ftz * scale;
      const double stx = ftx - gt * vtx, sty = fty - gt * vty, stz = ftz - gt * vtz;
      const double inv_kt = -1.0 / kt;  // one division for the three components
      const double held_x = slx * inv_kt, held_y = sly * inv_kt, held_z = slz * inv_kt;  // unconditional: no branch
      ftx = sliding ? slx : stx;
      fty = sliding ? sly : sty;
      ftz = sliding ? slz : stz;
      b.sx[q] = sliding ? held_x : sx;
      b.sy[q] = sliding ? held_y : sy;
      b.sz[q] = sliding ? held_z : sz;
      fx += ftx;
      fy += fty;
      fz += ftz;
      const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;  // n × ft
      tx -= li * cx;
      ty -= li * cy;
      tz -= li * cz;
      px -= lj * cx;
      py -= lj * cy;
      pz -= lj * cz;
    }
    const double chi_r = g.rolling_shape * r_eff;
    if constexpr (E::rolling) {
      const double dwx = b.wix[q] - b.wjx[q], dwy = b.wiy[q] - b.wjy[q], dwz = b.wiz[q] - b.wjz[q];
      const double dwn = dwx * nx + dwy * ny + dwz * nz;
      const double wrx = dwx - dwn * nx, wry = dwy - dwn * ny, wrz = dwz - dwn * nz;
      double hx = b.hx[q] + wrx * dt, hy = b.hy[q] + wry * dt, hz = b.hz[q] + wrz * dt;
      const double hn = hx * nx + hy * ny + hz * nz;
      hx -= hn * nx;
      hy -= hn * ny;
      hz -= hn * nz;
      const double c = 0.25 * chi_r * chi_r;
      double mx = c * (kn * hx + gn * wrx), my = c * (kn * hy + gn * wry), mz = c * (kn * hz + gn * wrz);
      const double m_max = 0.525 * fn_abs * chi_r;
      const double m_abs2 = mx * mx + my * my + mz * mz;
      const bool limited = m_abs2 > m_max * m_max;
      const double s = m_max / std::sqrt(m_abs2);
      mx = limited ? mx * s : mx;
      my = limited ? my * s : my;
      mz = limited ? mz * s : mz;
      const bool usable = (c > 0.0) & (kn > 0.0);
      const double held_x = (mx / c - gn * wrx) / kn, held_y = (my / c - gn * wry) / kn,
                   held_z = (mz / c - gn * wrz) / kn;  // unconditional: no branch
      b.hx[q] = limited ? (usable ? held_x : 0.0) : hx;
      b.hy[q] = limited ? (usable ? held_y : 0.0) : hy;
      b.hz[q] = limited ? (usable ? held_z : 0.0) : hz;
      tx -= mx;
      ty -= my;
      tz -= mz;
      px += mx;
      py += my;
      pz += mz;
    }
    if constexpr (E::twisting) {
      const double ws = (b.wix[q] - b.wjx[q]) * nx + (b.wiy[q] - b.wjy[q]) * ny + (b.wiz[q] - b.wjz[q]) * nz;
      const double h = b.tw[q] + ws * dt;
      const double c = 0.5 * chi_r * chi_r;
      double m = c * (kt * h + gt * ws);
      const double m_max = 0.65 * g.friction * fn_abs * chi_r;
      const bool limited = std::fabs(m) > m_max;
      m = limited ? std::copysign(m_max, m) : m;
      const bool usable = (c > 0.0) & (kt > 0.0);
      const double held = (m / c - gt * ws) / kt;  // unconditional: no branch
      b.tw[q] = limited ? (usable ? held : 0.0) : h;
      tx -= m * nx;
      ty -= m * ny;
      tz -= m * nz;
      px += m * nx;
      py += m * ny;
      pz += m * nz;
    }
    b.fx[q] = fx;
    b.fy[q] = fy;
    b.fz[q] = fz;
    b.tx[q] = tx;
    b.ty[q] = ty;
    b.tz[q] = tz;
    b.px[q] = px;
    b.py[q] = py;
    b.pz[q] = pz;
    b.overlap[q] = overlap;
  }
}

}  // namespace malt::sim
