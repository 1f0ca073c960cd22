// Contact law parameters and the per-pair constants of Hertz-Mindlin as
// LIGGGHTS 3.8 defines them (gran model hertz, tangential history; both
// bodies of one material):
//   1/E* = 2(1-ν²)/E,  1/G* = 4(2-ν)(1+ν)/E,  R* = r_i r_j/(r_i+r_j),  m* = m_i m_j/(m_i+m_j)
//   k_n = 4/3 E* √(R* δ)            (F_n = k_n δ, i.e. ∝ δ^{3/2})
//   γ_n = -2 √(5/6) β √(S_n m*),   S_n = 2 E* √(R* δ)
//   k_t = 8 G* √(R* δ),            γ_t = -2 √(5/6) β √(k_t m*)
//   β = ln e / √(ln² e + π²)        (e: restitution coefficient)
// A wall (floor, intruder) is a body of infinite radius and mass: R* = r_i, m* = m_i.
#pragma once
#include <cmath>
#include <cstdint>

namespace malt::sim {

struct Material {
  double youngs_modulus{1e9};  ///< E [Pa]
  double poisson_ratio{0.25};  ///< ν [-]
  double restitution{0.9};     ///< e [-]
  double density{2500};        ///< ρ_g of the grains [kg/m³]
};

/// r* of Eq. 2 (the "effective radius" of the rolling and twisting moments)
/// between two grains; the paper does not define it (docs/simulator.md,
/// "r* of Eq. 2"). At a wall (floor, intruder) r* is the grain's radius r_i
/// in both conventions.
enum class RollingRadius : std::uint8_t {
  reduced,  ///< r* = R* = r_i r_j/(r_i+r_j), Hertz's reduced radius (0.5 mm for 2 mm grains)
  grain,    ///< r* = 2 r_i r_j/(r_i+r_j) = 2 R*, the harmonic mean of the two radii: Jiang et al.
            ///< (2015)'s common radius, the grain radius for equal grains (1.0 mm for 2 mm grains,
            ///< what the paper's sqrt(4 r* g) = 200 mm/s of Sec. 2.1.3 needs)
};
/// RollingRadius by the name a scene gives it ([grains] rolling_radius).
struct RollingRadiusName {
  const char* name;
  RollingRadius value;
};
constexpr RollingRadiusName kRollingRadii[] = {{"reduced", RollingRadius::reduced}, {"grain", RollingRadius::grain}};
inline const char* rolling_radius_name(RollingRadius r) {
  for (const RollingRadiusName& n : kRollingRadii)
    if (n.value == r) return n.name;
  return "?";
}

/// Grain interaction parameters of a bed type (paper Sec. 2.1).
struct GrainInteraction {
  double friction{0.3};         ///< μ_gg, grain-grain (and grain-floor) Coulomb friction [-]
  double rolling_shape{0.0};    ///< χ of Eq. 2 [-]
  double cohesion{0.0};         ///< C of Eq. 3 [Pa]
  double cohesion_range{0.1};   ///< Δx of Eq. 3, tail length as a fraction of r_i + r_j [-]
  double intruder_friction{0.3};  ///< μ_og [-]
  RollingRadius rolling_radius{RollingRadius::reduced};  ///< r* of Eq. 2 between two grains
};

/// Constants of the law that do not depend on the pair.
struct LawConstants {
  double e_star{0};     ///< E* [Pa]
  double g_star{0};     ///< G* [Pa]
  double beta{0};       ///< β [-], negative for e < 1
  double damp_factor{0};  ///< -2 √(5/6) β [-] (0 without damping)
  // γ_n = damp_n √(m* √(R* δ)) and γ_t = damp_t √(m* √(R* δ)): the same
  // γ as above with the pair-independent factors taken out of the root, so
  // a contact takes one square root for both dashpots.
  double damp_n{0};  ///< damp_factor √(2 E*) [√Pa]
  double damp_t{0};  ///< damp_factor √(8 G*) [√Pa]

  void set_damping(double factor) {
    damp_factor = factor;
    damp_n = factor * std::sqrt(2.0 * e_star);
    damp_t = factor * std::sqrt(8.0 * g_star);
  }

  static LawConstants of(const Material& m) {
    LawConstants c;
    const double nu = m.poisson_ratio;
    c.e_star = m.youngs_modulus / (2.0 * (1.0 - nu * nu));
    c.g_star = m.youngs_modulus / (4.0 * (2.0 - nu) * (1.0 + nu));
    const double le = std::log(m.restitution);
    c.beta = m.restitution >= 1.0 ? 0.0 : le / std::sqrt(le * le + M_PI * M_PI);
    c.set_damping(-2.0 * std::sqrt(5.0 / 6.0) * c.beta);
    return c;
  }
};

/// Rayleigh time of the smallest grain: the wave-speed bound on Δt that DEM
/// codes check (T_R = π r √(ρ/G) / (0.1631 ν + 0.8766), G = E / (2(1+ν))).
inline double rayleigh_time(const Material& m, double min_radius) {
  const double g = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return M_PI * min_radius * std::sqrt(m.density / g) / (0.1631 * m.poisson_ratio + 0.8766);
}

}  // namespace malt::sim
