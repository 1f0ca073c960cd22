// What accuracy costs in time: set-up time and measured error of every
// Eq. 7-8 accuracy setting (and of a sweep of explicit Gauss-Legendre
// orders), Model::configure time, the per-tick force() cost, and the cost of
// the long-double reference itself. scripts/run_benchmarks.sh runs it and
// scripts/accuracy_report.py turns the JSON into docs/accuracy.md.
//
// Errors are measured once, before any benchmark runs, against
// malt::reference::general_failure on a φ grid (0..60° in 0.5° steps plus the
// paper's 17.3°, 35.6°, 38.6°), and attached to each benchmark as counters:
//   rel_err_Kphi, rel_err_Kc   |K / K_ref - 1| at the benchmark's own φ
//   max_rel_err_Kphi, max_rel_err_Kc, max_rel_err   worst over the grid
//   worst_phi_deg              φ of max_rel_err (worst_phi_Kphi_deg, worst_phi_Kc_deg)
// Every grid φ is a float (rounded towards zero), and the double and long
// double evaluations use that same value, so the float errors measure the
// float computation and not the rounding of φ to float. At φ = 0 the
// reference's K_c = (K_φ - 1) cot φ is 0/0, so K_c errors cover (0, 60°].
#include <benchmark/benchmark.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "malt/malt.hpp"
#include "reference_coefficients.hpp"

#ifndef MALT_BENCH_COMPILER
#define MALT_BENCH_COMPILER "unknown"
#endif
#ifndef MALT_BENCH_BUILD_TYPE
#define MALT_BENCH_BUILD_TYPE "unknown"
#endif
#ifndef MALT_BENCH_CXX_FLAGS
#define MALT_BENCH_CXX_FLAGS "unknown"
#endif

namespace {

constexpr long double kPiL = 3.141592653589793238462643383279502884L;
constexpr long double kReferenceTolerance = 1e-10L;  // the reference's default
constexpr double kBenchPhiDeg[] = {17.3, 25.0, 35.6, 38.6, 60.0};
constexpr int kGaussOrders[] = {4, 6, 8, 12, 16, 20, 24, 32, 48, 64};
constexpr int kChebyshevTerms = 28;  // slip_line_chebyshev.inc: degree 27

/// φ [rad] of `deg` as a float, rounded towards zero so that it stays inside
/// the documented domain [0, 60°] for both float and double.
float phi_float(double deg) {
  const double exact = deg * malt::limits::deg;
  float f = static_cast<float>(exact);
  if (static_cast<double>(f) > exact) f = std::nextafter(f, 0.0f);
  return f;
}

template <typename T>
const char* type_name();
template <>
const char* type_name<float>() { return "float"; }
template <>
const char* type_name<double>() { return "double"; }

// ---------------------------------------------------------------- settings

struct Setting {
  std::string name;  // fast, low, standard, high, gauss4x4, ...
  bool by_accuracy;  // true: general_failure_factors(phi, accuracy)
  malt::Accuracy accuracy;
  int outer, inner;  // Gauss-Legendre orders (0 for the Chebyshev path)
};

std::vector<Setting> all_settings() {
  std::vector<Setting> s = {
      {"fast", true, malt::Accuracy::fast, 0, 0},
      {"low", true, malt::Accuracy::low, 8, 8},
      {"standard", true, malt::Accuracy::standard, 12, 12},
      {"high", true, malt::Accuracy::high, 20, 20},
  };
  for (int n : kGaussOrders)
    s.push_back({"gauss" + std::to_string(n) + "x" + std::to_string(n), false, malt::Accuracy::standard, n, n});
  return s;
}

template <typename T>
malt::BearingFactors<T> evaluate(const Setting& s, T phi) {
  return s.by_accuracy ? malt::general_failure_factors<T>(phi, s.accuracy)
                       : malt::general_failure_factors_gauss<T>(phi, s.outer, s.inner);
}

double nodes_of(const Setting& s) {
  return s.outer == 0 ? double(kChebyshevTerms) : double(s.outer) * double(s.inner);
}

// ---------------------------------------------------------------- reference

struct RefPoint {
  double deg;   // nominal φ [deg]
  float phi;    // the φ actually used [rad] (exact in float, double, long double)
  long double K_phi, K_c;
  int evaluations;
};

std::vector<RefPoint>& reference_grid() {
  static std::vector<RefPoint> grid;
  return grid;
}

double fill_reference_grid(unsigned* threads_used) {
  std::vector<double> degs;
  for (int i = 0; i <= 120; ++i) degs.push_back(0.5 * i);
  for (double d : kBenchPhiDeg) {
    bool have = false;
    for (double g : degs) have = have || g == d;
    if (!have) degs.push_back(d);
  }
  std::vector<RefPoint>& grid = reference_grid();
  grid.assign(degs.size(), RefPoint{});
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t i = next++; i < degs.size(); i = next++) {
      const float phi = phi_float(degs[i]);
      const auto r = malt::reference::general_failure(static_cast<long double>(phi), kReferenceTolerance);
      grid[i] = RefPoint{degs[i], phi, r.K_phi, r.K_c, r.evaluations};
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  unsigned threads = std::thread::hardware_concurrency();
  if (threads == 0) threads = 1;
  if (threads > 8) threads = 8;
  *threads_used = threads;
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---------------------------------------------------------------- errors

struct PointError {
  double Kphi{0}, Kc{0};
  bool Kc_valid{false};
};

struct ErrorSummary {
  double max_Kphi{0}, max_Kc{0};
  double worst_Kphi_deg{0}, worst_Kc_deg{0};
  std::map<double, PointError> at;  // by nominal φ [deg]
};

double rel(long double value, long double ref) {
  return static_cast<double>(std::fabs(value / ref - 1.0L));
}

template <typename T>
ErrorSummary summarize(const Setting& s) {
  ErrorSummary e;
  for (const RefPoint& p : reference_grid()) {
    const malt::BearingFactors<T> k = evaluate<T>(s, static_cast<T>(p.phi));
    PointError pe;
    pe.Kphi = rel(static_cast<long double>(k.K_phi), p.K_phi);
    pe.Kc_valid = p.phi > 0.0f && std::isfinite(p.K_c);
    pe.Kc = pe.Kc_valid ? rel(static_cast<long double>(k.K_c), p.K_c) : 0.0;
    // A non-finite firmware value is the worst possible error.
    if (!std::isfinite(pe.Kphi)) pe.Kphi = HUGE_VAL;
    if (pe.Kc_valid && !std::isfinite(pe.Kc)) pe.Kc = HUGE_VAL;
    if (pe.Kphi > e.max_Kphi) { e.max_Kphi = pe.Kphi; e.worst_Kphi_deg = p.deg; }
    if (pe.Kc > e.max_Kc) { e.max_Kc = pe.Kc; e.worst_Kc_deg = p.deg; }
    e.at[p.deg] = pe;
  }
  return e;
}

std::map<std::string, ErrorSummary>& error_table() {
  static std::map<std::string, ErrorSummary> table;
  return table;
}

std::string key(const char* type, const std::string& setting) { return std::string(type) + "/" + setting; }

void set_error_counters(benchmark::State& st, const ErrorSummary& e, double deg, const Setting& s) {
  const PointError& p = e.at.at(deg);
  st.counters["phi_deg"] = deg;
  st.counters["rel_err_Kphi"] = p.Kphi;
  st.counters["rel_err_Kc"] = p.Kc;
  st.counters["max_rel_err_Kphi"] = e.max_Kphi;
  st.counters["max_rel_err_Kc"] = e.max_Kc;
  st.counters["max_rel_err"] = std::fmax(e.max_Kphi, e.max_Kc);
  st.counters["worst_phi_deg"] = e.max_Kphi >= e.max_Kc ? e.worst_Kphi_deg : e.worst_Kc_deg;
  st.counters["worst_phi_Kphi_deg"] = e.worst_Kphi_deg;
  st.counters["worst_phi_Kc_deg"] = e.worst_Kc_deg;
  st.counters["outer_order"] = s.outer;
  st.counters["inner_order"] = s.inner;
  st.counters["nodes"] = nodes_of(s);
}

// ---------------------------------------------------------------- fixtures

template <typename T>
malt::SoilT<T> soil_at(double deg, bool punching) {
  malt::SoilT<T> soil;
  soil.friction_angle = static_cast<T>(phi_float(deg));
  soil.cohesion = punching ? T(200) : T(800);  // paper's cohesive types B and C
  soil.grain_friction = punching ? T(0.2) : T(0.8);
  return soil;
}

malt::Options options_for(const Setting& s, bool punching) {
  malt::Options o = malt::Options::modified(punching ? malt::FailureMode::punching : malt::FailureMode::general);
  o.accuracy = s.accuracy;
  return o;
}

/// The paper's type C, cohesive, 30° cone with an endless shaft.
template <typename T>
const malt::Model<T>& force_model() {
  static const malt::Model<T> model = [] {
    malt::Model<T> m;
    const malt::ConfigResult r =
        malt::Model<T>::configure(soil_at<T>(35.6, false), malt::IntruderT<T>{}, malt::Options{}, m);
    if (!r.ok()) {
      std::fprintf(stderr, "bench_accuracy: force model did not configure\n");
      std::abort();
    }
    return m;
  }();
  return model;
}

/// Depths spanning the surface, the tip (h = 49.5 mm) and the shaft [m].
template <typename T>
std::array<T, 16> depth_samples() {
  std::array<T, 16> z{};
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = static_cast<T>(-0.01 + 0.012 * double(i));
  return z;
}

// ---------------------------------------------------------------- benchmarks
//
// Scalar inputs are read through a volatile, once per iteration, and not
// passed through benchmark::DoNotOptimize(x): Google Benchmark 1.7.1 on GCC
// uses the asm constraint "+m,r" for scalars, and GCC 12 at -O2 then drops
// the store that initialises x (`double p = 1.5; asm("" : "+m,r"(p));
// return p;` compiles to a load of uninitialised stack). The timed call then
// ran on a garbage φ; it showed here as a set-up twice as slow as
// Model::configure doing the same work. Results (struct outputs, larger than
// a pointer) still go through DoNotOptimize, which takes the safe "+m" path.

template <typename T>
void bm_setup(benchmark::State& st, Setting s, double deg) {
  const volatile T phi_in = static_cast<T>(phi_float(deg));
  for (auto _ : st) {
    const T phi = phi_in;  // an opaque load per iteration (see the note on volatile above)
    malt::BearingFactors<T> k = evaluate<T>(s, phi);
    benchmark::DoNotOptimize(k);
  }
  set_error_counters(st, error_table().at(key(type_name<T>(), s.name)), deg, s);
}

template <typename T>
void bm_configure(benchmark::State& st, Setting s, double deg, bool punching) {
  const malt::SoilT<T> soil0 = soil_at<T>(deg, punching);
  const malt::IntruderT<T> intruder{};
  const malt::Options options = options_for(s, punching);
  malt::Model<T> model;
  malt::ConfigResult r;
  for (auto _ : st) {
    malt::SoilT<T> soil = soil0;
    benchmark::DoNotOptimize(soil);  // a struct larger than a pointer: the "+m" path, safe
    r = malt::Model<T>::configure(soil, intruder, options, model);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(model);
  }
  if (!r.ok()) {
    st.SkipWithError("configure failed");
    return;
  }
  if (punching) {
    // Eq. 14 is closed-form: measure it against the same formula in long double.
    const long double phi = static_cast<long double>(soil0.friction_angle);
    const long double sn = std::sin(phi);
    const long double Kp = (1 + sn) / (1 - sn) * std::exp(kPiL * std::tan(phi));
    const long double Kc = (Kp - 1) / std::tan(phi);
    st.counters["phi_deg"] = deg;
    st.counters["rel_err_Kphi"] = rel(static_cast<long double>(model.coefficients().failure.K_phi), Kp);
    st.counters["rel_err_Kc"] = rel(static_cast<long double>(model.coefficients().failure.K_c), Kc);
  } else {
    set_error_counters(st, error_table().at(key(type_name<T>(), s.name)), deg, s);
  }
}

template <typename T>
void bm_force_single(benchmark::State& st) {
  const malt::Model<T>& model = force_model<T>();
  const volatile T z_in = T(0.03);  // inside the tip
  for (auto _ : st) {
    const T z = z_in;
    malt::ForceResult<T> f = model.force(z);
    benchmark::DoNotOptimize(f);
  }
  st.counters["calls_per_iteration"] = 1;
  st.counters["sec_per_call"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <typename T>
void bm_force_loop(benchmark::State& st) {
  const malt::Model<T>& model = force_model<T>();
  std::array<T, 16> z = depth_samples<T>();
  for (auto _ : st) {
    benchmark::DoNotOptimize(z.data());
    for (const T d : z) {
      malt::ForceResult<T> f = model.force(d);
      benchmark::DoNotOptimize(f);
    }
  }
  const double n = double(z.size());
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(z.size()));
  st.counters["calls_per_iteration"] = n;
  st.counters["sec_per_call"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <typename T>
void bm_force_batch(benchmark::State& st, std::size_t count) {
  const malt::Model<T>& model = force_model<T>();
  const std::array<T, 16> samples = depth_samples<T>();
  std::vector<T> z(count);
  for (std::size_t i = 0; i < count; ++i) z[i] = samples[i % samples.size()];
  std::vector<malt::ForceResult<T>> out(count);
  for (auto _ : st) {
    benchmark::DoNotOptimize(z.data());
    malt::Status s = model.force_batch(z.data(), out.data(), count);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  const double n = double(count);
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(count));
  st.counters["calls_per_iteration"] = n;
  st.counters["sec_per_call"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void bm_reference(benchmark::State& st, double deg) {
  const volatile long double phi_in = static_cast<long double>(phi_float(deg));
  malt::reference::Factors r{};
  for (auto _ : st) {
    const long double phi = phi_in;
    r = malt::reference::general_failure(phi, kReferenceTolerance);
    benchmark::DoNotOptimize(r);
  }
  st.counters["phi_deg"] = deg;
  st.counters["evaluations"] = r.evaluations;
  st.counters["tolerance"] = static_cast<double>(kReferenceTolerance);
}

std::string phi_tag(double deg) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "phi:%.1f", deg);
  return buf;
}

template <typename T>
void register_for_type(const std::vector<Setting>& settings) {
  const std::string t = type_name<T>();
  for (const Setting& s : settings)
    for (double deg : kBenchPhiDeg)
      benchmark::RegisterBenchmark(("setup/" + t + "/" + s.name + "/" + phi_tag(deg)).c_str(),
                                   [s, deg](benchmark::State& st) { bm_setup<T>(st, s, deg); });
  for (const Setting& s : settings) {
    if (!s.by_accuracy) continue;
    for (double deg : kBenchPhiDeg)
      benchmark::RegisterBenchmark(("configure/" + t + "/general/" + s.name + "/" + phi_tag(deg)).c_str(),
                                   [s, deg](benchmark::State& st) { bm_configure<T>(st, s, deg, false); });
    for (double deg : {17.3, 25.0})  // the paper's punching types A and B
      benchmark::RegisterBenchmark(("configure/" + t + "/punching/" + s.name + "/" + phi_tag(deg)).c_str(),
                                   [s, deg](benchmark::State& st) { bm_configure<T>(st, s, deg, true); });
  }
  benchmark::RegisterBenchmark(("force/" + t + "/single").c_str(), bm_force_single<T>);
  benchmark::RegisterBenchmark(("force/" + t + "/loop16").c_str(), bm_force_loop<T>);
  for (std::size_t n : {16u, 256u, 4096u})
    benchmark::RegisterBenchmark(("force_batch/" + t + "/n:" + std::to_string(n)).c_str(),
                                 [n](benchmark::State& st) { bm_force_batch<T>(st, n); });
}

std::string cpu_model_name() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  std::fprintf(stderr, "bench_accuracy: computing the long-double reference on the phi grid...\n");
  unsigned grid_threads = 1;
  const double grid_seconds = fill_reference_grid(&grid_threads);
  long long grid_evals = 0;
  for (const RefPoint& p : reference_grid()) grid_evals += p.evaluations;
  std::fprintf(stderr, "bench_accuracy: %zu reference points in %.1f s\n", reference_grid().size(), grid_seconds);

  const std::vector<Setting> settings = all_settings();
  for (const Setting& s : settings) {
    error_table()[key("float", s.name)] = summarize<float>(s);
    error_table()[key("double", s.name)] = summarize<double>(s);
  }

  char buf[64];
  // Eq. 14 in closed form, float and double against long double, over the
  // same grid: the rounding floor that no quadrature order can go below.
  for (const char* type : {"float", "double"}) {
    double worst = 0, worst_deg = 0;
    for (const RefPoint& p : reference_grid()) {
      const long double phi = static_cast<long double>(p.phi);
      const long double sn = std::sin(phi);
      const long double exact = (1 + sn) / (1 - sn) * std::exp(kPiL * std::tan(phi));
      const long double got = type[0] == 'f' ? static_cast<long double>(malt::punching_factors<float>(p.phi).K_phi)
                                             : static_cast<long double>(malt::punching_factors<double>(p.phi).K_phi);
      const double e = rel(got, exact);
      if (e > worst) { worst = e; worst_deg = p.deg; }
    }
    std::snprintf(buf, sizeof buf, "%.3e at %.1f deg", worst, worst_deg);
    benchmark::AddCustomContext(std::string("punching_") + type + "_max_rel_err_Kphi", buf);
  }
  benchmark::AddCustomContext("compiler", MALT_BENCH_COMPILER);
  benchmark::AddCustomContext("compiler_version_macro", __VERSION__);
  benchmark::AddCustomContext("build_type", MALT_BENCH_BUILD_TYPE);
  benchmark::AddCustomContext("cxx_flags", MALT_BENCH_CXX_FLAGS);
  benchmark::AddCustomContext("cpu_model_name", cpu_model_name());
  std::snprintf(buf, sizeof buf, "%.1e", static_cast<double>(kReferenceTolerance));
  benchmark::AddCustomContext("reference_tolerance", buf);
  benchmark::AddCustomContext("reference_grid",
                              "0..60 deg step 0.5 plus 17.3, 35.6, 38.6 deg; phi rounded to float towards 0");
  std::snprintf(buf, sizeof buf, "%zu", reference_grid().size());
  benchmark::AddCustomContext("reference_grid_points", buf);
  std::snprintf(buf, sizeof buf, "%.3f", grid_seconds);
  benchmark::AddCustomContext("reference_grid_wall_seconds", buf);
  std::snprintf(buf, sizeof buf, "%u", grid_threads);
  benchmark::AddCustomContext("reference_grid_threads", buf);
  std::snprintf(buf, sizeof buf, "%lld", grid_evals);
  benchmark::AddCustomContext("reference_grid_evaluations", buf);

  register_for_type<float>(settings);
  register_for_type<double>(settings);
  for (double deg : kBenchPhiDeg)
    benchmark::RegisterBenchmark(("reference/long_double/" + phi_tag(deg)).c_str(),
                                 [deg](benchmark::State& st) { bm_reference(st, deg); })
        ->Unit(benchmark::kMillisecond);

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
