// Host program, run at build time: writes the Cortex-M4F self-test's expected
// values (Model<double> on the build machine) as a C++ include for the
// firmware (firmware_lib/selftest/CMakeLists.txt builds and runs it). It
// lives outside firmware_lib/ because it does file I/O, which firmware code
// must not. Usage: gen_expected OUTPUT.inc
#include <cstdio>

#include "selftest_case.hpp"

namespace {

int emit(std::FILE* out) {
  using namespace malt_selftest;
  std::fprintf(out, "// Generated at build time by gen_expected (host, malt::Model<double>): do not edit.\n");
  std::fprintf(out, "// [accuracy][depth]: F_p [N]; then K_phi, K_c as used in Eq. 4.\n");
  double forces[kAccuracyCount][kDepthCount];
  double k_phi[kAccuracyCount], k_c[kAccuracyCount];
  for (int a = 0; a < kAccuracyCount; ++a) {
    malt::Modeld m;
    if (!malt::Modeld::configure(soil<double>(), intruder<double>(), options(kAccuracies[a]), m).ok()) return 1;
    k_phi[a] = m.coefficients().K_phi;
    k_c[a] = m.coefficients().K_c;
    for (int i = 0; i < kDepthCount; ++i) {
      const malt::ForceResult<double> f = m.force(static_cast<double>(kDepths[i]));
      if (f.status != malt::Status::ok) return 1;
      forces[a][i] = f.force;
    }
  }
  std::fprintf(out, "constexpr double kExpectedForce[%d][%d] = {\n", kAccuracyCount, kDepthCount);
  for (int a = 0; a < kAccuracyCount; ++a) {
    std::fprintf(out, "    {");
    for (int i = 0; i < kDepthCount; ++i) std::fprintf(out, "%s%.17g", i ? ", " : "", forces[a][i]);
    std::fprintf(out, "},\n");
  }
  std::fprintf(out, "};\n");
  const char* names[2] = {"kExpectedKphi", "kExpectedKc"};
  const double* values[2] = {k_phi, k_c};
  for (int v = 0; v < 2; ++v) {
    std::fprintf(out, "constexpr double %s[%d] = {", names[v], kAccuracyCount);
    for (int a = 0; a < kAccuracyCount; ++a) std::fprintf(out, "%s%.17g", a ? ", " : "", values[v][a]);
    std::fprintf(out, "};\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gen_expected OUTPUT.inc\n");
    return 2;
  }
  std::FILE* out = std::fopen(argv[1], "w");
  if (out == nullptr) return 2;
  const int rc = emit(out);
  if (std::fclose(out) != 0 || rc != 0) {
    std::fprintf(stderr, "gen_expected: failed\n");
    std::remove(argv[1]);
    return 1;
  }
  return 0;
}
