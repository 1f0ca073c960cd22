// configure() names the bad field for NaN, Inf and out-of-domain input.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "test_helpers.hpp"

using malt_test::kDeg;

namespace {
struct Case {
  const char* what;
  malt::Field field;
  std::function<void(malt::Soil&, malt::Intruder&, malt::Options&, double)> set;
};

std::vector<Case> numeric_fields() {
  return {
      {"phi", malt::Field::friction_angle, [](auto& s, auto&, auto&, double v) { s.friction_angle = v; }},
      {"rho", malt::Field::grain_density, [](auto& s, auto&, auto&, double v) { s.grain_density = v; }},
      {"psi", malt::Field::packing_fraction, [](auto& s, auto&, auto&, double v) { s.packing_fraction = v; }},
      {"g", malt::Field::gravity, [](auto& s, auto&, auto&, double v) { s.gravity = v; }},
      {"C", malt::Field::cohesion, [](auto& s, auto&, auto&, double v) { s.cohesion = v; }},
      {"mu_gg", malt::Field::grain_friction, [](auto& s, auto&, auto&, double v) { s.grain_friction = v; }},
      {"theta", malt::Field::tip_half_angle, [](auto&, auto& t, auto&, double v) { t.tip_half_angle = v; }},
      {"l", malt::Field::base_half_width, [](auto&, auto& t, auto&, double v) { t.base_half_width = v; }},
      {"l_c", malt::Field::prism_length,
       [](auto&, auto& t, auto&, double v) { t.shape = malt::Shape::triangular_prism; t.prism_length = v; }},
      {"mu_og", malt::Field::interface_friction, [](auto&, auto& t, auto&, double v) { t.interface_friction = v; }},
  };
}
}  // namespace

TEST(Validation, DefaultsAreValid) {
  EXPECT_TRUE(malt::Modeld::validate(malt::Soil{}, malt::Intruder{}, malt::Options{}).ok());
  EXPECT_TRUE(malt::Modelf::validate(malt::Soilf{}, malt::Intruderf{}, malt::Options{}).ok());
}

TEST(Validation, NanAndInfInEveryNumericFieldAreNamed) {
  for (const Case& c : numeric_fields()) {
    for (double bad : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
      malt::Soil s;
      malt::Intruder t;
      malt::Options o;
      c.set(s, t, o, bad);
      malt::Modeld m;
      const auto r = malt::Modeld::configure(s, t, o, m);
      EXPECT_EQ(r.status, malt::Status::not_finite) << c.what << "=" << bad;
      EXPECT_EQ(r.field, c.field) << c.what;
      EXPECT_FALSE(m.configured());
    }
  }
}

TEST(Validation, NegativeValuesAreOutOfRange) {
  for (const Case& c : numeric_fields()) {
    malt::Soil s;
    malt::Intruder t;
    malt::Options o;
    c.set(s, t, o, -0.1);
    const auto r = malt::Modeld::validate(s, t, o);
    EXPECT_EQ(r.status, malt::Status::out_of_range) << c.what;
    EXPECT_EQ(r.field, c.field) << c.what;
  }
}

TEST(Validation, BodyLengthNanIsRejectedInfinityAccepted) {
  malt::Intruder t;
  t.body_length = NAN;
  EXPECT_EQ(malt::Modeld::validate(malt::Soil{}, t, malt::Options{}).field, malt::Field::body_length);
  t.body_length = INFINITY;
  EXPECT_TRUE(malt::Modeld::validate(malt::Soil{}, t, malt::Options{}).ok());
  t.body_length = -1;
  EXPECT_EQ(malt::Modeld::validate(malt::Soil{}, t, malt::Options{}).status, malt::Status::out_of_range);
}

TEST(Validation, FrictionAngleAboveTheDocumentedMaximumIsRejected) {
  malt::Soil s;
  s.friction_angle = malt::limits::friction_angle_max;
  EXPECT_TRUE(malt::Modeld::validate(s, malt::Intruder{}, malt::Options{}).ok());
  s.friction_angle = std::nextafter(malt::limits::friction_angle_max, 2.0);
  const auto r = malt::Modeld::validate(s, malt::Intruder{}, malt::Options{});
  EXPECT_EQ(r.status, malt::Status::out_of_range);
  EXPECT_EQ(r.field, malt::Field::friction_angle);
}

TEST(Validation, FlatPunchIsRejectedClearly) {
  malt::Intruder t;
  t.tip_half_angle = 90 * kDeg;
  const auto r = malt::Modeld::validate(malt::Soil{}, t, malt::Options{});
  EXPECT_EQ(r.status, malt::Status::out_of_range);
  EXPECT_EQ(r.field, malt::Field::tip_half_angle);
  t.tip_half_angle = malt::limits::tip_half_angle_max;
  EXPECT_TRUE(malt::Modeld::validate(malt::Soil{}, t, malt::Options{}).ok());
  t.tip_half_angle = 0.0;
  EXPECT_EQ(malt::Modeld::validate(malt::Soil{}, t, malt::Options{}).field, malt::Field::tip_half_angle);
}

TEST(Validation, EnumsAndCounts) {
  malt::Intruder t;
  t.shape = static_cast<malt::Shape>(7);
  EXPECT_EQ(malt::Modeld::validate(malt::Soil{}, t, malt::Options{}).field, malt::Field::shape);
  t = malt::Intruder{};
  t.tooth_count = 0;
  EXPECT_EQ(malt::Modeld::validate(malt::Soil{}, t, malt::Options{}).field, malt::Field::tooth_count);
  malt::Options o;
  o.accuracy = static_cast<malt::Accuracy>(9);
  EXPECT_EQ(malt::Modeld::validate(malt::Soil{}, malt::Intruder{}, o).field, malt::Field::accuracy);
  o = malt::Options{};
  o.failure_mode = static_cast<malt::FailureMode>(3);
  EXPECT_EQ(malt::Modeld::validate(malt::Soil{}, malt::Intruder{}, o).field, malt::Field::failure_mode);
}

TEST(Validation, PunchingCohesionNeedsGrainFriction) {
  malt::Soil s;
  s.cohesion = 100;
  s.grain_friction = 0;
  const auto r = malt::Modeld::validate(s, malt::Intruder{}, malt::Options::modified(malt::FailureMode::punching));
  EXPECT_EQ(r.status, malt::Status::inconsistent);
  EXPECT_EQ(r.field, malt::Field::grain_friction);
  s.cohesion = 0;  // dry: μ_gg unused
  EXPECT_TRUE(malt::Modeld::validate(s, malt::Intruder{}, malt::Options::modified(malt::FailureMode::punching)).ok());
}

TEST(Validation, NamesAreStableStrings) {
  EXPECT_STREQ(malt::field_name(malt::Field::tip_half_angle), "intruder.tip_half_angle");
  EXPECT_STREQ(malt::status_name(malt::Status::not_finite), "not finite (NaN or Inf)");
  EXPECT_STREQ(malt::field_name(static_cast<malt::Field>(200)), "unknown field");
}
