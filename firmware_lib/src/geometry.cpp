#include "malt/geometry.hpp"

#include <cmath>

#include "malt/limits.hpp"
#include "malt/status.hpp"

namespace malt {

namespace {
// a z^m as (a z) z ... (m factors of z, left to right).
template <typename T>
T times_power(T a, T z, int m) noexcept {
  for (int k = 0; k < m; ++k) a *= z;
  return a;
}
}  // namespace

template <typename T>
void Geometry<T>::configure(const IntruderT<T>& intruder) noexcept {
  const ShapeInfo& shape = describe(intruder.shape);
  T a = static_cast<T>(shape.section_factor);
  if (shape.uses_prism_length) a *= intruder.prism_length;
  exponent_ = shape.section_exponent;
  coefficient_ = times_power(a, std::tan(intruder.tip_half_angle), exponent_);
  tip_height_ = malt::tip_height(intruder.base_half_width, intruder.tip_half_angle);
  total_length_ = tip_height_ + intruder.body_length;  // +inf for an endless body
  // The width across the base is 2 l (the narrow side for the prism).
  tested_depth_ = tip_height_ + static_cast<T>(limits::tested_widths_past_tip) * T(2) * intruder.base_half_width;
  base_area_ = times_power(coefficient_, tip_height_, exponent_);
  tip_volume_ = base_area_ * tip_height_ / static_cast<T>(exponent_ + 1);
}

template <typename T>
Section<T> Geometry<T>::at(T z) const noexcept {
  Section<T> s;
  if (z <= T(0)) {
    if (z < T(0)) s.flags = flag_above_surface;
    return s;  // nothing in the bed; dS/dz from above the surface is 0
  }
  if (z > tested_depth_) s.flags = flag_beyond_tested;
  if (z <= tip_height_) {  // Eq. 5-6
    s.area = times_power(coefficient_, z, exponent_);
    s.tip_volume = s.area * z / static_cast<T>(exponent_ + 1);
    s.volume = s.tip_volume;
    s.tip_rate = s.area;
    s.area_slope = exponent_ == 0 ? T(0) : times_power(static_cast<T>(exponent_) * coefficient_, z, exponent_ - 1);
    return s;
  }
  s.flags = static_cast<std::uint8_t>(s.flags | flag_past_tip);
  T depth = z;
  s.body_rate = base_area_;
  if (z > total_length_) {  // the machine, not the tool, would be in the bed
    s.flags = static_cast<std::uint8_t>(s.flags | flag_past_body);
    depth = total_length_;
    s.body_rate = T(0);
  }
  s.area = base_area_;
  s.tip_volume = tip_volume_;
  s.body_volume = base_area_ * (depth - tip_height_);
  s.volume = s.tip_volume + s.body_volume;
  return s;
}

template class Geometry<float>;
template class Geometry<double>;

}  // namespace malt
