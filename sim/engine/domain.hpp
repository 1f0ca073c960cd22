// The simulation box: periodic in x and y over [0, lx) × [0, ly), a flat
// fixed floor at z = 0, open above (free surface).
#pragma once
#include <cmath>

#include "engine/particles.hpp"

namespace malt::sim {

struct Domain {
  double lx{0.04};  ///< [m]
  double ly{0.04};  ///< [m]

  /// Minimum-image separation. Exactly antisymmetric: image(-d) == -image(d),
  /// which keeps the two evaluations of a pair exact negatives.
  /// Valid for |d| < 1.5 L (positions are wrapped every step). It runs once
  /// per neighbour entry per step, so it selects the shift instead of
  /// branching (pairs across the boundary are unpredictable) or dividing;
  /// d - (-L) and d - 0 are bit for bit d + L and d.
  Vec3 image(Vec3 d) const {
    const double hx = 0.5 * lx, hy = 0.5 * ly;
    // One compare and one select per axis (a mask: GCC makes branches of
    // two): the shift is ±L with the sign of d beyond half a box, else 0.
    const double sx = std::fabs(d.x()) > hx ? std::copysign(lx, d.x()) : 0.0;
    const double sy = std::fabs(d.y()) > hy ? std::copysign(ly, d.y()) : 0.0;
    d.x() -= sx;
    d.y() -= sy;
    return d;
  }
  /// Wraps a grain back into [0, lx) × [0, ly) after one step's drift (it
  /// moved far less than a box): compares, no division. Anything further out
  /// (a NaN, a blow-up) goes through wrap(), which the force loop then flags.
  void rewrap(Vec3& x) const {
    if (x.x() < 0.0 || x.x() >= lx || x.y() < 0.0 || x.y() >= ly) wrap(x);
  }
  /// Wraps a position back into [0, lx) × [0, ly).
  void wrap(Vec3& x) const {
    x.x() -= lx * std::floor(x.x() / lx);
    x.y() -= ly * std::floor(x.y() / ly);
    if (x.x() >= lx) x.x() = 0.0;  // -tiny + lx rounds to lx
    if (x.y() >= ly) x.y() = 0.0;
  }
};

}  // namespace malt::sim
