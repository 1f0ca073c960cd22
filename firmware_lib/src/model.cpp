// Model<T>: configure() assembles Eq. 4's two gains from Eq. 7-15 and the
// geometry; force() evaluates Eq. 4.
#include "malt/model.hpp"

#include <cmath>

namespace malt {

template <typename T>
ConfigResult Model<T>::configure(const SoilT<T>& soil, const IntruderT<T>& intruder,
                                 const Options& options, Model& out) noexcept {
  const ConfigResult r = validate(soil, intruder, options);
  if (!r.ok()) return r;

  Model m;
  Coefficients<T>& c = m.coefficients_;
  const T phi = soil.friction_angle;
  c.failure = options.failure_mode == FailureMode::punching ? punching_factors(phi)  // Eq. 14
                                                            : general_failure_factors(phi, options.accuracy);  // Eq. 7-8
  if (options.interface_friction) {  // Eq. 15 on both factors
    c.friction_factor = interface_friction_factor(intruder.interface_friction, phi, &c.n, &c.n_clamped);
  }
  c.K_phi = c.friction_factor * c.failure.K_phi;
  c.K_c = c.friction_factor * c.failure.K_c;
  c.stagnant_angle = stagnant_zone_angle(phi);
  c.tip_correction = tip_correction(intruder.tip_half_angle, phi);  // Eq. 9
  // Table 7: C' = ψ C / μ_gg for punching, C' = C for general failure.
  // validate() bounds μ_gg so that C' ≤ limits::cohesion_max (finite).
  const bool punching_rule =
      options.cohesion_rule == CohesionRule::table7 && options.failure_mode == FailureMode::punching;
  c.bulk_cohesion = (punching_rule && soil.cohesion > T(0))
                        ? soil.packing_fraction * soil.cohesion / soil.grain_friction
                        : soil.cohesion;

  const T unit_weight = soil.grain_density * soil.packing_fraction * soil.gravity;  // ρ_g ψ g [N/m³]
  const T friction_gain = c.tip_correction * c.K_phi * unit_weight;
  const T cohesion_gain = c.K_c * c.bulk_cohesion;
  // Eq. 11: z* = (m + 1) K_c C' / (f K_φ ρ_g ψ g) with S = a z^m (3 for cone and
  // SP, 2 for TP): where V = S z / (m + 1) makes the two terms of Eq. 4 equal.
  m.geometry_.configure(intruder);
  const T order = static_cast<T>(m.geometry_.section_exponent() + 1);
  c.characteristic_depth = order * cohesion_gain / friction_gain;
  const T teeth = static_cast<T>(intruder.tooth_count);
  m.tip_gain_ = teeth * friction_gain;
  m.body_gain_ = teeth * c.K_phi * unit_weight;
  m.area_gain_ = teeth * cohesion_gain;
  m.tooth_count_ = intruder.tooth_count;
  m.configured_ = true;
  out = m;
  return r;
}

template <typename T>
ForceResult<T> Model<T>::force(T z) const noexcept {
  ForceResult<T> out;
  if (!configured_) {
    out.status = Status::not_configured;
    return out;
  }
  if (!std::isfinite(z)) {
    out.status = Status::not_finite;
    return out;
  }
  if (!(std::fabs(z) <= depth_limit)) {
    out.status = Status::out_of_range;
    return out;
  }
  const Section<T> s = geometry_.at(z);
  // Eq. 4, first term: f(Θ) V_p for the tip (Eq. 9's stagnant zone in front
  // of it), extended past the tip by the body's S(h) (z - h) without f.
  out.friction = tip_gain_ * s.tip_volume + body_gain_ * s.body_volume;
  out.cohesion = area_gain_ * s.area;  // Eq. 4, second term
  out.force = out.friction + out.cohesion;
  out.slope = tip_gain_ * s.tip_rate + body_gain_ * s.body_rate + area_gain_ * s.area_slope;
  out.flags = s.flags;
  return out;
}

template <typename T>
Status Model<T>::force_batch(const T* depths, ForceResult<T>* results, std::size_t count) const noexcept {
  if (count > 0 && (depths == nullptr || results == nullptr)) return Status::inconsistent;
  Status worst = Status::ok;
  for (std::size_t i = 0; i < count; ++i) {
    results[i] = force(depths[i]);
    if (static_cast<std::uint8_t>(results[i].status) > static_cast<std::uint8_t>(worst)) worst = results[i].status;
  }
  return worst;
}

template class Model<float>;
template class Model<double>;

}  // namespace malt
