// The sand pile's slope fit (Sec. 2.1.2) on piles whose angle is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/pile_slope.hpp"

using namespace malt::sim;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 1e-3;  // grain radius [m]

// A cone of grains: the surface z_top = h − tan(φ) ρ. Each 2 mm ring of
// each of 16 sectors gets one grain on the surface (jittered by `noise`);
// 4000 grains fill the pile below it and must never be chosen.
Particles cone_pile(double phi_deg, double h, double noise, unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, noise);
  const double slope = std::tan(phi_deg * kPi / 180);
  const double foot = std::min(0.08, (h - kR) / slope);
  auto place = [&](double rho, double turn, double z_top) {
    p.add(Vec3(0.01 + rho * std::cos(turn), -0.02 + rho * std::sin(turn), z_top - kR), kR, 2500);
  };
  for (int ring = 0; (ring + 1) * 2 * kR <= foot; ++ring) {
    for (int sector = 0; sector < 16; ++sector) {
      const double rho = (ring + 0.1 + 0.8 * unit(rng)) * 2 * kR;
      const double turn = 2 * kPi * (sector + 0.1 + 0.8 * unit(rng)) / 16;
      place(rho, turn, h - slope * rho + (noise > 0 ? jitter(rng) : 0.0));
    }
  }
  for (int n = 0; n < 4000; ++n) {
    const double rho = foot * std::sqrt(unit(rng));
    const double surface = h - slope * rho;
    place(rho, 2 * kPi * unit(rng), surface - 2 * kR - 4 * noise - unit(rng) * (surface - 3 * kR));
  }
  return p;
}

PileSurfaceSettings settings() {
  PileSurfaceSettings s;
  s.axis_x = 0.01;
  s.axis_y = -0.02;
  s.bin_width = 2 * kR;
  s.sectors = 8;
  s.fit_from = 0.01;
  s.fit_to = 0.05;
  return s;
}

}  // namespace

TEST(PileSlope, RecoversAKnownCone) {
  for (double phi : {17.3, 25.0, 38.6}) {
    const PileSlope fit = fit_pile_slope(cone_pile(phi, 0.05, 0.0, 2), settings());
    ASSERT_TRUE(fit.ok) << phi;
    EXPECT_NEAR(fit.phi_deg, phi, 1e-9) << phi;
    EXPECT_NEAR(fit.intercept, 0.05, 1e-12);
    EXPECT_LT(fit.rms_residual, 1e-12);
    EXPECT_GT(fit.points, 100U);
    for (double s : fit.sector_phi_deg) EXPECT_NEAR(s, phi, 1e-9);
  }
}

TEST(PileSlope, NoiseOnTheSurfaceShowsInTheResidualNotTheMean) {
  const PileSlope fit = fit_pile_slope(cone_pile(30.0, 0.05, 2e-4, 5), settings());
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.phi_deg, 30.0, 0.5);
  EXPECT_GT(fit.rms_residual, 1e-4);
  EXPECT_LT(fit.rms_residual, 4e-4);
}

TEST(PileSlope, GrainsThatFellOffAreNotThePile) {
  Particles p = cone_pile(25.0, 0.05, 0.0, 3);  // its foot is at ρ = 80 mm
  PileSurfaceSettings s = settings();
  s.fit_to = 0.09;
  // A grain that fell past the saucer, in a ring the pile does not reach.
  p.add(Vec3(0.01 + 0.085, -0.02, -0.5), kR, 2500);
  const PileSlope with_it = fit_pile_slope(p, s);
  ASSERT_TRUE(with_it.ok);
  EXPECT_GT(std::abs(with_it.phi_deg - 25.0), 1.0);  // it would steepen the fit
  s.z_floor = 0.0;
  const PileSlope fit = fit_pile_slope(p, s);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.phi_deg, 25.0, 1e-9);
}

TEST(PileSlope, TooFewGrainsOrABadSettingIsNotAFit) {
  Particles p;
  p.add(Vec3(0.02, -0.02, 0.01), kR, 2500);
  EXPECT_FALSE(fit_pile_slope(p, settings()).ok);
  PileSurfaceSettings s = settings();
  s.fit_to = s.fit_from;
  EXPECT_FALSE(valid_pile_settings(s));
  EXPECT_FALSE(fit_pile_slope(cone_pile(25.0, 0.05, 0.0, 1), s).ok);
  s = settings();
  s.bin_width = std::nan("");
  EXPECT_FALSE(valid_pile_settings(s));
}
