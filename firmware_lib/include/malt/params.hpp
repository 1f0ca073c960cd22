// Inputs of the extended MALT model: soil, intruder and model options.
// Plain structs with defaults and a unit on every field. SI units throughout.
// Defaults are the paper's type C bed and its 30° cone (Table 1, Table 2).
#pragma once
#include <cstdint>
#include <limits>

#include "malt/shape.hpp"

namespace malt {

/// Soil failure mode (Table 7). The mode is a model input: the paper assigns
/// punching to φ = 17.3°, 25.0° and general failure to 35.6°, 38.6°.
enum class FailureMode : std::uint8_t {
  general = 0,   ///< Eq. 7-8, slip lines reach the free surface
  punching = 1,  ///< Eq. 14, failure confined around the intruder
};

/// How the bulk cohesive stress C' of Eq. 4 follows from the soil's C. The
/// two rules differ in punching only (general failure: C' = C in both).
/// Default table7: C is read as the DEM's interparticle cohesion parameter,
/// as in the paper's modified model, its simulator and its run headers. A
/// measured bulk cohesion (shear box, triaxial) is already C': use as_given.
/// docs/model.md, "Which cohesion rule".
enum class CohesionRule : std::uint8_t {
  as_given = 0,  ///< C' = C: C is already a bulk stress (paper's unmodified model)
  table7 = 1,    ///< C' = C (general), C' = ψ C / μ_gg (punching): C is the DEM parameter
};

/// Accuracy of the coefficient integrals of Eq. 7-8 (set-up cost only; the
/// per-tick force() cost is the same for all). Errors and set-up times are
/// measured in docs/accuracy.md. The default is `fast`: it is both the
/// quickest and, in float and in double, more accurate than `low` and
/// `standard`; its fit spans the whole accepted φ range [0, 60°].
enum class Accuracy : std::uint8_t {
  fast = 0,      ///< Chebyshev polynomial over φ (no quadrature) (default)
  low = 1,       ///< Gauss-Legendre 8 x 8
  standard = 2,  ///< Gauss-Legendre 12 x 12
  high = 3,      ///< Gauss-Legendre 20 x 20: the only setting better than fast, in double only
};

/// The name of each option value in files and on command lines, in enum
/// order (the node's TOML, `malt predict`, docs).
template <typename E>
struct EnumName {
  E value;
  const char* name;
};
inline constexpr EnumName<FailureMode> kFailureModes[] = {{FailureMode::general, "general"},
                                                          {FailureMode::punching, "punching"}};
inline constexpr EnumName<CohesionRule> kCohesionRules[] = {{CohesionRule::as_given, "as_given"},
                                                            {CohesionRule::table7, "table7"}};
inline constexpr EnumName<Accuracy> kAccuracies[] = {
    {Accuracy::fast, "fast"}, {Accuracy::low, "low"}, {Accuracy::standard, "standard"}, {Accuracy::high, "high"}};

template <typename T>
struct SoilT {
  T friction_angle{T(0.62133721)};  ///< φ, angle of repose = internal friction angle [rad] (35.6°)
  T grain_density{T(2500)};         ///< ρ_g, density of one grain [kg/m³]
  T packing_fraction{T(0.6)};       ///< ψ, solid volume fraction of the bed [-]
  T gravity{T(9.8)};                ///< g [m/s²] (Moon 1.62, Mars 3.71)
  T cohesion{T(0)};                 ///< C, cohesive stress [Pa] (see CohesionRule)
  T grain_friction{T(0.8)};         ///< μ_gg, grain-grain sliding friction [-] (punching C')
};

template <typename T>
struct IntruderT {
  Shape shape{Shape::cone};         ///< one of kShapes (malt/shape.hpp)
  T tip_half_angle{T(0.52359878)};  ///< Θ, from the vertical axis [rad] (30°)
  T base_half_width{T(0.0286)};     ///< R (cone) or l (SP, TP) at the top of the tip [m]
  T prism_length{T(0.05)};          ///< l_c, TP only [m]
  /// Length of the constant-section body above the tip [m]; infinity for a
  /// rod or tooth that is longer than any depth reached.
  T body_length{std::numeric_limits<T>::infinity()};
  T interface_friction{T(0.3)};     ///< μ_og, intruder-grain friction [-]
  std::uint16_t tooth_count{1};     ///< N identical, non-interacting teeth [-]
};

struct Options {
  FailureMode failure_mode{FailureMode::general};
  CohesionRule cohesion_rule{CohesionRule::table7};
  bool interface_friction{true};  ///< apply Eq. 15 (the paper's modification)
  Accuracy accuracy{Accuracy::fast};

  /// The paper's unmodified model (Table 4): general failure, C' = C, no Eq. 15.
  static constexpr Options unmodified() noexcept {
    Options o;
    o.cohesion_rule = CohesionRule::as_given;
    o.interface_friction = false;
    return o;
  }
  /// The paper's modified model (Table 7) for a given failure mode.
  static constexpr Options modified(FailureMode mode) noexcept {
    Options o;
    o.failure_mode = mode;
    return o;
  }
};

using Soil = SoilT<double>;
using Intruder = IntruderT<double>;
using Soilf = SoilT<float>;
using Intruderf = IntruderT<float>;

}  // namespace malt
