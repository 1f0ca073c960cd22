// The angle of repose of a sand pile (Sec. 2.1.2, Table 1): the
// least-squares slope of the grains on the pile's surface.
//
// Which grains are "on the surface": the pile is taken as axisymmetric
// about a vertical axis. Around it, the plane is cut into `sectors` equal
// azimuth sectors and, along the radius ρ, into bins one `bin_width` wide.
// In each (sector, bin) cell the grain whose top (z + r) is highest is the
// surface grain of that cell. The fit uses surface grains whose ρ lies in
// [fit_from, fit_to] (metres from the axis), which leaves out the rounded
// apex and the toe where the pile meets the saucer's edge.
// The slope is fitted as z_top = a − tan(φ) ρ over all sectors together
// (φ), and per sector (its spread says how round the pile is).
#pragma once
#include <cstddef>
#include <vector>

#include "engine/particles.hpp"

namespace malt::sim {

struct PileSurfaceSettings {
  double axis_x = 0;      ///< the pile's vertical axis [m]
  double axis_y = 0;
  double bin_width = 0;   ///< radial bin [m]; a grain diameter is the natural choice
  int sectors = 8;        ///< azimuth sectors
  double fit_from = 0;    ///< innermost ρ of the fit [m]
  double fit_to = 0;      ///< outermost ρ of the fit [m]
  double z_floor = -1e300;  ///< grains with a top below this are not the pile (fallen off) [m]
};

struct PileSlope {
  bool ok = false;             ///< false: fewer than 3 surface grains in the range, or a bad setting
  double phi_deg = 0;          ///< atan of the fitted slope, all sectors [deg]
  double intercept = 0;        ///< a: the fitted surface's height at the axis [m]
  double rms_residual = 0;     ///< RMS of z_top − fit over the fitted grains [m]
  std::size_t points = 0;      ///< surface grains in the fit
  std::vector<double> sector_phi_deg;  ///< per sector; NaN where it had < 3 points
  std::vector<double> surface_rho;     ///< the fitted surface grains, for plots [m]
  std::vector<double> surface_z;       ///< their tops [m]
};

/// Is the setting usable (finite, bin_width > 0, sectors >= 1, fit_to > fit_from >= 0)?
bool valid_pile_settings(const PileSurfaceSettings& s);

PileSlope fit_pile_slope(const Particles& grains, const PileSurfaceSettings& s);

}  // namespace malt::sim
