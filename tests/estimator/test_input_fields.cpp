// estimator/fields: every field has one key, the message quotes the
// firmware's range in the user's units, and a value just outside a bound
// never prints as the bound.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fields/input_fields.hpp"

using malt::fields::input_fields;

TEST(InputFields, EveryValidatedFieldHasOneKeyAndEveryKeyIsUnique) {
  std::set<std::string> keys;
  std::set<int> fields;
  for (const auto& f : input_fields()) {
    EXPECT_TRUE(keys.insert(f.key).second) << f.key;
    if (f.field != malt::Field::none) {
      EXPECT_TRUE(fields.insert(static_cast<int>(f.field)).second) << f.key;
    }
    EXPECT_EQ(malt::fields::find_key(f.key), &f);
  }
  for (int f = static_cast<int>(malt::Field::friction_angle); f < static_cast<int>(malt::Field::depth); ++f)
    EXPECT_TRUE(fields.count(f)) << malt::field_name(static_cast<malt::Field>(f));
}

TEST(InputFields, RangesAreQuotedInTheUsersUnits) {
  const malt::Soil s;
  const malt::Intruder t;
  const malt::Options o;
  EXPECT_EQ(malt::fields::allowed(malt::Field::friction_angle, s, t, o), "must be in [0, 60] deg");
  EXPECT_EQ(malt::fields::allowed(malt::Field::tip_half_angle, s, t, o), "must be in [0.5, 89] deg");
  EXPECT_EQ(malt::fields::allowed(malt::Field::base_half_width, s, t, o), "must be in (0, 100] m");
  EXPECT_EQ(malt::fields::allowed(malt::Field::body_length, s, t, o), "must be in [0, inf] m (inf: endless)");
  EXPECT_EQ(malt::fields::allowed(malt::Field::tooth_count, s, t, o), "must be a whole number in [1, 1024]");
  EXPECT_EQ(malt::fields::allowed(malt::Field::accuracy, s, t, o), "must be one of fast, low, standard, high");
}

TEST(InputFields, AValueJustOutsideABoundIsPrintedWithTheDigitsThatShowIt) {
  malt::Soil s;
  s.packing_fraction = std::nextafter(malt::limits::packing_fraction_max, 1.0);
  const malt::ConfigResult r = malt::Modeld::validate(s, malt::Intruder{}, malt::Options{});
  ASSERT_EQ(r.field, malt::Field::packing_fraction);
  const std::string text = malt::fields::rejection(r, s, malt::Intruder{}, malt::Options{});
  EXPECT_EQ(text, "soil.packing_fraction = 0.7405000000000002 is out of range: must be in [0.05, 0.7405]")
      << text;
  EXPECT_EQ(malt::fields::number(0.6, 0.6), "0.6");
  EXPECT_EQ(malt::fields::number(1e-30, 0.6), "1e-30");
}

TEST(InputFields, FlagNames) {
  EXPECT_EQ(malt::fields::flag_names(0), "ok");
  EXPECT_EQ(malt::fields::flag_names(malt::flag_past_tip | malt::flag_beyond_tested), "past_tip+beyond_tested");
  EXPECT_EQ(malt::fields::flag_names(malt::flag_above_surface), "above_surface");
}
