// A run's strain-rate windows as outputs: the LCM message of each window,
// a VTK file of each field (ParaView), and strain_rate.json (every window's
// verdict and the last window's field, which scripts/plot_strain_rate.py
// draws as the paper's Fig. 5).
#pragma once
#include <string>

#include "malt_rt/strain_rate_field_t.hpp"
#include "protocols/penetration_run.hpp"

namespace malt::sim {

malt_rt::strain_rate_field_t strain_rate_message(const PenetrationRun& run, const StrainRateWindow& w);

/// Legacy VTK STRUCTURED_POINTS, one cell per grid cell (y is one cell
/// thick at the plane); cell data gamma_dot, e_xx, e_zz, e_xz, samples and
/// fitted (0 where the cell had no fit: its rates are then written as 0,
/// since legacy VTK readers do not parse NaN). Written atomically.
bool write_strain_rate_vtk(const StrainRateField& f, const std::string& path, std::string& error);

/// `dir`/strain_rate.json, written atomically; nothing when the run has no windows.
bool write_strain_rate_json(const PenetrationRun& run, const std::string& dir, std::string& error);

}  // namespace malt::sim
