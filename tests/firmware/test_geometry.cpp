// Eq. 5-6 geometry, Table 2 tip heights, the SP erratum and the body past the tip.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

using malt_test::kDeg;

namespace {
malt::Geometry<double> make(malt::Shape shape, double theta_deg, double l, double lc = 0.05,
                            double body = INFINITY) {
  malt::Intruder in;
  in.shape = shape;
  in.tip_half_angle = theta_deg * kDeg;
  in.base_half_width = l;
  in.prism_length = lc;
  in.body_length = body;
  malt::Geometry<double> g;
  g.configure(in);
  return g;
}
}  // namespace

TEST(Geometry, Table2TipHeights) {
  struct Row { malt::Shape shape; double theta, l_mm, h_mm; };
  const Row rows[] = {
      {malt::Shape::cone, 15, 28.6, 106.7}, {malt::Shape::cone, 30, 28.6, 49.5},
      {malt::Shape::cone, 45, 42.9, 42.9},  {malt::Shape::cone, 60, 42.9, 24.8},
      {malt::Shape::cone, 75, 42.9, 11.5},  {malt::Shape::square_pyramid, 15, 25, 93.3},
      {malt::Shape::square_pyramid, 30, 25, 43.3}, {malt::Shape::triangular_prism, 45, 37.5, 37.5},
      {malt::Shape::triangular_prism, 60, 37.5, 21.7}, {malt::Shape::triangular_prism, 75, 37.5, 10.0},
  };
  for (const Row& r : rows) {
    const auto g = make(r.shape, r.theta, r.l_mm * 1e-3);
    EXPECT_NEAR(g.tip_height() * 1e3, r.h_mm, 0.06) << "theta=" << r.theta;
  }
}

TEST(Geometry, ConeMatchesEq5And6) {
  const auto g = make(malt::Shape::cone, 30, 0.0286);
  const double z = 0.02, t = std::tan(30 * kDeg);
  const auto s = g.at(z);
  EXPECT_NEAR(s.volume, M_PI / 3 * z * z * z * t * t, 1e-18);
  EXPECT_NEAR(s.area, M_PI * z * z * t * t, 1e-16);
  EXPECT_NEAR(s.area_slope, 2 * M_PI * z * t * t, 1e-14);
}

TEST(Geometry, SquarePyramidUsesTheGeometricVolumeNotThePrintedPi) {
  // Erratum: Eq. 5 prints (4/3)π z³ tan²Θ; a pyramid of half base z tanΘ has (4/3) z³ tan²Θ.
  const auto g = make(malt::Shape::square_pyramid, 45, 0.0375);
  const double z = 0.03;
  const auto s = g.at(z);
  EXPECT_NEAR(s.volume, 4.0 / 3.0 * z * z * z, 1e-15);
  EXPECT_NEAR(s.area, 4 * z * z, 1e-15);
  EXPECT_GT(std::fabs(s.volume - 4.0 / 3.0 * M_PI * z * z * z), 1e-5);
}

TEST(Geometry, TriangularPrismMatchesEq5And6) {
  const auto g = make(malt::Shape::triangular_prism, 60, 0.0375, 0.075);
  const double z = 0.01, t = std::tan(60 * kDeg);
  const auto s = g.at(z);
  EXPECT_NEAR(s.volume, 0.075 * z * z * t, 1e-15);
  EXPECT_NEAR(s.area, 2 * 0.075 * z * t, 1e-15);
  EXPECT_NEAR(s.area_slope, 2 * 0.075 * t, 1e-12);
}

TEST(Geometry, VolumeGrowsAsTheIntegralOfArea) {
  for (const malt::ShapeInfo& row : malt::kShapes) {
    const malt::Shape shape = row.shape;
    const auto g = make(shape, 30, 0.025, 0.05, INFINITY);
    for (double z = 0.001; z < 0.1; z += 0.0037) {
      if (std::fabs(z - g.tip_height()) < 1e-6) continue;  // kink of S at the tip height
      const double dz = 1e-7;
      const double dv = (g.at(z + dz).volume - g.at(z - dz).volume) / (2 * dz);
      EXPECT_NEAR(dv, g.at(z).area, 1e-6 * g.base_area() + 1e-12) << "z=" << z;
    }
  }
}

TEST(Geometry, BodyPastTheTipKeepsBaseSectionAndGrowsLinearly) {
  const auto g = make(malt::Shape::cone, 30, 0.0286, 0.05, 0.1);
  const double h = g.tip_height();
  const auto at_h = g.at(h);
  const auto below = g.at(h + 0.02);
  EXPECT_DOUBLE_EQ(below.area, at_h.area);
  EXPECT_NEAR(below.volume, at_h.volume + at_h.area * 0.02, 1e-15);
  EXPECT_EQ(below.area_slope, 0.0);
  EXPECT_TRUE(below.flags & malt::flag_past_tip);
  EXPECT_FALSE(at_h.flags & malt::flag_past_tip);
  // Continuous at the tip height.
  EXPECT_NEAR(g.at(h * (1 - 1e-12)).volume, g.at(h * (1 + 1e-12)).volume, 1e-15);
}

TEST(Geometry, PastTheWholeIntruderIsHeldAndFlagged) {
  const auto g = make(malt::Shape::square_pyramid, 30, 0.025, 0.05, 0.1);
  const auto end = g.at(g.total_length());
  const auto past = g.at(g.total_length() + 1.0);
  EXPECT_DOUBLE_EQ(past.volume, end.volume);
  EXPECT_DOUBLE_EQ(past.area, end.area);
  EXPECT_TRUE(past.flags & malt::flag_past_body);
  EXPECT_FALSE(end.flags & malt::flag_past_body);
}

TEST(Geometry, SurfaceAndAbove) {
  const auto g = make(malt::Shape::cone, 30, 0.0286);
  const auto zero = g.at(0.0);
  EXPECT_EQ(zero.volume, 0.0);
  EXPECT_EQ(zero.area, 0.0);
  EXPECT_EQ(zero.flags, 0);
  const auto above = g.at(-0.01);
  EXPECT_EQ(above.volume, 0.0);
  EXPECT_TRUE(above.flags & malt::flag_above_surface);
}

// malt/shape.hpp: one row per Shape, found by its name or label; the
// validator's bound is the table; V = S z / (m + 1) and dS/dz = m S / z on
// the tip for every row (Eq. 5-6).
TEST(Shapes, EveryRowIsFoundByNameAndLabelAndIsValid) {
  for (const malt::ShapeInfo& row : malt::kShapes) {
    ASSERT_EQ(malt::find_shape(row.name), &row) << row.name;
    ASSERT_EQ(malt::find_shape(row.label), &row) << row.label;
    EXPECT_EQ(&malt::describe(row.shape), &row);
    malt::Intruder tool;
    tool.shape = row.shape;
    EXPECT_TRUE(malt::Modeld::validate(malt::Soil{}, tool, malt::Options{}).ok()) << row.name;
  }
  EXPECT_EQ(malt::find_shape("sphere"), nullptr);
  EXPECT_EQ(malt::find_shape(""), nullptr);
  malt::Intruder beyond;
  beyond.shape = static_cast<malt::Shape>(malt::shape_count);
  EXPECT_FALSE(malt::is_known(beyond.shape));
  const malt::ConfigResult r = malt::Modeld::validate(malt::Soil{}, beyond, malt::Options{});
  EXPECT_EQ(r.status, malt::Status::out_of_range);
  EXPECT_EQ(r.field, malt::Field::shape);
}

TEST(Shapes, TipSectionFollowsTheRowsExponent) {
  for (const malt::ShapeInfo& row : malt::kShapes) {
    const auto g = make(row.shape, 30, 0.025, 0.05, INFINITY);
    EXPECT_EQ(g.section_exponent(), row.section_exponent) << row.name;
    for (double z : {0.2 * g.tip_height(), 0.45 * g.tip_height()}) {  // 2 z still on the tip
      const auto s = g.at(z);
      const double m = row.section_exponent;
      EXPECT_NEAR(s.volume, s.area * z / (m + 1), 1e-15 * s.volume) << row.name << " z=" << z;
      EXPECT_NEAR(s.area_slope, m * s.area / z, 1e-13 * s.area_slope) << row.name << " z=" << z;
      EXPECT_NEAR(g.at(2 * z).area, s.area * std::pow(2.0, m), 1e-13 * s.area) << row.name << " z=" << z;
    }
  }
}
