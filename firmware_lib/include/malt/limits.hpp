// The documented input domain. configure() rejects anything outside it with
// Status::out_of_range naming the field; malt/field_range.hpp turns these
// numbers into the range every front end quotes; docs/model.md explains
// each bound. SI units.
#pragma once

namespace malt::limits {

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180.0;

/// φ in [0, 60°]. Above 60° the stagnant-zone angle β = 45° - φ/2 falls below
/// 15°, K_φ exceeds 1e4 and no natural granular bed is that steep.
constexpr double friction_angle_max = 60.0 * deg;
/// Θ in [0.5°, 89°]. Θ = 90° is a flat punch: Eq. 9 diverges (tan Θ → ∞),
/// so it is outside the model and rejected. Below 0.5° the tip height
/// l / tan Θ outgrows any tool (a needle of 0.5° is 115 widths long).
constexpr double tip_half_angle_min = 0.5 * deg;
constexpr double tip_half_angle_max = 89.0 * deg;

/// ρ_g in [1, 3e4] kg/m³: from expanded-polystyrene beads (about 15) to
/// beyond osmium (22,600). The lower bounds of ρ_g, ψ and g keep the unit
/// weight ρ_g ψ g ≥ 5e-8 N/m³, so that z* of Eq. 11 (a division by it)
/// stays finite in float; the upper bounds keep Eq. 4 finite in float.
constexpr double grain_density_min = 1.0;
constexpr double grain_density_max = 3e4;
/// ψ in [0.05, 0.7405]: from fluffy cohesive aggregates to the densest
/// sphere packing.
constexpr double packing_fraction_min = 0.05;
constexpr double packing_fraction_max = 0.7405;
/// g in [1e-6, 2000] m/s²: a metre-sized asteroid to a geotechnical centrifuge.
constexpr double gravity_min = 1e-6;
constexpr double gravity_max = 2e3;
/// C in [0, 1e9] Pa (up to rock strength). The same bound holds for the
/// bulk cohesion C' the model uses: with punching and CohesionRule::table7,
/// C' = ψ C / μ_gg, so μ_gg must be at least ψ C / 1e9 (it made C' overflow
/// to Inf for tiny μ_gg before).
constexpr double cohesion_max = 1e9;
constexpr double grain_friction_max = 10.0;
constexpr double base_half_width_max = 100.0;  ///< l [m]
constexpr double prism_length_max = 1000.0;    ///< l_c [m]
constexpr double interface_friction_max = 10.0;
constexpr unsigned tooth_count_max = 1024;
/// |z| per force() call [m]; beyond it Status::out_of_range.
constexpr double depth_max = 1000.0;

/// Past burial the force is an extrapolation of ours (the paper's runs end
/// at z = h): force() sets flag_beyond_tested once the tip is more than this
/// many intruder widths (2 l) below full burial, z > h + 3 · 2 l. Deeper, a
/// shallow failure mechanism (slip lines reaching the free surface, Eq. 7-8)
/// is no longer what a buried body meets; docs/model.md, "Past the tip".
constexpr double tested_widths_past_tip = 3.0;

}  // namespace malt::limits
