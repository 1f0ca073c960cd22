// The accepted range of every input field, in one place: configure()
// validates against it, and every front end quotes it when it refuses a
// value (the node's TOML with file:line, `malt predict`, the C API's
// malt_field_range), so that one bad value gets one answer everywhere.
// SI units (angles in radians); the bounds are those of malt/limits.hpp.
// In T, so that a float firmware never computes in double.
#pragma once
#include "malt/params.hpp"
#include "malt/status.hpp"

namespace malt {

template <typename T>
struct FieldRange {
  T lo{0};                  ///< smallest accepted value
  T hi{0};                  ///< largest accepted value (+inf where infinity_ok)
  bool lo_open{false};      ///< lo itself is refused: (lo, hi]
  bool infinity_ok{false};  ///< +inf is accepted (an endless body)
  bool integer{false};      ///< whole numbers only (a count or an enum code)
  bool used{true};          ///< false: this configuration ignores the field (l_c of a cone)
  bool depends{false};      ///< the range depends on other fields; `note` says how
  const char* unit{""};     ///< SI unit; "" if dimensionless or a code
  const char* note{""};     ///< why a dependent bound, in words
};

/// The range of `field` on its own: outside it, Status::out_of_range.
template <typename T>
FieldRange<T> field_range(Field field) noexcept;

/// The range of `field` given the other inputs: a value inside the range
/// alone but outside this one is Status::inconsistent. Today only μ_gg
/// depends on others (punching with CohesionRule::table7 and C > 0 needs
/// μ_gg ≥ ψ C / 1e9, so that C' = ψ C / μ_gg ≤ 1e9 Pa); prism_length is
/// unused unless the shape has a length.
template <typename T>
FieldRange<T> field_range(Field field, const SoilT<T>& soil, const IntruderT<T>& intruder,
                          const Options& options) noexcept;

/// Whether `value` lies in `range` (NaN never does; hi is +inf where
/// infinity_ok), compared as configure() compares.
template <typename T>
constexpr bool in_range(T value, const FieldRange<T>& range) noexcept {
  const bool above = range.lo_open ? value > range.lo : value >= range.lo;
  return above && value <= range.hi;
}

}  // namespace malt
