// General failure or punching from the shear strain-rate field (Sec. 3.1,
// Fig. 5): in general failure the high-γ̇ region forms a band from the
// intruder to the free surface; in punching it stays around the intruder.
//
// The rule (a choice, documented in docs/simulator.md; the paper states the
// finding, not a rule, and Sec. 3.2 notes the boundary also depends on ψ):
//  1. A cell is "high" when γ̇ >= threshold (NaN: not high).
//  2. The region is the 8-connected set of high cells reached from the
//     high cells next to the intruder: |x − axis| <= half_width + 2 cells
//     and z >= tip_z − 2 cells.
//  3. A column's free surface is its topmost cell holding grains. The region
//     "reaches the surface" in a column when it holds that cell or the one
//     below it.
//  4. General failure when the region reaches the surface in a column whose
//     centre is at least half_width + reach × (2 half_width) from the axis,
//     that is, a band beyond the intruder measured against its width;
//     otherwise punching.
#pragma once
#include "analysis/strain_rate.hpp"

namespace malt::sim {

struct FailureRule {
  double threshold = 0;   ///< γ̇ of a "high" cell [1/s]
  double axis_x = 0;      ///< the intruder's axis in the plane [m]
  double half_width = 0;  ///< the intruder's half width at the surface [m]
  double tip_z = 0;       ///< the intruder's tip [m]
  double reach = 0.5;     ///< how far beyond the intruder's edge, in widths [-]
};

struct FailureVerdict {
  bool ok = false;          ///< false: a bad rule or an empty field
  bool general = false;     ///< general failure (else punching)
  std::size_t region_cells = 0;  ///< cells in the region of rule 2
  /// Farthest |x − axis| of a column where the region reaches the surface,
  /// in intruder widths beyond its edge: in [−0.5, 0) within the
  /// intruder's footprint, −1 when it never reaches the surface.
  double surface_reach = -1;
};

bool valid_failure_rule(const FailureRule& rule);
FailureVerdict classify_failure(const StrainRateField& field, const FailureRule& rule);

}  // namespace malt::sim
