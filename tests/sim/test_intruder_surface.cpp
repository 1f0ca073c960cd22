// The intruder surfaces against a brute-force reference: the distance from
// random points to a dense sampling of the surface, for every shape.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/intruder_surface.hpp"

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
    double brute = 1e300;
    for (const Vec3& s : samples) brute = std::fmin(brute, (p - s).norm());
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
TEST(IntruderSurface, NoBodyMeansNoDegenerateFaces) {
  for (malt::Shape shape : {malt::Shape::cone, malt::Shape::square_pyramid, malt::Shape::triangular_prism}) {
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
