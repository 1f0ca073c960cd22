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
  Vec3 image(Vec3 d) const {
    d.x() -= lx * std::nearbyint(d.x() / lx);
    d.y() -= ly * std::nearbyint(d.y() / ly);
    return d;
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
