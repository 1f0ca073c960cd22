// The extended MALT estimator: configure once, then force(z) per control tick.
//
//   malt::Model<float> model;
//   malt::ConfigResult r = malt::Model<float>::configure(soil, intruder, options, model);
//   if (!r.ok()) { /* r.status, malt::field_name(r.field) */ }
//   malt::ForceResult<float> f = model.force(depth);   // every tick
//
// configure() does the costly slip-line quadrature (Eq. 7-8); force() is a
// few multiplications (Eq. 4). No heap, no exceptions, no RTTI, no blocking;
// const methods keep no state, so one model may serve many threads.
#pragma once
#include <cstddef>
#include <cstdint>

#include "malt/coefficients.hpp"
#include "malt/geometry.hpp"
#include "malt/limits.hpp"
#include "malt/params.hpp"
#include "malt/status.hpp"

namespace malt {

/// Everything configure() derived, for display and for checks.
template <typename T>
struct Coefficients {
  BearingFactors<T> failure{};  ///< K_φ, K_c of the failure mode (Eq. 7 or 14)
  T friction_factor{T(1)};      ///< Eq. 15 factor n + (1 - n²)/2 (1 if not applied) [-]
  T n{T(1)};                    ///< μ_og / tan φ clamped to [0, 1] [-]
  bool n_clamped{false};        ///< μ_og exceeded tan φ (Eq. 15 saturated)
  T K_phi{};                    ///< K_φ as used in Eq. 4 (after Eq. 15) [-]
  T K_c{};                      ///< K_c as used in Eq. 4 (after Eq. 15) [-]
  T tip_correction{T(1)};       ///< f(Θ), Eq. 9 [-]
  T stagnant_angle{};           ///< β = π/4 - φ/2 [rad]
  T bulk_cohesion{};            ///< C' of Table 7 [Pa]
  T characteristic_depth{};     ///< z*, Eq. 11: friction and cohesion terms equal [m]
};

/// One evaluation of Eq. 4 (already multiplied by the tooth count).
template <typename T>
struct ForceResult {
  T force{};     ///< F_p [N]
  T friction{};  ///< K_φ ρ_g ψ g (f V_tip + V_body) [N] (f V_p within the tip)
  T cohesion{};  ///< K_c C' S_p [N]
  T slope{};     ///< dF_p/dz [N/m]
  Status status{Status::ok};
  std::uint8_t flags{0};  ///< ForceFlag bits
};

template <typename T>
class Model {
 public:
  /// Depths beyond this magnitude are rejected (keeps float results finite).
  static constexpr T depth_limit = T(limits::depth_max);  ///< [m]

  /// Checks every field; ok or the first bad field. Does no quadrature.
  static ConfigResult validate(const SoilT<T>& soil, const IntruderT<T>& intruder,
                               const Options& options) noexcept;

  /// Validates and configures `out`. On failure `out` is left untouched, so
  /// a running model keeps its last good configuration.
  static ConfigResult configure(const SoilT<T>& soil, const IntruderT<T>& intruder,
                                const Options& options, Model& out) noexcept;

  /// Eq. 4 at depth z [m] below the initial free surface (z < 0: above it,
  /// F = 0). Past the tip height h the body adds K_φ ρ_g ψ g S(h) (z - h)
  /// without f(Θ) (docs/model.md, "Past the tip"). NaN, Inf or
  /// |z| > depth_limit: an error status and zeros.
  ForceResult<T> force(T z) const noexcept;

  /// force() over `count` depths. Returns the most severe status met
  /// (Status::ok if all were ok); each result carries its own status.
  Status force_batch(const T* depths, ForceResult<T>* results, std::size_t count) const noexcept;

  bool configured() const noexcept { return configured_; }
  const Coefficients<T>& coefficients() const noexcept { return coefficients_; }
  const Geometry<T>& geometry() const noexcept { return geometry_; }
  std::uint16_t tooth_count() const noexcept { return tooth_count_; }

 private:
  Coefficients<T> coefficients_{};
  Geometry<T> geometry_{};
  T tip_gain_{};   // N f K_φ ρ_g ψ g [N/m³]: the tip with its stagnant zone
  T body_gain_{};  // N K_φ ρ_g ψ g [N/m³]: the body above the tip, no stagnant zone
  T area_gain_{};  // N K_c C' [N/m²] = [Pa]
  std::uint16_t tooth_count_{0};
  bool configured_{false};
};

using Modeld = Model<double>;
using Modelf = Model<float>;

extern template class Model<float>;
extern template class Model<double>;

}  // namespace malt
