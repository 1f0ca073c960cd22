// The failure-mode rule on prescribed strain-rate fields: a band from the
// intruder to the surface is general failure, a region around it punching.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/failure_mode.hpp"

using namespace malt::sim;

namespace {

// A 60 x 40 mm bed cut in 2 mm cells, surface at z = 40 mm, an intruder
// 10 mm wide on x = 0 with its tip at z = 20 mm (its hole holds no grains).
StrainRateField bed() {
  StrainRateField f;
  f.grid.x_min = -0.030;
  f.grid.z_min = 0.0;
  f.grid.cell = 0.002;
  f.grid.nx = 30;
  f.grid.nz = 20;
  const std::size_t n = 600;
  f.gamma_dot.assign(n, 0.1);
  f.samples.assign(n, 5);
  for (int k = 0; k < f.grid.nz; ++k)
    for (int i = 0; i < f.grid.nx; ++i)
      if (std::abs(f.x_centre(i)) < 0.0045 && f.z_centre(k) > 0.020) {  // columns 13-16
        f.samples[f.index(i, k)] = 0;
        f.gamma_dot[f.index(i, k)] = std::numeric_limits<double>::quiet_NaN();
      }
  return f;
}

FailureRule rule() {
  FailureRule r;
  r.threshold = 1.0;
  r.axis_x = 0;
  r.half_width = 0.005;
  r.tip_z = 0.020;
  return r;
}

void set_high(StrainRateField& f, int i, int k) {
  if (f.samples[f.index(i, k)] > 0) f.gamma_dot[f.index(i, k)] = 5.0;
}

// A 45° band from the tip's edge up to the surface on the +x side.
void band_to_surface(StrainRateField& f) {
  for (int k = 10; k < 20; ++k) {
    const int i = 18 + (k - 10);  // x = 7 mm at the tip, 27 mm at the top
    set_high(f, i, k);
    set_high(f, i - 1, k);
  }
  for (int i = 15; i <= 18; ++i) set_high(f, i, 10);  // joined to the tip
}

void blob_around_tip(StrainRateField& f) {
  for (int k = 7; k <= 12; ++k)
    for (int i = 11; i <= 18; ++i) set_high(f, i, k);
}

}  // namespace

TEST(FailureMode, ABandToTheSurfaceBeyondTheIntruderIsGeneral) {
  StrainRateField f = bed();
  band_to_surface(f);
  const FailureVerdict v = classify_failure(f, rule());
  ASSERT_TRUE(v.ok);
  EXPECT_TRUE(v.general);
  EXPECT_GT(v.surface_reach, 1.5);  // the band meets the surface ~2.1 widths out
}

TEST(FailureMode, ARegionAroundTheIntruderIsPunching) {
  StrainRateField f = bed();
  blob_around_tip(f);
  const FailureVerdict v = classify_failure(f, rule());
  ASSERT_TRUE(v.ok);
  EXPECT_FALSE(v.general);
  EXPECT_LT(v.surface_reach, 0);
  EXPECT_EQ(v.region_cells, 8U * 6U - 4U * 3U);  // the blob's cells, less the intruder's hole
}

TEST(FailureMode, ShearAlongTheShaftAloneIsPunching) {
  StrainRateField f = bed();
  for (int k = 8; k < 20; ++k) set_high(f, 17, k);  // a thin layer beside the shaft, up to the surface
  const FailureVerdict v = classify_failure(f, rule());
  ASSERT_TRUE(v.ok);
  EXPECT_FALSE(v.general);  // it reaches the surface, but within half a width of the edge
  EXPECT_GE(v.surface_reach, 0);
  EXPECT_LT(v.surface_reach, 0.5);
}

TEST(FailureMode, AHighBandNotJoinedToTheIntruderDoesNotCount) {
  StrainRateField f = bed();
  for (int k = 14; k < 20; ++k) set_high(f, 28, k);  // near the wall, alone
  const FailureVerdict v = classify_failure(f, rule());
  ASSERT_TRUE(v.ok);
  EXPECT_FALSE(v.general);
  EXPECT_EQ(v.region_cells, 0U);
}

TEST(FailureMode, AHigherThresholdTurnsGeneralIntoPunching) {
  StrainRateField f = bed();
  band_to_surface(f);
  FailureRule r = rule();
  r.threshold = 10.0;  // above the band's 5 s^-1
  const FailureVerdict v = classify_failure(f, r);
  ASSERT_TRUE(v.ok);
  EXPECT_FALSE(v.general);
}

TEST(FailureMode, ABadRuleOrFieldIsNoVerdict) {
  FailureRule r = rule();
  r.threshold = 0;
  EXPECT_FALSE(classify_failure(bed(), r).ok);
  r = rule();
  r.half_width = std::nan("");
  EXPECT_FALSE(valid_failure_rule(r));
  StrainRateField f = bed();
  f.samples.pop_back();
  EXPECT_FALSE(classify_failure(f, rule()).ok);
}
