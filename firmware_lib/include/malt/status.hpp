// Status codes and the names of the input fields they can blame.
// Every failure in firmware_lib is a returned value: no exceptions, no errno.
#pragma once
#include <cstdint>

namespace malt {

/// Outcome of configure() or force(). ok and the informational codes below
/// `first_error` leave a usable result; everything from `first_error` up is a
/// rejection and the outputs hold zeros (never NaN).
enum class Status : std::uint8_t {
  ok = 0,
  // --- errors ---
  first_error = 16,
  not_finite = first_error,  ///< a NaN or Inf input
  out_of_range,              ///< finite but outside the documented domain
  inconsistent,              ///< fields that are fine alone but not together
  not_configured,            ///< force() on a model that never configured
};

/// Which input field a Status blames (Field::none when none applies).
enum class Field : std::uint8_t {
  none = 0,
  // soil
  friction_angle,
  grain_density,
  packing_fraction,
  gravity,
  cohesion,
  grain_friction,
  // intruder
  shape,
  tip_half_angle,
  base_half_width,
  prism_length,
  body_length,
  interface_friction,
  tooth_count,
  // options
  failure_mode,
  cohesion_rule,
  accuracy,
  // per-call
  depth,
};

/// Informational flags of one force() evaluation (bit mask).
enum ForceFlag : std::uint8_t {
  flag_none = 0,
  flag_above_surface = 1U << 0,  ///< z < 0: the tool is not in the bed, F = 0
  flag_past_tip = 1U << 1,       ///< z > tip height h: the body is in the bed (our extension)
  flag_past_body = 1U << 2,      ///< z > total length: held at full burial
  /// z > h + 3 · 2 l (limits::tested_widths_past_tip): far past the paper's
  /// runs, which end at full burial; the force is an extrapolation.
  flag_beyond_tested = 1U << 3,
};

/// Result of configure(): a status and the field it names.
struct ConfigResult {
  Status status{Status::ok};
  Field field{Field::none};
  constexpr bool ok() const noexcept { return status == Status::ok; }
};

constexpr bool is_error(Status s) noexcept {
  return static_cast<std::uint8_t>(s) >= static_cast<std::uint8_t>(Status::first_error);
}

/// Stable, static, human-readable names (never null).
const char* status_name(Status s) noexcept;
const char* field_name(Field f) noexcept;

}  // namespace malt
