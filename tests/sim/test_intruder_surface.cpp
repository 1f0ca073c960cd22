// The intruder surfaces against a brute-force reference: the distance from
// random points to a dense sampling of the surface, for every shape.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "geometry/intruder_surface.hpp"
#include "malt/geometry.hpp"

namespace {
using namespace malt::sim;

// Dense points on the surface of the solid (tip faces, body sides, top).
std::vector<Vec3> sample_surface(const IntruderGeometry& g, int n) {
  std::vector<Vec3> s;
  const double l = g.base_half_width, h = g.tip_height(), top = g.height();
  const double yl = g.shape == malt::Shape::triangular_prism ? 0.5 * g.prism_length : l;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b) {
      const double u = static_cast<double>(a) / n, v = static_cast<double>(b) / n;
      if (g.shape == malt::Shape::cone) {
        const double phi = 2 * M_PI * v;
        const Vec3 e(std::cos(phi), std::sin(phi), 0);
        s.push_back(u * l * e + Vec3(0, 0, u * h));                       // tip
        s.push_back(l * e + Vec3(0, 0, h + u * (top - h)));               // body
        s.push_back(u * l * e + Vec3(0, 0, top));                         // top
      } else {
        for (double sx : {-1.0, 1.0}) {
          const double x = sx * u * l;
          if (g.shape == malt::Shape::square_pyramid) {
            const double w = (2 * v - 1);
            s.push_back(Vec3(x, w * u * l, u * h));                       // faces ±x
            s.push_back(Vec3(w * u * l, x, u * h));                       // faces ±y
            s.push_back(Vec3(sx * l, w * l, h + u * (top - h)));
            s.push_back(Vec3(w * l, sx * l, h + u * (top - h)));
          } else {
            const double y = (2 * v - 1) * yl;
            s.push_back(Vec3(x, y, u * h));                               // sloped faces
            s.push_back(Vec3(sx * l, y, h + u * (top - h)));              // body sides
            const double z = u * top, half = z < h ? z / h * l : l;       // end faces
            s.push_back(Vec3((2 * v - 1) * half, sx * yl, z));
          }
        }
        s.push_back(Vec3((2 * u - 1) * l, (2 * v - 1) * yl, top));        // top
      }
    }
  return s;
}

// Plain doubles, not Eigen expressions: the sanitizer build is unoptimised,
// and 200 points times ~10^6 samples per shape must stay seconds there.
double nearest_sample_distance(const std::vector<Vec3>& samples, const Vec3& p) {
  const double px = p.x(), py = p.y(), pz = p.z();
  double best = 1e300;
  for (const Vec3& s : samples) {
    const double* c = s.data();
    const double dx = c[0] - px, dy = c[1] - py, dz = c[2] - pz;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < best) best = d2;
  }
  return std::sqrt(best);
}

void check_shape(const IntruderGeometry& g) {
  const IntruderSurface surf(g);
  const std::vector<Vec3> samples = sample_surface(g, 250);
  const double spacing = 2.0 * g.height() / 250;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-1.6 * g.base_half_width, 1.6 * g.base_half_width);
  std::uniform_real_distribution<double> uy(-1.6 * std::fmax(g.base_half_width, 0.5 * g.prism_length),
                                            1.6 * std::fmax(g.base_half_width, 0.5 * g.prism_length));
  std::uniform_real_distribution<double> uz(-0.3 * g.height(), 1.3 * g.height());
  int outside = 0, inside = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    const double brute = nearest_sample_distance(samples, p);
    const SurfaceQuery q = surf.query(p);
    ASSERT_NEAR(std::fabs(q.gap), brute, spacing) << "at (" << p.transpose() << ")";
    ASSERT_NEAR(q.normal.norm(), 1.0, 1e-12);
    // The nearest point is on the surface, |gap| away, and the normal points at p (outside).
    ASSERT_NEAR((p - q.point).norm(), std::fabs(q.gap), 1e-12);
    if (q.gap > 0) {
      ASSERT_LT((q.point + q.gap * q.normal - p).norm(), 1e-9);
      ++outside;
    } else {
      ++inside;
    }
  }
  EXPECT_GT(outside, 50);
  EXPECT_GT(inside, 5);
}

TEST(IntruderSurface, ConeAgreesWithBruteForce) {
  IntruderGeometry g;
  g.shape = malt::Shape::cone;
  g.body_length = 0.03;
  for (double deg : {15.0, 30.0, 60.0, 75.0}) {
    g.tip_half_angle = deg * M_PI / 180;
    g.base_half_width = 0.02;
    check_shape(g);
  }
}

TEST(IntruderSurface, SquarePyramidAgreesWithBruteForce) {
  IntruderGeometry g;
  g.shape = malt::Shape::square_pyramid;
  g.body_length = 0.03;
  for (double deg : {30.0, 60.0}) {
    g.tip_half_angle = deg * M_PI / 180;
    g.base_half_width = 0.025;
    check_shape(g);
  }
}

TEST(IntruderSurface, TriangularPrismAgreesWithBruteForce) {
  IntruderGeometry g;
  g.shape = malt::Shape::triangular_prism;
  g.body_length = 0.03;
  g.prism_length = 0.05;
  for (double deg : {30.0, 60.0}) {
    g.tip_half_angle = deg * M_PI / 180;
    g.base_half_width = 0.025;
    check_shape(g);
  }
}

TEST(IntruderSurface, ApexAndFacesOfTheCone) {
  IntruderGeometry g;
  g.tip_half_angle = M_PI / 6;
  const IntruderSurface s(g);
  const SurfaceQuery below = s.query(Vec3(0, 0, -0.002));  // straight below the tip
  EXPECT_NEAR(below.gap, 0.002, 1e-15);
  EXPECT_NEAR(below.normal.z(), -1.0, 1e-12);
  // Beside the tip face: distance along the face normal.
  const double z = 0.01, rho = z * std::tan(g.tip_half_angle) + 0.001 / std::cos(g.tip_half_angle);
  EXPECT_NEAR(s.query(Vec3(rho, 0, z)).gap, 0.001, 1e-12);
}

}  // namespace

namespace {
TEST(IntruderSurface, WithoutABodyAgreesWithBruteForce) {
  // The tip alone: the prism's ends are then triangles (they were lost once).
  for (malt::Shape shape : {malt::Shape::cone, malt::Shape::square_pyramid, malt::Shape::triangular_prism}) {
    IntruderGeometry g;
    g.shape = shape;
    g.body_length = 0;
    g.tip_half_angle = M_PI / 6;
    g.base_half_width = 0.02;
    g.prism_length = 0.05;
    check_shape(g);
  }
}

TEST(IntruderSurface, HalfExtentIsTheTightBoxAroundTheAxis) {
  for (const malt::ShapeInfo& row : malt::kShapes) {
    IntruderGeometry g;
    g.shape = row.shape;
    g.body_length = 0.03;
    g.prism_length = 0.05;
    const IntruderSurface s(g);
    const Vec3 e = s.half_extent();
    EXPECT_DOUBLE_EQ(e.z(), g.height()) << row.name;
    const double z = g.tip_height() + 0.5 * g.body_length;  // on the body, where the section is widest
    for (double sign : {-1.0, 1.0}) {
      EXPECT_LT(s.query(Vec3(sign * e.x() * (1 - 1e-9), 0, z)).gap, 0.0) << row.name;
      EXPECT_GT(s.query(Vec3(sign * e.x() * (1 + 1e-9), 0, z)).gap, 0.0) << row.name;
      EXPECT_LT(s.query(Vec3(0, sign * e.y() * (1 - 1e-9), z)).gap, 0.0) << row.name;
      EXPECT_GT(s.query(Vec3(0, sign * e.y() * (1 + 1e-9), z)).gap, 0.0) << row.name;
    }
  }
}

TEST(IntruderSurface, NoBodyMeansNoDegenerateFaces) {
  for (const malt::ShapeInfo& row : malt::kShapes) {
    const malt::Shape shape = row.shape;
    IntruderGeometry g;
    g.shape = shape;
    g.body_length = 0;
    g.base_half_width = 0.02;
    const IntruderSurface s(g);
    for (const Vec3& p : {Vec3(0.03, 0.001, 0.02), Vec3(0.001, 0.002, 0.05), Vec3(0.0, 0.0, 0.01)}) {
      const SurfaceQuery q = s.query(p);
      EXPECT_TRUE(std::isfinite(q.gap) && std::isfinite(q.normal.norm())) << static_cast<int>(shape);
      EXPECT_NEAR(q.normal.norm(), 1.0, 1e-12);
    }
  }
}
}  // namespace

// The DEM surface and the model describe the same solid: the horizontal
// section of IntruderSurface at height z, found by querying it, has the area
// malt::Geometry gives as S_p(z) (Eq. 6), for every shape of malt::kShapes.
//
// Method: along N rays from the axis, bisect the query's gap for the
// boundary point b_k. The polygon through the b_k lies inside the convex
// section. Just outside b_k, the query's nearest point and normal give a
// supporting plane of the convex solid, whose trace at height z supports the
// section; the polygon those lines cut out contains the section. So
//   inner <= S_p(z) <= outer
// exactly, up to rounding. The rays are spread evenly over the ellipse
// through the section's extents along x and y, so that in those units every
// section is a unit disc or square, and the bracket is tight: its width is
// about (2π/N)²/4 of the area for a disc (1e-5 for N = 1024), and a corner
// between two rays adds about as much.
namespace {
using Point2 = Eigen::Vector2d;

double polygon_area(const std::vector<Point2>& p) {
  double twice = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point2& a = p[k];
    const Point2& b = p[(k + 1) % p.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

/// Distance from the axis to the section's boundary along `e` at height z.
double boundary_distance(const IntruderSurface& surf, const Point2& e, double z, double r_far) {
  double in = 0, out = r_far;  // the axis is inside the solid, r_far outside
  for (int i = 0; i < 200 && out - in > 1e-17; ++i) {
    const double mid = 0.5 * (in + out);
    (surf.query(Vec3(mid * e.x(), mid * e.y(), z)).gap <= 0 ? in : out) = mid;
  }
  return in;
}

struct Bracket {
  double inner, outer;
};

Bracket section_area_bracket(const IntruderSurface& surf, double z, int rays) {
  struct Line {
    Point2 n;  // n·x = c in the plane of height z
    double c;
  };
  const auto parallel = [](const Line& a, const Line& b) {
    return std::fabs(a.n.x() * b.n.y() - a.n.y() * b.n.x()) <= 1e-9;
  };
  const Vec3 extent = surf.half_extent();
  const double r_far = 2.0 * std::hypot(extent.x(), extent.y());
  const double ax = boundary_distance(surf, Point2(1, 0), z, r_far);
  const double ay = boundary_distance(surf, Point2(0, 1), z, r_far);
  std::vector<Point2> inner;
  std::vector<Line> lines;
  for (int k = 0; k < rays; ++k) {
    const double phi = 2 * M_PI * (k + 0.5) / rays;
    const Point2 e = Point2(ax * std::cos(phi), ay * std::sin(phi)).normalized();
    const double r = boundary_distance(surf, e, z, r_far);
    inner.push_back(r * e);
    // 1e-4 r outside: far enough from the surface for a normal good to
    // about 1e-17 m / 1e-4 r, near enough to meet the same face.
    const Point2 p = (1 + 1e-4) * r * e;
    const SurfaceQuery q = surf.query(Vec3(p.x(), p.y(), z));
    const Line line{Point2(q.normal.x(), q.normal.y()), q.normal.dot(q.point) - q.normal.z() * z};
    if (lines.empty() || !parallel(lines.back(), line)) lines.push_back(line);  // one line per flat face
  }
  if (lines.size() > 1 && parallel(lines.back(), lines.front())) lines.pop_back();
  std::vector<Point2> outer;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const Line& a = lines[k];
    const Line& b = lines[(k + 1) % lines.size()];
    const double det = a.n.x() * b.n.y() - a.n.y() * b.n.x();
    outer.emplace_back((a.c * b.n.y() - a.n.y() * b.c) / det, (a.n.x() * b.c - a.c * b.n.x()) / det);
  }
  return {polygon_area(inner), polygon_area(outer)};
}

TEST(IntruderSurface, HorizontalSectionIsTheModelsSection) {
  constexpr int kRays = 1024;
  constexpr double kRounding = 1e-9;   // relative: the normals' 1e-17 m / 1e-4 r (about 1e-11) and sums
  constexpr double kTight = 1e-4;      // relative bracket width allowed (about 1e-5 expected, see above)
  for (const malt::ShapeInfo& shape : malt::kShapes) {
    for (const auto& [deg, body] : {std::pair{20.0, 0.03}, {45.0, 0.03}, {70.0, 0.03}, {30.0, 0.0}}) {
      IntruderGeometry g;
      g.shape = shape.shape;
      g.tip_half_angle = deg * M_PI / 180;
      g.base_half_width = 0.02;
      g.prism_length = 0.05;
      g.body_length = body;
      malt::Intruder model_tool;
      model_tool.shape = g.shape;
      model_tool.tip_half_angle = g.tip_half_angle;
      model_tool.base_half_width = g.base_half_width;
      model_tool.prism_length = g.prism_length;
      model_tool.body_length = g.body_length;
      malt::Geometry<double> model;
      model.configure(model_tool);
      const IntruderSurface surf(g);
      const double h = g.tip_height();
      std::vector<double> heights{0.1 * h, 0.5 * h, 0.9 * h};
      if (body > 0) heights.push_back(h + 0.5 * body);
      for (double z : heights) {
        const double area = model.at(z).area;
        const Bracket b = section_area_bracket(surf, z, kRays);
        const std::string where = std::string(shape.name) + " Θ=" + std::to_string(deg) + " z=" + std::to_string(z);
        EXPECT_LE(b.inner, area * (1 + kRounding)) << where << " inner " << b.inner << " S " << area;
        EXPECT_GE(b.outer, area * (1 - kRounding)) << where << " outer " << b.outer << " S " << area;
        EXPECT_LT((b.outer - b.inner) / area, kTight) << where << " inner " << b.inner << " outer " << b.outer;
      }
    }
  }
}
}  // namespace
