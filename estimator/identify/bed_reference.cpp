#include "identify/bed_reference.hpp"

#include <cmath>
#include <cstdio>

#include "malt/malt.hpp"
#include "paper/conditions.hpp"
#include "run_header_model.hpp"

namespace malt::identify {

BedReference bed_reference(const malt_rt::dem_run_header_t& h) {
  BedReference b;
  b.type = h.bed_type;
  char shape[64];
  std::snprintf(shape, sizeof shape, "%s %.0fdeg", paper::shape_name(static_cast<Shape>(h.shape < 0 ? 255 : h.shape)),
                h.tip_half_angle / limits::deg);
  b.shape = shape;
  double sum = 0;
  for (double d : h.diameters) sum += d;
  if (!h.diameters.empty() && sum > 0) b.grains_across = 2 * h.base_half_width / (sum / static_cast<double>(h.diameters.size()));
  b.friction_angle = h.friction_angle;
  b.cohesion = h.cohesion;
  // The header holds φ only; where it came from is told by the bed type
  // (a paper type at its Table 1 value) or the scene's name.
  const auto table = h.bed_type.size() == 1 ? paper::soil_for(h.bed_type[0], false) : std::nullopt;
  if (table && std::fabs(table->friction_angle - h.friction_angle) < 0.05 * limits::deg)
    b.phi_source = "Table 1, type " + h.bed_type;
  else if (h.scene.find("pile") != std::string::npos || h.scene.find("repose") != std::string::npos)
    b.phi_source = "sand pile";
  else
    b.phi_source = "as configured";
  Soil soil;
  Intruder tool;
  model_inputs(h, soil, tool);
  Modeld m;
  const bool ok = Modeld::configure(soil, tool, Options::modified(failure_mode_of(h)), m).ok();
  b.bulk_cohesion = ok ? m.coefficients().bulk_cohesion : NAN;
  b.tip_height = ok ? m.geometry().tip_height() : NAN;
  return b;
}

}  // namespace malt::identify
