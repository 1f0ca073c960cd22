// Host program: does the identifier's σ(φ) cover its error? Monte Carlo over
// seeds of one synthetic run (the model itself, Eq. 4, 600 samples to 1.5
// tip heights, the surface at z = 0), for a very cohesive soil (C = 1 MPa,
// the friction term about a thousandth of the cohesion term) and, as the
// control, the paper's type C cohesive bed; with the surface searched over
// ±5 mm (the default: 9 points, 1.25 mm apart), over ±1 mm (0.25 mm apart)
// or known; with relative noise (σ = 1 % of F, the tests') or a constant σ
// (0.3 % of the deepest force); an estimate every 10 samples. It prints, per row, the runs whose φ was
// clamped (outside_model), and over the others the mean and RMS of
// error/σ (1 and 0 when σ is calibrated), the median σ, RMS error/σ of C'
// and of z0; type C also with the surface between grid points and 2 mm down.
// Data, not timing (docs/identifier.md, "Limits"). Usage: identifier_coverage [SEEDS]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "malt/malt.hpp"

namespace {

struct Soil {
  const char* name;
  double cohesion;  ///< C [Pa] on the default bed (type C, 35.6°, μ_gg 0.8)
};

struct Search {
  const char* name;
  double half_range;  ///< [m]
  int count;
};

void row(const Soil& soil, const Search& search, bool relative, double surface, unsigned seeds) {
  malt::Soil s;
  s.cohesion = soil.cohesion;
  const malt::Intruder tool;
  const malt::Options options = malt::Options::modified(malt::FailureMode::general);
  malt::Modeld m;
  if (!malt::Modeld::configure(s, tool, options, m).ok()) return;
  const double h = m.geometry().tip_height();
  const double f_end = m.force(1.5 * h).force;
  std::vector<double> t, sigma;
  double z_t2 = 0, c_t2 = 0;
  int clamped = 0;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    malt::Soil known = s;  // what the identifier is told: not φ, not C
    known.friction_angle = 0.5;
    known.cohesion = 0;
    malt::IdentifierConfig cfg;
    cfg.offset_half_range = search.half_range;
    cfg.offset_count = static_cast<std::uint8_t>(search.count);
    malt::Identifierd id;
    if (!malt::Identifierd::configure(known, tool, options, cfg, id).ok()) return;
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0, 1);
    for (int i = 1; i <= 600; ++i) {
      const double z = 1.5 * h * i / 600;
      const double f = m.force(z - surface).force;
      id.update(z, relative ? f * (1 + 0.01 * gauss(rng)) : f + 0.003 * f_end * gauss(rng));
      if (i % 10 == 0) (void)id.estimate();  // as a node's period does: the z0 search starts from the last f(Θ, φ)
    }
    const malt::SoilEstimate<double> e = id.estimate();
    const malt::SoilCandidate<double>& g = e.candidates[0];  // general failure: the truth's mode
    if (!e.valid || g.outside_model) {
      ++clamped;
      continue;
    }
    t.push_back((g.friction_angle - s.friction_angle) / g.friction_angle_sigma);
    sigma.push_back(g.friction_angle_sigma / malt::limits::deg);
    if (e.surface_offset_sigma > 0) z_t2 += std::pow((e.surface_offset - surface) / e.surface_offset_sigma, 2);
    c_t2 += std::pow((g.bulk_cohesion - m.coefficients().bulk_cohesion) / g.bulk_cohesion_sigma, 2);
  }
  double mean = 0, ms = 0;
  for (double v : t) {
    mean += v;
    ms += v * v;
  }
  const double n = static_cast<double>(t.size());
  std::sort(sigma.begin(), sigma.end());
  std::printf("| %s | %s | %.2f mm | %s | %d / %u | %+.2f | %.2f | %.2f | %.2f | %s |\n", soil.name, search.name,
              surface * 1e3, relative ? "1 % of F" : "constant", clamped, seeds, n > 0 ? mean / n : std::nan(""),
              n > 0 ? std::sqrt(ms / n) : std::nan(""), sigma.empty() ? std::nan("") : sigma[sigma.size() / 2],
              n > 0 ? std::sqrt(c_t2 / n) : std::nan(""),
              search.count > 1 && n > 0 ? std::to_string(std::sqrt(z_t2 / n)).substr(0, 4).c_str() : "-");
}

}  // namespace

int main(int argc, char** argv) {
  const unsigned seeds = argc > 1 ? static_cast<unsigned>(std::strtoul(argv[1], nullptr, 10)) : 40U;
  const Soil soils[] = {{"C = 1 MPa", 1e6}, {"type C, 800 Pa", 800}};
  const Search searches[] = {{"z0 ±5 mm, 9 points", 0.005, 9}, {"z0 ±1 mm, 9 points", 0.001, 9}, {"known", 0, 1}};
  std::printf("| soil | surface | true z0 | noise | φ clamped | mean error/σ | RMS error/σ | median σ(φ) [°] |"
              " RMS C' error/σ | RMS z0 error/σ(z0) |\n");
  std::printf("|---|---|---:|---|---:|---:|---:|---:|---:|---:|\n");
  for (const Soil& soil : soils)
    for (const Search& search : searches)
      for (bool relative : {true, false}) row(soil, search, relative, 0.0, seeds);
  // The surface between grid points (0.6 mm: about half of the default
  // grid's 1.25 mm step) and 2 mm down, searched over the default ±5 mm.
  for (double surface : {0.0006, 0.002})
    for (bool relative : {true, false}) row(soils[1], searches[0], relative, surface, seeds);
  return 0;
}
