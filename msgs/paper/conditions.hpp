// The paper's simulation conditions (Table 1, Table 2, Table 7) as model
// inputs and as DEM parameters, so the CLI, the validator and the
// simulator's study runner name a condition the same way: type A-D, dry or
// cohesive, shape, tip angle, interface friction. In msgs/ because both
// estimator/ and sim/ use it and sim/ may not link estimator/.
#pragma once
#include <optional>
#include <string>

#include "malt/malt.hpp"

namespace malt::paper {

struct Condition {
  char type{'C'};                    ///< bed type A, B, C or D
  bool cohesive{false};              ///< C = 100/200/800/1000 Pa (C/μ_gg = 1000 Pa)
  Shape shape{Shape::cone};
  double tip_half_angle_deg{30.0};   ///< Θ [deg], one of 15, 30, 45, 60, 75 in the paper
  double interface_friction{0.3};    ///< μ_og [-]
};

/// One column of Table 1: the DEM parameters of a bed type.
struct BedType {
  char type;
  double phi_deg;         ///< angle of repose φ [deg]
  double grain_friction;  ///< μ_gg [-]
  double rolling_shape;   ///< χ of Eq. 2 [-]
  double cohesion;        ///< C of the cohesive condition [Pa] (C / μ_gg = 1000 Pa); dry: 0
};
/// Table 1's column of a type; nullptr for an unknown type.
const BedType* bed_type(char type);

/// Table 1 bed of a type (φ, μ_gg, C); std::nullopt for an unknown type.
std::optional<Soil> soil_for(char type, bool cohesive);
/// Table 2 intruder for a shape and tip angle (other angles: nearest row's size).
Intruder intruder_for(Shape shape, double tip_half_angle_deg, double interface_friction);
/// Table 7 failure mode the paper assigns to a type (punching for A, B).
FailureMode failure_mode_for(char type);
/// Options of the paper's modified model (Table 7) or the unmodified one (Table 4).
Options options_for(char type, bool modified);

/// The paper's label of a shape ("cone", "sp", "tp": malt::kShapes), "unknown" outside the table.
const char* shape_name(Shape shape);
/// A label such as "C-cohesive-cone-30deg-mu0.3".
std::string label(const Condition& c);

}  // namespace malt::paper
