// Eq. 12-13 on prescribed velocity fields, where the answer is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "analysis/strain_rate.hpp"

using namespace malt::sim;

namespace {

StrainRateGrid small_grid() {
  StrainRateGrid g;
  g.x_min = -0.010;
  g.z_min = 0.002;
  g.cell = 0.002;
  g.nx = 10;
  g.nz = 8;
  g.y_plane = 0.001;
  g.half_thickness = 0.001;
  return g;
}

using Field = std::function<Vec3(const Vec3&)>;

// Three grains per cell at random places inside it and inside the slab, and
// as many outside the slab moving against the field, which must be ignored.
Particles grains_in(const StrainRateGrid& g, const Field& u, unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i) {
      for (int n = 0; n < 3; ++n) {
        const double x = g.x_min + (i + 0.05 + 0.9 * unit(rng)) * g.cell;
        const double z = g.z_min + (k + 0.05 + 0.9 * unit(rng)) * g.cell;
        const double y_in = g.y_plane + (2 * unit(rng) - 1) * 0.9 * g.half_thickness;
        const double y_out = g.y_plane + g.half_thickness * (1.5 + unit(rng));
        p.add(Vec3(x, y_in, z), 5e-4, 2500);
        p.v.back() = u(p.x.back());
        p.add(Vec3(x, y_out, z), 5e-4, 2500);
        p.v.back() = -u(p.x.back()) + Vec3(3, 0, -7);
      }
    }
  }
  return p;
}

StrainRateField field_of(const Field& u, unsigned seed = 1) {
  StrainRateAccumulator acc(small_grid());
  acc.add(grains_in(small_grid(), u, seed));
  return acc.field();
}

}  // namespace

TEST(StrainRate, SimpleShearGivesHalfTheShearRate) {
  const double G = 4.0;  // u_x = G z: e_xz = G/2, e_xx = e_zz = 0, γ̇ = G/2
  const StrainRateField f = field_of([&](const Vec3& x) { return Vec3(G * x.z(), 0.3, 0); });
  for (std::size_t c = 0; c < f.gamma_dot.size(); ++c) {
    ASSERT_TRUE(std::isfinite(f.gamma_dot[c])) << "cell " << c;
    EXPECT_NEAR(f.e_xz[c], G / 2, 1e-9);
    EXPECT_NEAR(f.e_xx[c], 0, 1e-9);
    EXPECT_NEAR(f.e_zz[c], 0, 1e-9);
    EXPECT_NEAR(f.gamma_dot[c], G / 2, 1e-9);
  }
}

TEST(StrainRate, RigidRotationAndTranslationStrainNothing) {
  const double omega = 25.0;  // rotation about y through (0.003, *, 0.01), plus a drift
  const StrainRateField f = field_of([&](const Vec3& x) {
    return Vec3(0.2 + omega * (x.z() - 0.01), -0.1, -0.05 - omega * (x.x() - 0.003));
  });
  for (std::size_t c = 0; c < f.gamma_dot.size(); ++c) {
    ASSERT_TRUE(std::isfinite(f.gamma_dot[c]));
    EXPECT_NEAR(f.gamma_dot[c], 0, 1e-9) << "cell " << c;
  }
}

TEST(StrainRate, PureExtensionUsesTheNormalRates) {
  const double E = 3.0;  // u_x = E x, u_z = -2E z: γ̇ = |E + 2E| / 2
  const StrainRateField f = field_of([&](const Vec3& x) { return Vec3(E * x.x(), 0, -2 * E * x.z()); });
  for (std::size_t c = 0; c < f.gamma_dot.size(); ++c) {
    EXPECT_NEAR(f.e_xx[c], E, 1e-9);
    EXPECT_NEAR(f.e_zz[c], -2 * E, 1e-9);
    EXPECT_NEAR(f.gamma_dot[c], 1.5 * E, 1e-9);
  }
}

TEST(StrainRate, AWindowAveragesTheVelocities) {
  StrainRateAccumulator acc(small_grid());
  acc.add(grains_in(small_grid(), [](const Vec3& x) { return Vec3(2.0 * x.z(), 0, 0); }, 7));
  acc.add(grains_in(small_grid(), [](const Vec3& x) { return Vec3(6.0 * x.z(), 0, 0); }, 7));
  const StrainRateField f = acc.field();
  EXPECT_EQ(f.snapshots, 2U);
  EXPECT_EQ(f.samples[f.index(4, 4)], 6U);  // 3 grains in the slab, twice
  EXPECT_NEAR(f.gamma_dot[f.index(4, 4)], 2.0, 1e-9);  // mean rate 4, γ̇ = 4/2
}

TEST(StrainRate, EmptyAndOneLineCellsHaveNoRate) {
  const StrainRateGrid g = small_grid();
  Particles p;
  // One grain in each cell of row 2 only: the means are collinear.
  for (int i = 0; i < g.nx; ++i) {
    p.add(Vec3(g.x_min + (i + 0.5) * g.cell, g.y_plane, g.z_min + 2.5 * g.cell), 5e-4, 2500);
    p.v.back() = Vec3(1.0 * p.x.back().z(), 0, 0);
  }
  StrainRateAccumulator acc(g);
  acc.add(p);
  const StrainRateField f = acc.field();
  for (std::size_t c = 0; c < f.gamma_dot.size(); ++c) EXPECT_TRUE(std::isnan(f.gamma_dot[c])) << c;
  EXPECT_EQ(f.samples[f.index(3, 2)], 1U);
  EXPECT_EQ(f.samples[f.index(3, 3)], 0U);
}

TEST(StrainRate, FewerSamplesThanAskedLeaveACellOut) {
  StrainRateGrid g = small_grid();
  g.min_samples = 4;  // 3 grains per cell in one snapshot: none qualifies
  StrainRateAccumulator acc(g);
  acc.add(grains_in(g, [](const Vec3& x) { return Vec3(x.z(), 0, 0); }, 3));
  const StrainRateField f = acc.field();
  for (double r : f.gamma_dot) EXPECT_TRUE(std::isnan(r));
}

TEST(StrainRate, ABrokenGridIsRefusedAndAccumulatesNothing) {
  StrainRateGrid g = small_grid();
  EXPECT_TRUE(StrainRateAccumulator::valid_grid(g));
  g.nx = 0;
  EXPECT_FALSE(StrainRateAccumulator::valid_grid(g));
  g = small_grid();
  g.cell = 0;
  EXPECT_FALSE(StrainRateAccumulator::valid_grid(g));
  g = small_grid();
  g.half_thickness = std::nan("");
  EXPECT_FALSE(StrainRateAccumulator::valid_grid(g));
  StrainRateAccumulator acc(g);
  acc.add(grains_in(small_grid(), [](const Vec3&) { return Vec3(1, 0, 0); }, 1));
  EXPECT_TRUE(acc.field().gamma_dot.empty());
}
