#include "io/liggghts_result.hpp"

#include <cstdio>

namespace malt::sim {

void set_liggghts_bed(RunState& st, double packing, double surface) {
  st.settled = true;
  st.bed.packing_fraction = packing;
  st.bed.surface_height = surface;
}

Sample liggghts_sample(const Scene& s, const LiggghtsForce& f) {
  Sample out;
  out.depth = f.depth;
  out.time = (f.depth + s.penetration.start_gap) / s.penetration.velocity;
  out.force = Vec3(f.fx, f.fy, f.fz);
  return out;
}

std::string liggghts_shortfall(const Scene& s, const std::vector<Sample>& samples) {
  const PenetrationSpec& pen = s.penetration;
  // The relative margin only absorbs the rounding of the deck's step counts.
  const double reach = pen.target_depth - pen.sample_dz * (1.0 + 1e-6);
  if (!samples.empty() && samples.back().depth >= reach) return "";
  char why[200];
  if (samples.empty())
    std::snprintf(why, sizeof why, "incomplete: no force samples (target depth %.6g m)", pen.target_depth);
  else
    std::snprintf(why, sizeof why, "incomplete: the force file ends at depth %.6g m, short of the target %.6g m",
                  samples.back().depth, pen.target_depth);
  return why;
}

}  // namespace malt::sim
