// The intruder as an exact analytic rigid surface: cone, square pyramid (SP)
// or triangular prism (TP) of Table 2 (malt/shape.hpp) with any tip angle, tip pointing down,
// and the constant-section body above the tip (cylinder, square or
// rectangular box), closed by a flat top. All three solids are convex, so the
// nearest surface point to a grain centre is unique except on a measure-zero
// set, and a grain touches each intruder at one point.
#pragma once
#include <vector>

#include "engine/particles.hpp"
#include "malt/shape.hpp"

namespace malt::sim {

struct IntruderGeometry {
  Shape shape{Shape::cone};                   ///< one of malt::kShapes
  double tip_half_angle{0.5235987755982988};  ///< Θ from the vertical [rad]
  double base_half_width{0.0286};             ///< R (cone) or l (SP, TP) at the top of the tip [m]
  double prism_length{0.05};                  ///< l_c along y, TP only [m]
  double body_length{0.1};                    ///< constant-section body above the tip [m]

  double tip_height() const { return malt::tip_height(base_half_width, tip_half_angle); }  ///< h [m]
  double height() const { return tip_height() + body_length; }
};

/// Where a point is relative to the surface.
struct SurfaceQuery {
  double gap{0};      ///< distance from the point to the surface; negative inside the solid [m]
  Vec3 normal{Vec3::UnitZ()};  ///< unit, from the surface towards the point (outward when inside)
  Vec3 point{Vec3::Zero()};    ///< nearest surface point (frame of the apex)
};

class IntruderSurface {
 public:
  struct Face {
    std::vector<Vec3> v;  ///< convex polygon, counter-clockwise seen from outside
    Vec3 n;               ///< outward unit normal
    double d;             ///< plane: n·x = d
  };

  explicit IntruderSurface(const IntruderGeometry& g);
  /// `p` relative to the apex (tip) of the intruder.
  SurfaceQuery query(const Vec3& p) const;
  const IntruderGeometry& geometry() const { return g_; }
  /// Half extents of the bounding box around the axis (x, y), and height.
  Vec3 half_extent() const { return half_extent_; }
  /// The faces of a polyhedral intruder (SP, TP), which intruder_mesh also
  /// uses; none for the cone, whose surface is curved.
  const std::vector<Face>& faces() const { return faces_; }

 private:
  SurfaceQuery query_cone(const Vec3& p) const;
  SurfaceQuery query_polyhedron(const Vec3& p) const;
  void add_face(std::vector<Vec3> v);

  IntruderGeometry g_;
  double tip_height_, height_;  ///< g_.tip_height() and g_.height(), once (each takes a tangent)
  std::vector<Face> faces_;  ///< SP and TP
  Vec3 half_extent_;
};

/// Closest point to p on the segment [a, b].
Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace malt::sim
