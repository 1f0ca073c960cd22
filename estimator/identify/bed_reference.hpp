// The bed a DEM run was made with, as `malt identify` sets the identified
// soil against it: φ from the run header (and where that φ came from), the
// DEM's cohesion C and the C' the model's Table 7 rule makes of it.
#pragma once
#include <string>

#include "malt_rt/dem_run_header_t.hpp"

namespace malt::identify {

struct BedReference {
  std::string type;          ///< the header's bed_type ("A".."D", "custom")
  std::string shape;         ///< "cone 30deg" etc.
  double grains_across{0};   ///< 2 R (or 2 l) over the mean grain diameter [-]
  double friction_angle{0};  ///< the header's φ [rad]
  /// "Table 1, type X" when the bed is a paper type at its Table 1 φ,
  /// "sand pile" when the scene names one, else "as configured".
  std::string phi_source;
  double cohesion{0};       ///< the DEM's C [Pa]
  double bulk_cohesion{0};  ///< C' of Table 7 from the header's soil [Pa] (NaN if the model refuses it)
  double tip_height{0};     ///< h of the intruder [m] (NaN if the model refuses it)
};

BedReference bed_reference(const malt_rt::dem_run_header_t& h);

}  // namespace malt::identify
