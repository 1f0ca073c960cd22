// The model's input fields as people name them: one key per field of
// malt::Soil, malt::Intruder and malt::Options (the node's TOML key, and the
// `malt predict` option "--" + key), its unit, and the one message a
// refused value gets. The node's configuration and `malt predict` both
// validate through malt::Model::validate and word its answer here, so the
// same bad value gets the same error from both (the C API returns the same
// status and field, and malt_field_range gives the same range).
//
//   soil.grain_density = -1 is out of range: must be in [1, 30000] kg/m^3
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "malt/malt.hpp"

namespace malt::fields {

enum class Kind : std::uint8_t { real, count, choice, flag };

struct InputField {
  Field field;         ///< Field::none for model.interface_friction (a switch, never refused)
  const char* key;     ///< "soil.friction_angle_deg": TOML key, and `malt predict --soil.friction_angle_deg`
  Kind kind;
  double per_si;       ///< user units per SI unit: 180/π for angles in degrees, else 1
  const char* unit;    ///< the user's unit ("deg", "kg/m^3"; "" if none)
  const char* what;    ///< symbol and meaning, for help texts
};

/// Every field a file or a command line may set, in the C structs' order.
const std::vector<InputField>& input_fields();
/// The row of `field` (nullptr for Field::none or a per-call field).
const InputField* find_field(Field field);
const InputField* find_key(const std::string& key);

/// The names a choice field takes ("cone", "square_pyramid", ...).
std::vector<std::string> choice_names(Field field);
/// Sets a choice field by name; false if the name is not one of choice_names.
bool set_choice(Field field, const std::string& name, Intruder& intruder, Options& options);
/// The current value's name, or its code in decimal if it has none.
std::string choice_name(Field field, const Intruder& intruder, const Options& options);

/// A real or count field, in the user's unit (degrees for angles).
double user_value(Field field, const Soil& soil, const Intruder& intruder);
/// Sets a real field from a value in the user's unit.
void set_user_value(Field field, double value, Soil& soil, Intruder& intruder);

/// A number as short as it can be and still tell `value` from `other`
/// (so a value just outside a bound never prints as the bound).
std::string number(double value, double other);

/// "must be in [0, 60] deg", "must be a whole number in [1, 1024]", "must be
/// one of cone, square_pyramid, triangular_prism", with the reason of a
/// bound that depends on other fields.
std::string allowed(Field field, const Soil& soil, const Intruder& intruder, const Options& options);

/// The one message for a value the model refused, without a location:
/// "<key> = <value> is <status>: <allowed>". `key` defaults to the field's
/// key; `written` replaces the value when it could not be stored as given
/// (a tooth count of 70000).
std::string rejection(const ConfigResult& result, const Soil& soil, const Intruder& intruder, const Options& options,
                      const std::string& key = "", const std::string& written = "");

/// The ForceFlag bits by name, "+" between them ("past_tip+beyond_tested"); "ok" for none.
std::string flag_names(std::uint8_t flags);

}  // namespace malt::fields
