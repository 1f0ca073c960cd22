// The documented input domain. configure() rejects anything outside it with
// Status::out_of_range naming the field; docs/model.md explains each bound.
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
constexpr double packing_fraction_max = 0.7405;  ///< densest sphere packing
constexpr unsigned tooth_count_max = 1024;

}  // namespace malt::limits
