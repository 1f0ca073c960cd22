// The online identifier's cost (issue 17): ns per update() (the per-sample
// path a node runs for every MEASURED_FORCE frame) and per estimate() (the
// two bracketed solves), float and double, with and without the z0 search.
// Timings belong to the lead's quiet machine (scripts/run_benchmarks.sh);
// docs/identifier.md says what the synthetic error table shows in data.
#include <benchmark/benchmark.h>

#include <vector>

#include "malt/malt.hpp"

namespace {

template <typename T>
struct Run {
  malt::Model<T> truth;
  malt::Identifier<T> id;
  explicit Run(int offsets, T forgetting = T(1)) {
    malt::SoilT<T> soil;
    soil.cohesion = T(800);
    malt::Model<T>::configure(soil, malt::IntruderT<T>{}, malt::Options{}, truth);
    malt::IdentifierConfigT<T> cfg;
    cfg.offset_count = static_cast<std::uint8_t>(offsets);
    if (offsets == 1) cfg.offset_half_range = T(0);
    cfg.forgetting_factor = forgetting;
    malt::Identifier<T>::configure(malt::SoilT<T>{}, malt::IntruderT<T>{}, malt::Options{}, cfg, id);
  }
};

// One update() per sample of a push from the surface to 0.2 m (10 µm
// apart, the DEPTH frame's resolution), the forces precomputed so that
// the model's own cost is not counted. As on a node, an estimate() exists
// (after the first 15 mm, past min_depth_range), so the outlier gate's prediction runs in every
// update(). Arguments: z0 grid points, forgetting factor in thousandths.
template <typename T>
void bm_update(benchmark::State& st) {
  const T forgetting = static_cast<T>(st.range(1)) / T(1000);
  Run<T> r(static_cast<int>(st.range(0)), forgetting);
  constexpr int kSamples = 20000, kWarm = 1500;
  std::vector<T> z(kSamples), force(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    z[i] = T(1e-5) * static_cast<T>(i + 1);
    force[i] = r.truth.force(z[i]).force;
  }
  auto restart = [&] {
    r.id.reset();
    for (int i = 0; i < kWarm; ++i) r.id.update(z[i], force[i]);
    const malt::SoilEstimate<T> e = r.id.estimate();
    // The gate predicts only from a trusted estimate.
    return e.valid && (e.flags & (malt::id_flag_depth_range | malt::id_flag_not_separable)) == 0;
  };
  if (!restart()) {
    st.SkipWithError("no trusted estimate after the warm-up: the gate would not run");
    return;
  }
  int i = kWarm;
  for (auto _ : st) {
    if (i == kSamples) {  // keep the tool going down: start a new push
      st.PauseTiming();
      restart();
      i = kWarm;
      st.ResumeTiming();
    }
    benchmark::DoNotOptimize(r.id.update(z[i], force[i]));
    ++i;
  }
}

template <typename T>
void bm_estimate(benchmark::State& st) {
  Run<T> r(static_cast<int>(st.range(0)));
  for (int i = 1; i <= 500; ++i) r.id.update(T(1e-4) * static_cast<T>(i), r.truth.force(T(1e-4) * static_cast<T>(i)).force);
  for (auto _ : st) benchmark::DoNotOptimize(r.id.estimate());
}

BENCHMARK_TEMPLATE(bm_update, float)->Args({1, 1000})->Args({9, 1000})->Args({9, 999});
BENCHMARK_TEMPLATE(bm_update, double)->Args({1, 1000})->Args({9, 1000})->Args({9, 999});
BENCHMARK_TEMPLATE(bm_estimate, float)->Arg(1)->Arg(9);
BENCHMARK_TEMPLATE(bm_estimate, double)->Arg(1)->Arg(9);

}  // namespace

BENCHMARK_MAIN();
