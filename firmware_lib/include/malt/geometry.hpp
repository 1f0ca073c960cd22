// Penetrated volume V_p(z) and horizontal section S_p(z) of an intruder
// (Eq. 5-6), extended past the tip by a body of constant section.
//
// Tip, depth z in [0, h]: S = a z^m, V = S z / (m + 1), with h, a and m from
// the shape's row in malt/shape.hpp (cone m = 2, a = π tan²Θ; square pyramid
// m = 2, a = 4 tan²Θ; triangular prism m = 1, a = 2 l_c tan Θ). Eq. 5
// erratum: the paper prints (4/3)π z³ tan²Θ for the pyramid; it is (4/3) z³ tan²Θ.
// Body, z in (h, h + body_length]: S = S(h), and the volume is kept in two
// parts, the tip's V(h) and the body's S(h) (z - h), because Eq. 4's f(Θ)
// belongs to the tip's stagnant zone only (docs/model.md, "Past the tip").
// Past the whole intruder the values are held at full burial (flagged).
#pragma once
#include <cstdint>

#include "malt/params.hpp"

namespace malt {

template <typename T>
struct Section {
  T tip_volume{};   ///< V_p of the tip in the bed, V(min(z, h)) [m³]
  T body_volume{};  ///< V_p of the body in the bed, S(h) (z - h) past the tip [m³]
  T volume{};       ///< V_p = tip_volume + body_volume [m³]
  T area{};         ///< S_p [m²]
  T tip_rate{};     ///< d(tip_volume)/dz: S in the tip, else 0 [m²]
  T body_rate{};    ///< d(body_volume)/dz: S(h) along the body, else 0 [m²]
  T area_slope{};   ///< dS_p/dz [m] (left derivative at the tip height)
  std::uint8_t flags{0};  ///< ForceFlag bits
};

template <typename T>
class Geometry {
 public:
  /// Expects a validated intruder (see Model::configure).
  void configure(const IntruderT<T>& intruder) noexcept;
  /// Expects a finite z.
  Section<T> at(T z) const noexcept;

  T tip_height() const noexcept { return tip_height_; }       ///< h [m]
  T total_length() const noexcept { return total_length_; }   ///< h + body [m]
  /// Deepest z inside the tested range: h + 3 widths (limits::tested_widths_past_tip) [m]
  T tested_depth() const noexcept { return tested_depth_; }
  T base_area() const noexcept { return base_area_; }          ///< S_p(h) [m²]
  T tip_volume() const noexcept { return tip_volume_; }        ///< V_p(h) [m³]
  int section_exponent() const noexcept { return exponent_; }  ///< m in S = a z^m [-]
  bool linear_section() const noexcept { return exponent_ == 1; }

 private:
  T coefficient_{};   // a in S = a z^m
  int exponent_{2};   // m
  T tip_height_{};
  T total_length_{};
  T tested_depth_{};
  T base_area_{};
  T tip_volume_{};
};

}  // namespace malt
