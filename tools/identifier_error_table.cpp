// Host program: the identifier's error on synthetic runs of known answer
// (tests/firmware/identifier_synth.hpp), as the Markdown table in
// docs/identifier.md: φ and C' error and the depth at which each settles
// within 1° and 20 % of the truth, against the noise level; types A-D, dry
// and cohesive, three shapes, 3 outliers, z0 = 2 mm and the MEASURED_FORCE
// quantum in every run. Data, not timing. Usage: identifier_error_table [SEEDS]
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "identifier_synth.hpp"

namespace {

struct Row {
  double phi_err_deg, coh_err_rel, settle_phi, settle_coh;
  bool settled_phi, settled_coh, mode_ok;
};

Row run_one(const malt_test::SynthRun& run) {
  const malt_test::Truth truth = malt_test::truth_of(run);
  malt::Identifierd id;
  malt::IdentifierConfig cfg;
  malt::Identifierd::configure(malt_test::known_soil_of(run.type), malt_test::intruder_of(run.shape),
                               malt_test::options_of(run.type), cfg, id);
  Row row{};
  double last_bad_phi = 0, last_bad_coh = 0;
  malt::SoilEstimate<double> e;
  for (const malt_test::Sample& s : malt_test::synthesize(run)) {
    id.update(s.z, s.force);
    e = id.estimate();
    const bool phi_in = e.valid && std::fabs(e.friction_angle - truth.phi) <= 1.0 * malt_test::kDeg;
    const double coh_tol = 0.2 * std::fmax(truth.cohesion, 1.0);
    const bool coh_in = e.valid && std::fabs(e.bulk_cohesion - truth.cohesion) <= (truth.cohesion > 0 ? coh_tol : 50.0);
    if (!phi_in) last_bad_phi = s.z;
    if (!coh_in) last_bad_coh = s.z;
  }
  row.phi_err_deg = (e.friction_angle - truth.phi) / malt_test::kDeg;
  row.coh_err_rel = truth.cohesion > 0 ? (e.bulk_cohesion - truth.cohesion) / truth.cohesion : e.bulk_cohesion;
  row.settle_phi = last_bad_phi / truth.tip_height;
  row.settle_coh = last_bad_coh / truth.tip_height;
  row.mode_ok = e.mode == truth.mode;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 3;
  std::printf("| noise | type | soil | shape | |φ error| mean [°] | max [°] | |C' error| mean | max | φ settles (z/h) | C' settles (z/h) | mode right |\n");
  std::printf("|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  const double noises[3] = {0.01, 0.05, 0.10};
  const char* shapes[3] = {"cone", "sp", "tp"};
  for (double noise : noises)
    for (const auto& type : malt_test::kTypes)
      for (int cohesive = 0; cohesive < 2; ++cohesive)
        for (int shape = 0; shape < 3; ++shape) {
          double pe = 0, pm = 0, ce = 0, cm = 0, sp = 0, sc = 0;
          int mode_ok = 0;
          for (int seed = 1; seed <= seeds; ++seed) {
            malt_test::SynthRun run;
            run.type = type;
            run.cohesive = cohesive != 0;
            run.shape = static_cast<malt::Shape>(shape);
            run.noise = noise;
            run.outliers = 3;
            run.offset = 0.002;
            run.quantum = malt_test::kMeasuredForceQuantum;
            run.seed = static_cast<std::uint32_t>(seed);
            const Row r = run_one(run);
            pe += std::fabs(r.phi_err_deg) / seeds;
            pm = std::fmax(pm, std::fabs(r.phi_err_deg));
            ce += std::fabs(r.coh_err_rel) / seeds;
            cm = std::fmax(cm, std::fabs(r.coh_err_rel));
            sp = std::fmax(sp, r.settle_phi);
            sc = std::fmax(sc, r.settle_coh);
            mode_ok += r.mode_ok ? 1 : 0;
          }
          if (cohesive)
            std::printf("| %.0f %% | %c | cohesive | %s | %.2f | %.2f | %.3f | %.3f | %.2f | %.2f | %d/%d |\n", noise * 100,
                        type.name, shapes[shape], pe, pm, ce, cm, sp, sc, mode_ok, seeds);
          else
            std::printf("| %.0f %% | %c | dry | %s | %.2f | %.2f | %.0f Pa | %.0f Pa | %.2f | %.2f | %d/%d |\n", noise * 100,
                        type.name, shapes[shape], pe, pm, ce, cm, sp, sc, mode_ok, seeds);
        }
  return 0;
}
