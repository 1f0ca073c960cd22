// Cortex-M4F self-test of malt::Model<float>: configures the paper's type C
// cone at Accuracy::fast and ::standard, evaluates force() at the depths of
// selftest_case.hpp and compares with Model<double> values computed on the
// build host (selftest_expected.inc, written by gen_expected at build time).
// Prints one line per check over semihosting; main() returns the number of
// failures, and the reset handler turns 0 into a successful qemu exit.
//
// The comparison itself runs in float: rounding a double expected value to
// float moves it by at most 6e-8 relative, 1/1600 of the tolerance, and the
// program then links no soft-float double arithmetic of its own, so its
// size is that of a float-only firmware (docs/firmware-size.md).
#include <cmath>
#include <cstdint>
#include <limits>

#include "malt/identifier.hpp"
#include "malt/model.hpp"
#include "selftest_case.hpp"
#include "semihost.h"

namespace {

#include "selftest_expected.inc"

#ifdef MALT_SELFTEST_NEGATIVE_CONTROL
// Negative control build: every non-zero expected force off by 3e-4
// relative, so a working self-test must report failures and exit non-zero.
constexpr double kPerturbation = 1.0 + 3e-4;
#else
constexpr double kPerturbation = 1.0;
#endif

constexpr float kRelativeTolerance = 1e-4f;

/// A fixed line buffer: no printf (newlib-nano prints no floats by default,
/// and its stdio would pull in heap and syscalls).
class Line {
 public:
  Line& character(char c) {
    if (used_ < kSize - 1) buf_[used_++] = c;
    buf_[used_] = '\0';
    return *this;
  }
  Line& text(const char* s) {
    while (*s != '\0') character(*s++);
    return *this;
  }
  /// v as ±d.dddddde±XX: seven significant digits, enough to read a float.
  Line& number(float v) {
    if (std::isnan(v)) return text("nan");
    if (v < 0.0f) {
      character('-');
      v = -v;
    }
    if (std::isinf(v)) return text("inf");
    int exponent = 0;
    if (v > 0.0f) {
      for (; v >= 10.0f; v /= 10.0f) ++exponent;
      for (; v < 1.0f; v *= 10.0f) --exponent;
    }
    auto mantissa = static_cast<std::uint32_t>(v * 1e6f + 0.5f);
    if (mantissa >= 10000000U) {  // rounding carried into an eighth digit
      mantissa /= 10U;
      ++exponent;
    }
    char digits[7];
    for (int i = 6; i >= 0; --i) {
      digits[i] = static_cast<char>('0' + mantissa % 10U);
      mantissa /= 10U;
    }
    character(digits[0]).character('.');
    for (int i = 1; i < 7; ++i) character(digits[i]);
    text(exponent < 0 ? "e-" : "e+");
    const int e = exponent < 0 ? -exponent : exponent;
    return character(static_cast<char>('0' + e / 10 % 10)).character(static_cast<char>('0' + e % 10));
  }
  const char* c_str() const { return buf_; }
  void write() {
    text("\n");
    semihost_write(buf_);
    used_ = 0;
    buf_[0] = '\0';
  }

 private:
  static constexpr int kSize = 160;
  char buf_[kSize]{};
  int used_{0};
};

int failures = 0;

/// |actual - expected| <= 1e-4 |expected| (exact match when expected is 0).
void check(const char* what, float actual, double expected_double) {
  const auto expected = static_cast<float>(expected_double);
  const float error = std::fabs(actual - expected);
  const bool ok = expected == 0.0f ? actual == 0.0f : error <= kRelativeTolerance * std::fabs(expected);
  const float relative = expected == 0.0f ? error : error / std::fabs(expected);
  if (!ok) ++failures;
  Line line;
  line.text(ok ? "  ok   " : "  FAIL ").text(what).text(" float=").number(actual).text(" double=").number(expected);
  line.text(" rel=").number(relative).write();
}

const char* accuracy_name(malt::Accuracy a) { return a == malt::Accuracy::fast ? "fast" : "standard"; }

void check_accuracy(int a) {
  using namespace malt_selftest;
  const malt::Accuracy accuracy = kAccuracies[a];
  Line line;
  line.text("Model<float>, type C cone, Accuracy::").text(accuracy_name(accuracy)).write();
  malt::Modelf model;
  const malt::ConfigResult r = malt::Modelf::configure(soil<float>(), intruder<float>(), options(accuracy), model);
  if (!r.ok()) {
    ++failures;
    line.text("  FAIL configure: ").text(malt::status_name(r.status)).text(" ").text(malt::field_name(r.field)).write();
    return;
  }
  check("K_phi           ", model.coefficients().K_phi, kExpectedKphi[a]);
  check("K_c             ", model.coefficients().K_c, kExpectedKc[a]);
  for (int i = 0; i < kDepthCount; ++i) {
    const malt::ForceResult<float> f = model.force(kDepths[i]);
    if (f.status != malt::Status::ok) {
      ++failures;
      line.text("  FAIL force status: ").text(malt::status_name(f.status)).write();
    }
    Line what;
    what.text("F(z=").number(kDepths[i]).text(")");
    check(what.c_str(), f.force, kExpectedForce[a][i] * kPerturbation);
  }
  // Invalid depths are rejected with a status and zeros, never NaN.
  const float bad[2] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()};
  for (float z : bad) {
    const malt::ForceResult<float> f = model.force(z);
    const bool ok = f.status == malt::Status::not_finite && f.force == 0.0f;
    if (!ok) ++failures;
    line.text(ok ? "  ok   " : "  FAIL ").text("F(z=").number(z).text(") status=");
    line.text(malt::status_name(f.status)).write();
  }
}

/// The online identifier in float on the target: noise-free samples of the
/// same type C cone with C = 800 Pa, the surface searched over ±5 mm. The
/// truth is the model's input, so no host value is needed: φ within 0.05°
/// and C' within 1 % (docs/identifier.md gives the host's float bounds).
void check_identifier() {
  using namespace malt_selftest;
  Line line;
  line.text("Identifier<float>, type C cone, C = 800 Pa, z0 searched").write();
  malt::Modelf truth;
  malt::Identifierf id;
  const bool ok_model = malt::Modelf::configure(soil<float>(), intruder<float>(), options(malt::Accuracy::fast), truth).ok();
  malt::SoilT<float> known = soil<float>();
  known.cohesion = 0.0f;
  const bool ok_id =
      malt::Identifierf::configure(known, intruder<float>(), options(malt::Accuracy::fast), malt::IdentifierConfigf{}, id).ok();
  if (!ok_model || !ok_id) {
    ++failures;
    line.text("  FAIL configure").write();
    return;
  }
  for (int i = 1; i <= 300; ++i) {
    const float z = 0.075f * static_cast<float>(i) / 300.0f;
    id.update(z, truth.force(z).force);
    if (i % 10 == 0) id.estimate();
  }
  const malt::SoilEstimate<float> e = id.estimate();
  const float phi = soil<float>().friction_angle;
  const bool phi_ok = e.valid && std::fabs(e.friction_angle - phi) <= 0.05f * 0.017453293f;
  const bool coh_ok = e.valid && std::fabs(e.bulk_cohesion - 800.0f) <= 8.0f;
  if (!phi_ok) ++failures;
  if (!coh_ok) ++failures;
  line.text(phi_ok ? "  ok   " : "  FAIL ").text("phi=").number(e.friction_angle).text(" truth=").number(phi).write();
  line.text(coh_ok ? "  ok   " : "  FAIL ").text("C'=").number(e.bulk_cohesion).text(" truth=").number(800.0f).write();
}

}  // namespace

int main() {
  semihost_write("malt selftest (Cortex-M4F, float) vs host Model<double>, tolerance 1e-4 relative\n");
  for (int a = 0; a < malt_selftest::kAccuracyCount; ++a) check_accuracy(a);
  check_identifier();
  Line line;
  line.text(failures == 0 ? "selftest: PASS" : "selftest: FAIL").write();
  return failures;
}
