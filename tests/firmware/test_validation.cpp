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

// malt/field_range.hpp is the validator's table: every numeric field is
// accepted at its ends (or just inside an open end) and refused just outside,
// in float and double, so the range a front end quotes is the one enforced.
template <typename T>
void check_ranges_are_enforced() {
  using Soil = malt::SoilT<T>;
  using Tool = malt::IntruderT<T>;
  struct Setter {
    malt::Field field;
    void (*set)(Soil&, Tool&, T);
  };
  const Setter setters[] = {
      {malt::Field::friction_angle, [](Soil& s, Tool&, T v) { s.friction_angle = v; }},
      {malt::Field::grain_density, [](Soil& s, Tool&, T v) { s.grain_density = v; }},
      {malt::Field::packing_fraction, [](Soil& s, Tool&, T v) { s.packing_fraction = v; }},
      {malt::Field::gravity, [](Soil& s, Tool&, T v) { s.gravity = v; }},
      {malt::Field::cohesion, [](Soil& s, Tool&, T v) { s.cohesion = v; }},
      {malt::Field::grain_friction, [](Soil& s, Tool&, T v) { s.grain_friction = v; }},
      {malt::Field::tip_half_angle, [](Soil&, Tool& t, T v) { t.tip_half_angle = v; }},
      {malt::Field::base_half_width, [](Soil&, Tool& t, T v) { t.base_half_width = v; }},
      {malt::Field::prism_length,
       [](Soil&, Tool& t, T v) {
         t.shape = malt::Shape::triangular_prism;
         t.prism_length = v;
       }},
      {malt::Field::body_length, [](Soil&, Tool& t, T v) { t.body_length = v; }},
      {malt::Field::interface_friction, [](Soil&, Tool& t, T v) { t.interface_friction = v; }},
  };
  const T inf = std::numeric_limits<T>::infinity();
  for (const Setter& s : setters) {
    const malt::FieldRange<T> r = malt::field_range<T>(s.field);
    auto result = [&](T v) {
      Soil soil;
      Tool tool;
      s.set(soil, tool, v);
      return malt::Model<T>::validate(soil, tool, malt::Options{});
    };
    const T lo_in = r.lo_open ? std::nextafter(r.lo, inf) : r.lo;
    const T lo_out = r.lo_open ? r.lo : std::nextafter(r.lo, -inf);
    EXPECT_TRUE(result(lo_in).ok()) << malt::field_name(s.field);
    EXPECT_EQ(result(lo_out).status, malt::Status::out_of_range) << malt::field_name(s.field);
    EXPECT_EQ(result(lo_out).field, s.field);
    EXPECT_TRUE(result(r.hi).ok()) << malt::field_name(s.field);
    if (!r.infinity_ok) {
      EXPECT_EQ(result(std::nextafter(r.hi, inf)).status, malt::Status::out_of_range) << malt::field_name(s.field);
      EXPECT_EQ(result(inf).status, malt::Status::not_finite) << malt::field_name(s.field);
    }
    EXPECT_EQ(result(std::numeric_limits<T>::quiet_NaN()).status, malt::Status::not_finite);
  }
}

TEST(Validation, EveryRangeIsTheOneEnforcedInDouble) { check_ranges_are_enforced<double>(); }
TEST(Validation, EveryRangeIsTheOneEnforcedInFloat) { check_ranges_are_enforced<float>(); }

TEST(Validation, LowerBoundsKeepTheUnitWeightAndZStarFinite) {
  // ρ_g ψ g used to reach 0 by underflow (then z* = 0/0); the lower bounds
  // of ρ_g, ψ and g are documented in limits.hpp.
  malt::Soil s;
  s.grain_density = 1e-200;
  EXPECT_EQ(malt::Modeld::validate(s, malt::Intruder{}, malt::Options{}).field, malt::Field::grain_density);
  s = malt::Soil{};
  s.grain_density = malt::limits::grain_density_min;
  s.packing_fraction = malt::limits::packing_fraction_min;
  s.gravity = malt::limits::gravity_min;
  s.cohesion = malt::limits::cohesion_max;
  malt::Modelf m;
  const malt::Soilf sf{static_cast<float>(s.friction_angle), static_cast<float>(s.grain_density),
                       static_cast<float>(s.packing_fraction), static_cast<float>(s.gravity),
                       static_cast<float>(s.cohesion), static_cast<float>(s.grain_friction)};
  ASSERT_TRUE(malt::Modelf::configure(sf, malt::Intruderf{}, malt::Options{}, m).ok());
  EXPECT_TRUE(std::isfinite(m.coefficients().characteristic_depth));
  EXPECT_GT(m.coefficients().characteristic_depth, 0.0f);
}

TEST(Validation, GrainFrictionRangeDependsOnPunchingTable7AndCohesion) {
  malt::Soil s;
  s.cohesion = 2e8;
  s.packing_fraction = 0.6;
  const auto punching = malt::Options::modified(malt::FailureMode::punching);
  const auto r = malt::field_range(malt::Field::grain_friction, s, malt::Intruder{}, punching);
  EXPECT_TRUE(r.depends);
  EXPECT_DOUBLE_EQ(r.lo, 0.6 * 2e8 / 1e9);
  EXPECT_FALSE(r.lo_open);
  EXPECT_STRNE(r.note, "");
  s.grain_friction = r.lo;
  EXPECT_TRUE(malt::Modeld::validate(s, malt::Intruder{}, punching).ok());
  s.grain_friction = std::nextafter(r.lo, 0.0);
  const auto v = malt::Modeld::validate(s, malt::Intruder{}, punching);
  EXPECT_EQ(v.status, malt::Status::inconsistent);  // fine alone, not with C and ψ
  EXPECT_EQ(v.field, malt::Field::grain_friction);
  // General failure or the as_given rule: C' = C, any μ_gg in [0, 10].
  EXPECT_FALSE(malt::field_range(malt::Field::grain_friction, s, malt::Intruder{}, malt::Options{}).depends);
  // A cohesion so small that ψ C / 1e9 rounds to 0 still needs μ_gg > 0.
  s.cohesion = std::numeric_limits<double>::denorm_min();
  const auto tiny = malt::field_range(malt::Field::grain_friction, s, malt::Intruder{}, punching);
  EXPECT_TRUE(tiny.lo_open);
  EXPECT_EQ(tiny.lo, 0.0);
  s.grain_friction = 0;
  EXPECT_EQ(malt::Modeld::validate(s, malt::Intruder{}, punching).status, malt::Status::inconsistent);
  // The prism length is used by the prism only.
  malt::Intruder cone;
  EXPECT_FALSE(malt::field_range(malt::Field::prism_length, s, cone, punching).used);
  cone.prism_length = NAN;
  s.grain_friction = 1;
  EXPECT_TRUE(malt::Modeld::validate(s, cone, punching).ok());
}
