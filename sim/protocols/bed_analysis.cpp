#include "protocols/bed_analysis.hpp"

#include <cmath>

namespace malt::sim {

BedMeasure measure_bed(const World& w) {
  const Particles& p = w.particles();
  const Domain& d = w.settings().domain;
  BedMeasure m;
  double volume = 0, r_max = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    volume += 4.0 / 3.0 * M_PI * p.r[i] * p.r[i] * p.r[i];
    r_max = std::fmax(r_max, p.r[i]);
    m.max_speed = std::fmax(m.max_speed, p.v[i].norm());
  }
  const double area = d.lx * d.ly;
  const double nominal = volume / (0.6 * area);
  const double lo = 3.0 * r_max, hi = 0.7 * nominal;
  double slab = 0;
  if (hi > lo) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.x[i].z() >= lo && p.x[i].z() < hi) slab += 4.0 / 3.0 * M_PI * p.r[i] * p.r[i] * p.r[i];
    m.packing_fraction = slab / (area * (hi - lo));
  }
  m.surface_height = m.packing_fraction > 0 ? volume / (m.packing_fraction * area) : nominal;
  return m;
}

}  // namespace malt::sim
