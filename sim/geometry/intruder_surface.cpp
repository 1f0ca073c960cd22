#include "geometry/intruder_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace malt::sim {

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  const double s = std::fmin(1.0, std::fmax(0.0, (p - a).dot(ab) / len2));
  return a + s * ab;
}

IntruderSurface::IntruderSurface(const IntruderGeometry& g)
    : g_(g),
      tip_height_(g.tip_height()),
      height_(g.height()) {
  const double l = g.base_half_width, h = tip_height_, top = height_;
  if (g.shape == Shape::square_pyramid) {
    const Vec3 apex = Vec3::Zero();
    const Vec3 c[4] = {{l, l, h}, {-l, l, h}, {-l, -l, h}, {l, -l, h}};  // counter-clockwise from +z
    const Vec3 t[4] = {{l, l, top}, {-l, l, top}, {-l, -l, top}, {l, -l, top}};
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) % 4;
      add_face({apex, c[k1], c[k]});            // sloped face of the tip (add_face orients it)
      add_face({c[k], c[k1], t[k1], t[k]});     // body side
    }
    add_face({t[0], t[1], t[2], t[3]});        // top
  } else if (g.shape == Shape::triangular_prism) {
    const double y = 0.5 * g.prism_length;
    const Vec3 e0{0, -y, 0}, e1{0, y, 0};  // the bottom edge
    const Vec3 a0{l, -y, h}, a1{l, y, h}, b0{-l, -y, h}, b1{-l, y, h};
    const Vec3 ta0{l, -y, top}, ta1{l, y, top}, tb0{-l, -y, top}, tb1{-l, y, top};
    add_face({e0, a0, a1, e1});          // sloped face, +x
    add_face({e1, b1, b0, e0});          // sloped face, -x
    add_face({a0, ta0, ta1, a1});        // body side +x
    add_face({b1, tb1, tb0, b0});        // body side -x
    add_face({e0, b0, tb0, ta0, a0});    // end y = -l_c/2 (pentagon)
    add_face({e1, a1, ta1, tb1, b1});    // end y = +l_c/2
    add_face({ta0, tb0, tb1, ta1});      // top
  }
  // Around the axis: the cone's radius, or a polyhedron's farthest corners.
  half_extent_ = Vec3(l, l, top);
  if (!faces_.empty()) {
    half_extent_.x() = half_extent_.y() = 0.0;
    for (const Face& f : faces_)
      for (const Vec3& v : f.v) {
        half_extent_.x() = std::fmax(half_extent_.x(), std::fabs(v.x()));
        half_extent_.y() = std::fmax(half_extent_.y(), std::fabs(v.y()));
      }
  }
}

void IntruderSurface::add_face(std::vector<Vec3> v) {
  // Without a body the corners at the top of the tip and of the body are the
  // same points: drop the repeats, so that the prism's end pentagons become
  // the triangles they are (and the body's sides, lines, are no faces).
  v.erase(std::unique(v.begin(), v.end()), v.end());
  while (v.size() > 1 && v.back() == v.front()) v.pop_back();
  if (v.size() < 3) return;
  // Orient the face outwards whatever order it was listed in: a point of the
  // body (convex solid) must lie behind its plane.
  const Vec3 interior(0, 0, 0.5 * height_);
  const Vec3 c = (v[1] - v[0]).cross(v[2] - v[0]);
  if (c.norm() <= 1e-12 * height_ * height_) return;  // zero area (no body): not a face
  Vec3 n = c.normalized();
  if (n.dot(v[0] - interior) < 0.0) {
    std::reverse(v.begin(), v.end());
    n = -n;
  }
  Face f;
  f.n = n;
  f.d = f.n.dot(v[0]);
  f.v = std::move(v);
  faces_.push_back(std::move(f));
}


SurfaceQuery IntruderSurface::query(const Vec3& p) const {
  return faces_.empty() ? query_cone(p) : query_polyhedron(p);
}

// Solid of revolution: work in the (ρ, ζ) half plane, where the profile is
// the polygon apex (0,0) - (R,h) - (R,h+L) - (0,h+L).
SurfaceQuery IntruderSurface::query_cone(const Vec3& p) const {
  const double R = g_.base_half_width, h = tip_height_, top = height_;
  const double rho = std::hypot(p.x(), p.y());
  const Vec3 q(rho, 0.0, p.z());  // the point in the half plane (x = ρ, z = ζ)
  const Vec3 a(0, 0, 0), b(R, 0, h), c(R, 0, top), d(0, 0, top);
  Vec3 best = closest_on_segment(q, a, b);
  double best2 = (q - best).squaredNorm();
  for (const auto& [s0, s1] : {std::pair<Vec3, Vec3>{b, c}, std::pair<Vec3, Vec3>{c, d}}) {
    const Vec3 cand = closest_on_segment(q, s0, s1);
    const double d2 = (q - cand).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best = cand;
    }
  }
  const bool inside = p.z() >= 0.0 && p.z() <= top && rho <= std::fmin(R, p.z() * (R / h));
  const double dist = std::sqrt(best2);
  Vec3 n2;  // in the half plane, from the surface towards the point
  if (dist > 0.0) {
    n2 = (q - best) / dist;
    if (inside) n2 = -n2;
  } else {  // on the surface: the face normal
    n2 = best.z() < h ? Vec3(1.0 / std::hypot(1.0, R / h), 0, -(R / h) / std::hypot(1.0, R / h))
                      : (best.z() < top ? Vec3(1, 0, 0) : Vec3(0, 0, 1));
  }
  const Vec3 e_rho = rho > 0.0 ? Vec3(p.x() / rho, p.y() / rho, 0.0) : Vec3(1, 0, 0);
  SurfaceQuery out;
  out.gap = inside ? -dist : dist;
  out.normal = n2.x() * e_rho + Vec3(0, 0, n2.z());
  out.point = best.x() * e_rho + Vec3(0, 0, best.z());
  return out;
}

SurfaceQuery IntruderSurface::query_polyhedron(const Vec3& p) const {
  SurfaceQuery out;
  // Inside: the nearest face plane (convex solid).
  double max_plane = -std::numeric_limits<double>::infinity();
  const Face* nearest_plane = nullptr;
  for (const Face& f : faces_) {
    const double s = f.n.dot(p) - f.d;
    if (s > max_plane) {
      max_plane = s;
      nearest_plane = &f;
    }
  }
  if (max_plane <= 0.0) {
    out.gap = max_plane;
    out.normal = nearest_plane->n;
    out.point = p - max_plane * nearest_plane->n;
    return out;
  }
  // Outside: the nearest point over all faces (projection if it falls in the
  // polygon, else the nearest point of its edges).
  double best2 = std::numeric_limits<double>::infinity();
  for (const Face& f : faces_) {
    const Vec3 proj = p - (f.n.dot(p) - f.d) * f.n;
    bool in = true;
    const std::size_t m = f.v.size();
    for (std::size_t k = 0; k < m && in; ++k) in = (f.v[(k + 1) % m] - f.v[k]).cross(proj - f.v[k]).dot(f.n) >= 0.0;
    if (in) {
      const double d2 = (p - proj).squaredNorm();
      if (d2 < best2) {
        best2 = d2;
        out.point = proj;
      }
      continue;
    }
    for (std::size_t k = 0; k < m; ++k) {
      const Vec3 c = closest_on_segment(p, f.v[k], f.v[(k + 1) % m]);
      const double d2 = (p - c).squaredNorm();
      if (d2 < best2) {
        best2 = d2;
        out.point = c;
      }
    }
  }
  out.gap = std::sqrt(best2);
  out.normal = (p - out.point) / out.gap;
  return out;
}

}  // namespace malt::sim
