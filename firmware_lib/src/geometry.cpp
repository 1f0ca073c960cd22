#include "malt/geometry.hpp"

#include <cmath>

#include "malt/status.hpp"
#include "math_util.hpp"

namespace malt {

template <typename T>
void Geometry<T>::configure(const IntruderT<T>& intruder) noexcept {
  const T tan_theta = std::tan(intruder.tip_half_angle);
  switch (intruder.shape) {
    case Shape::square_pyramid:
      coefficient_ = T(4) * tan_theta * tan_theta;
      exponent_ = 2;
      break;
    case Shape::triangular_prism:
      coefficient_ = T(2) * intruder.prism_length * tan_theta;
      exponent_ = 1;
      break;
    case Shape::cone:
    default:
      coefficient_ = detail::pi_v<T> * tan_theta * tan_theta;
      exponent_ = 2;
      break;
  }
  tip_height_ = intruder.base_half_width / tan_theta;
  total_length_ = tip_height_ + intruder.body_length;  // +inf for an endless body
  const T h = tip_height_;
  base_area_ = exponent_ == 2 ? coefficient_ * h * h : coefficient_ * h;
  tip_volume_ = exponent_ == 2 ? base_area_ * h / T(3) : base_area_ * h / T(2);
}

template <typename T>
Section<T> Geometry<T>::at(T z) const noexcept {
  Section<T> s;
  if (z <= T(0)) {
    if (z < T(0)) s.flags = flag_above_surface;
    return s;  // nothing in the bed; dS/dz from above the surface is 0
  }
  if (z <= tip_height_) {  // Eq. 5-6
    if (exponent_ == 2) {
      s.area = coefficient_ * z * z;
      s.volume = s.area * z / T(3);
      s.area_slope = T(2) * coefficient_ * z;
    } else {
      s.area = coefficient_ * z;
      s.volume = s.area * z / T(2);
      s.area_slope = coefficient_;
    }
    return s;
  }
  s.flags = flag_past_tip;
  T depth = z;
  if (z > total_length_) {
    s.flags = static_cast<std::uint8_t>(s.flags | flag_past_body);
    depth = total_length_;
  }
  s.area = base_area_;
  s.volume = tip_volume_ + base_area_ * (depth - tip_height_);
  s.area_slope = T(0);
  return s;
}

template class Geometry<float>;
template class Geometry<double>;

}  // namespace malt
