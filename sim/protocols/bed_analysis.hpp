// What a prepared bed is like: its bulk packing fraction and the height of
// its free surface, which defines depth zero of a penetration.
#pragma once
#include "engine/world.hpp"

namespace malt::sim {

struct BedMeasure {
  double packing_fraction{0};  ///< ψ in the bulk [-]
  double surface_height{0};    ///< equivalent flat surface [m]
  double max_speed{0};         ///< fastest grain [m/s]
};

/// ψ is the grain volume fraction of a slab from 3 r_max above the floor to
/// 70 % of the bed's nominal height (grains counted by centre). The surface
/// is where a bed of the same grain volume at that ψ would end:
/// z_s = V_grains / (ψ L_x L_y). Depth measured from z_s does not depend on
/// which grain happens to stick out of a rough surface.
BedMeasure measure_bed(const World& w);

}  // namespace malt::sim
