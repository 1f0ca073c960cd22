// The sand pile's analytic walls (Sec. 2.1.2): a hollow vertical cylinder of
// zero thickness that can be lifted, and the saucer, a flat disk of zero
// thickness the pile stands on. Both are rigid bodies of infinite mass and
// radius, met through the same wall_contact() as the floor and the intruder
// (Hertz normal, damping, tangential with the grain-wall friction), with one
// PairHistory per grain and wall (ParticleHistories::cylinder, ::saucer).
//
// Each query gives the nearest point of the wall's surface to a grain
// centre: on the cylinder, the nearest point of the circle at the centre's
// height clamped to the cylinder's z-range (so a grain below the lifted
// cylinder meets its bottom rim); on the saucer, the nearest point of the
// disk (so a grain beyond its edge meets the rim and then falls past it).
// A grain exactly on the cylinder's axis is never within reach of its wall
// (the scene keeps the radius above a grain's), so the radial direction
// there is arbitrary.
#pragma once
#include <cmath>

#include "engine/particles.hpp"
#include "geometry/intruder_surface.hpp"

namespace malt::sim {

struct CylinderWall {
  bool present{false};
  double axis_x{0}, axis_y{0};  ///< the vertical axis [m]
  double radius{0};             ///< [m]
  double bottom{0};             ///< z of the lower rim, now [m]
  double height{0};             ///< [m]
  double lift_speed{0};         ///< upwards [m/s] (0: standing)
};

struct SaucerWall {
  bool present{false};
  double axis_x{0}, axis_y{0};  ///< the disk's centre [m]
  double radius{0};             ///< [m]
  double z{0};                  ///< height of the disk [m]
};

struct Walls {
  CylinderWall cylinder;
  SaucerWall saucer;
  double friction{0.3};         ///< grain-cylinder Coulomb friction [-]
  double saucer_friction{0.3};  ///< grain-saucer Coulomb friction [-]
  bool any() const { return cylinder.present || saucer.present; }
};

/// `rel` = grain centre minus the point (axis_x, axis_y, 0), minimum image.
inline SurfaceQuery cylinder_query(const CylinderWall& c, const Vec3& rel) {
  const double rho = std::hypot(rel.x(), rel.y());
  const Vec3 radial = rho > 0 ? Vec3(rel.x() / rho, rel.y() / rho, 0.0) : Vec3(Vec3::UnitX());
  const double z = std::fmin(std::fmax(rel.z(), c.bottom), c.bottom + c.height);
  SurfaceQuery q;
  q.point = Vec3(c.radius * radial.x(), c.radius * radial.y(), z);
  const Vec3 d = rel - q.point;
  q.gap = d.norm();
  // From the wall to the grain: inwards for a grain inside, outwards outside.
  q.normal = q.gap > 0 ? Vec3(d / q.gap) : Vec3(rho < c.radius ? Vec3(-radial) : radial);
  return q;
}

/// `rel` = grain centre minus the saucer's centre point (axis_x, axis_y, 0), minimum image.
inline SurfaceQuery saucer_query(const SaucerWall& s, const Vec3& rel) {
  const double rho = std::hypot(rel.x(), rel.y());
  SurfaceQuery q;
  if (rho <= s.radius) {
    q.point = Vec3(rel.x(), rel.y(), s.z);
  } else {
    q.point = Vec3(rel.x() * (s.radius / rho), rel.y() * (s.radius / rho), s.z);
  }
  const Vec3 d = rel - q.point;
  q.gap = d.norm();
  q.normal = q.gap > 0 ? Vec3(d / q.gap) : Vec3(Vec3::UnitZ());
  return q;
}

}  // namespace malt::sim
