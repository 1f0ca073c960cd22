// The online identifier's cost (issue 17): ns per update() (the per-sample
// path a node runs for every MEASURED_FORCE frame) and per estimate() (the
// two bracketed solves), float and double, with and without the z0 search.
// Timings belong to the lead's quiet machine (scripts/run_benchmarks.sh);
// docs/identifier.md says what the synthetic error table shows in data.
#include <benchmark/benchmark.h>

#include "malt/malt.hpp"

namespace {

template <typename T>
struct Run {
  malt::Model<T> truth;
  malt::Identifier<T> id;
  explicit Run(int offsets) {
    malt::SoilT<T> soil;
    soil.cohesion = T(800);
    malt::Model<T>::configure(soil, malt::IntruderT<T>{}, malt::Options{}, truth);
    malt::IdentifierConfigT<T> cfg;
    cfg.offset_count = static_cast<std::uint8_t>(offsets);
    if (offsets == 1) cfg.offset_half_range = T(0);
    malt::Identifier<T>::configure(malt::SoilT<T>{}, malt::IntruderT<T>{}, malt::Options{}, cfg, id);
  }
};

template <typename T>
void bm_update(benchmark::State& st) {
  Run<T> r(static_cast<int>(st.range(0)));
  T z = T(0);
  const T step = T(1e-5);
  for (auto _ : st) {
    z += step;
    if (z > T(0.2)) {  // keep the tool going down: start a new run
      z = step;
      r.id.reset();
    }
    benchmark::DoNotOptimize(r.id.update(z, r.truth.force(z).force));
  }
}

template <typename T>
void bm_estimate(benchmark::State& st) {
  Run<T> r(static_cast<int>(st.range(0)));
  for (int i = 1; i <= 500; ++i) r.id.update(T(1e-4) * static_cast<T>(i), r.truth.force(T(1e-4) * static_cast<T>(i)).force);
  for (auto _ : st) benchmark::DoNotOptimize(r.id.estimate());
}

BENCHMARK_TEMPLATE(bm_update, float)->Arg(1)->Arg(9);
BENCHMARK_TEMPLATE(bm_update, double)->Arg(1)->Arg(9);
BENCHMARK_TEMPLATE(bm_estimate, float)->Arg(1)->Arg(9);
BENCHMARK_TEMPLATE(bm_estimate, double)->Arg(1)->Arg(9);

}  // namespace

BENCHMARK_MAIN();
