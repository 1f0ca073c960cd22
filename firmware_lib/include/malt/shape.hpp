// The intruder shapes of Table 2, described once: the name files use, the
// paper's short label, and the horizontal section of the tip (Eq. 6),
//   S_p(z) = a z^m,  a = k tan^m Θ  (times l_c where the shape has a length),
// from which everything else follows for every shape alike:
//   tip height       h = l / tan Θ                      (Table 2)
//   volume           V_p(z) = S_p(z) z / (m + 1)        (Eq. 5, dV/dz = S)
//   order of Eq. 11  z* = (m + 1) K_c C' / (f K_φ ρ_g ψ g)
// The model (Geometry), the validator, the parsers of the node's
// configuration, the scene files and the CLI read this table; the DEM
// surface (sim/geometry) takes its Shape and h from here, and its section is
// tested against Geometry's for every row.
// Adding a shape: DEVELOPERS.md, "Adding an intruder shape".
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace malt {

enum class Shape : std::uint8_t {
  cone = 0,              ///< circular cone, base radius R
  square_pyramid = 1,    ///< square pyramid (SP), half base width l
  triangular_prism = 2,  ///< triangular prism (TP), half width l, length l_c
};

struct ShapeInfo {
  Shape shape;
  const char* name;           ///< in configuration and scene files, e.g. "square_pyramid"
  const char* label;          ///< the paper's short name, in run labels and `malt predict`: "sp"
  int section_exponent;       ///< m in S_p = a z^m over the tip [-]
  double section_factor;      ///< k in a = k tan^m Θ [-]
  bool uses_prism_length;     ///< a also scales with l_c (the prism's length along y)
};

/// One row per Shape, in enum order (checked below).
inline constexpr ShapeInfo kShapes[] = {
    {Shape::cone, "cone", "cone", 2, 3.14159265358979323846, false},  // S = π (z tan Θ)²
    {Shape::square_pyramid, "square_pyramid", "sp", 2, 4.0, false},   // S = (2 z tan Θ)²
    {Shape::triangular_prism, "triangular_prism", "tp", 1, 2.0, true},  // S = 2 z tan Θ l_c
};
inline constexpr std::size_t shape_count = sizeof kShapes / sizeof kShapes[0];

namespace detail {
constexpr bool shapes_in_enum_order() noexcept {
  for (std::size_t i = 0; i < shape_count; ++i)
    if (static_cast<std::size_t>(kShapes[i].shape) != i) return false;
  return true;
}
}  // namespace detail
static_assert(detail::shapes_in_enum_order(), "kShapes[i].shape must be Shape(i)");

/// False for a value from outside (a C caller, a CAN frame, a run header).
constexpr bool is_known(Shape s) noexcept { return static_cast<std::size_t>(s) < shape_count; }

/// The row of a known shape (an unknown value reads as the cone: validate first).
constexpr const ShapeInfo& describe(Shape s) noexcept {
  return kShapes[is_known(s) ? static_cast<std::size_t>(s) : 0U];
}

/// The row whose name or label is `text`; nullptr if none.
constexpr const ShapeInfo* find_shape(std::string_view text) noexcept {
  for (const ShapeInfo& s : kShapes)
    if (text == s.name || text == s.label) return &s;
  return nullptr;
}

/// h = l / tan Θ: height of the tip whose top half width is l (Table 2) [m].
template <typename T>
T tip_height(T base_half_width, T tip_half_angle) noexcept {
  return base_half_width / std::tan(tip_half_angle);
}

}  // namespace malt
