// "Never NaN" over the corners of the accepted input box, float and double
// (issue 18 item 4): every field at both ends of its range (malt::field_range),
// μ_gg at the smallest value punching with the table7 rule allows, φ exactly
// 0 in both failure modes, body_length 0 and endless, depths at the surface,
// at h, just past h, at the body's end, just past it, and at ±depth_max.
// Every output must be finite, continuous across h and the body's end, and
// equal to an independent long-double evaluation of Eq. 4-15 written out
// here (coefficients from Eq. 14 in closed form or from the long-double
// reference quadrature of Eq. 7-8), never to the code's own value at another
// setting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "reference_coefficients.hpp"
#include "test_helpers.hpp"

namespace {

using LD = long double;
constexpr LD kPi = 3.141592653589793238462643383279502884L;

struct Factors {
  LD K_phi, K_c;
};

/// Eq. 14 as printed, K_c = (K_φ - 1) cot φ, with its φ → 0 limits (1, 2 + π).
Factors punching_exact(LD phi) {
  if (phi == 0) return {1.0L, 2.0L + kPi};
  const LD s = std::sin(phi);
  const LD K_phi = (1 + s) / (1 - s) * std::exp(kPi * std::tan(phi));
  return {K_phi, (K_phi - 1) / std::tan(phi)};
}

/// J'(φ) = (∫₀¹ ηA dη - 1/2) / sin φ from the reference quadrature.
LD j_prime(LD phi) {
  const auto r = malt::reference::general_failure(phi);
  return (r.integral - 0.5L) / std::sin(phi);
}

/// Eq. 7-8 by the reference. At φ = 0, A = 1 makes K_φ = 1 exactly and
/// K_c = (2 + π) + 2 J'(0) (the punching limit plus the slip-line term),
/// with J'(0) extrapolated (cubic, from h, 2h, 3h, 4h) from the reference:
/// good to about 4e-9 (kZeroPhiTolerance).
Factors general_exact(LD phi) {
  static std::map<LD, Factors> cache;
  const auto it = cache.find(phi);
  if (it != cache.end()) return it->second;
  Factors f{};
  if (phi == 0) {
    const LD h = 0.005L;
    const LD j0 = 4 * j_prime(h) - 6 * j_prime(2 * h) + 4 * j_prime(3 * h) - j_prime(4 * h);
    f = {1.0L, 2.0L + kPi + 2 * j0};
  } else {
    const auto r = malt::reference::general_failure(phi);
    f = {r.K_phi, r.K_c};
  }
  cache[phi] = f;
  return f;
}

constexpr double kZeroPhiTolerance = 2e-8;

/// Relative bound on each setting's coefficients (docs/accuracy.md measures
/// the errors; GeneralFailure.EverySetting… asserts these in double).
double coefficient_tolerance(malt::Accuracy a, malt::FailureMode mode) {
  if (mode == malt::FailureMode::punching) return 0.0;
  switch (a) {
    case malt::Accuracy::fast: return 1e-9;
    case malt::Accuracy::low: return 1e-4;
    case malt::Accuracy::standard: return 1e-6;
    case malt::Accuracy::high: return 1e-12;
  }
  return 1.0;
}

template <typename T>
struct Case {
  malt::SoilT<T> soil;
  malt::IntruderT<T> tool;
  malt::Options opt;
};

struct Expected {
  LD force, friction, cohesion, slope;
};

/// Eq. 4 with Eq. 5-6, 9, 15 and Table 7 in long double, from the same
/// inputs widened exactly; past the tip f(Θ) V(h) + S(h)(z - h).
template <typename T>
Expected expected(const Case<T>& c, LD z) {
  const LD phi = c.soil.friction_angle, theta = c.tool.tip_half_angle, l = c.tool.base_half_width;
  const malt::ShapeInfo& row = malt::describe(c.tool.shape);
  const int m = row.section_exponent;
  LD a = static_cast<LD>(row.section_factor) * std::pow(std::tan(theta), m);
  if (row.uses_prism_length) a *= static_cast<LD>(c.tool.prism_length);
  const LD h = l / std::tan(theta);
  const LD body = c.tool.body_length;
  const LD zt = std::min(std::max(z, 0.0L), h);
  const LD zb = z > h ? std::min(z, h + body) - h : 0.0L;
  const LD S_tip = a * std::pow(zt, m);
  const LD V_tip = S_tip * zt / (m + 1);
  const LD S_h = a * std::pow(h, m);
  const LD S = z > 0 ? (z > h ? S_h : S_tip) : 0.0L;
  const LD V_body = S_h * zb;
  const LD beta = kPi / 4 - phi / 2;
  const LD f = theta > beta ? std::tan(theta) / std::tan(beta) : 1.0L;
  const LD mu = c.tool.interface_friction;
  LD factor = 1;
  if (c.opt.interface_friction) {
    const LD n = mu == 0 ? 0.0L : (phi == 0 ? 1.0L : std::min(1.0L, mu / std::tan(phi)));
    factor = n + (1 - n * n) / 2;
  }
  const bool punching = c.opt.failure_mode == malt::FailureMode::punching;
  const Factors k = punching ? punching_exact(phi) : general_exact(phi);
  const LD C = c.soil.cohesion;
  const LD C_bulk =
      punching && c.opt.cohesion_rule == malt::CohesionRule::table7 && C > 0 ? c.soil.packing_fraction * C /
                                                                                 static_cast<LD>(c.soil.grain_friction)
                                                                           : C;
  const LD gamma = static_cast<LD>(c.soil.grain_density) * c.soil.packing_fraction * c.soil.gravity;
  const LD N = c.tool.tooth_count;
  Expected e{};
  e.friction = N * factor * k.K_phi * gamma * (f * V_tip + V_body);
  e.cohesion = N * factor * k.K_c * C_bulk * S;
  e.force = e.friction + e.cohesion;
  const LD dS = z > 0 && z < h ? m * a * std::pow(z, m - 1) : 0.0L;
  const LD rate = z > 0 && z < h ? f * S_tip : (z > h && z < h + body ? S_h : 0.0L);
  e.slope = N * factor * (k.K_phi * gamma * rate + k.K_c * C_bulk * dS);
  return e;
}

template <typename T>
void expect_close(T got, LD want, double rel, double abs_floor, const char* what, int id, LD z) {
  ASSERT_TRUE(std::isfinite(got)) << what << " case " << id << " z=" << static_cast<double>(z);
  const LD err = std::fabs(static_cast<LD>(got) - want);
  EXPECT_LE(static_cast<double>(err), rel * static_cast<double>(std::fabs(want)) + abs_floor)
      << what << " case " << id << " z=" << static_cast<double>(z) << " got " << static_cast<double>(got) << " want "
      << static_cast<double>(want);
}

/// Every corner of the accepted box in T; each case checked at every depth.
template <typename T>
void check_corners(int& id) {
  const double type_floor = std::is_same<T, float>::value ? 6e-6 : 1e-12;
  const double abs_floor = std::is_same<T, float>::value ? 1e-30 : 1e-290;
  id = 0;
  for (double phi : {0.0, malt::limits::friction_angle_max})
  for (double rho : {malt::limits::grain_density_min, malt::limits::grain_density_max})
  for (double psi : {malt::limits::packing_fraction_min, malt::limits::packing_fraction_max})
  for (double g : {malt::limits::gravity_min, malt::limits::gravity_max})
  for (double cohesion : {0.0, malt::limits::cohesion_max})
  for (bool mu_gg_smallest : {true, false})
  for (const malt::ShapeInfo& row : malt::kShapes)
  for (double theta : {malt::limits::tip_half_angle_min, malt::limits::tip_half_angle_max})
  for (double l : {1e-6, malt::limits::base_half_width_max})
  for (double l_c : {1e-6, malt::limits::prism_length_max})
  for (double body : {0.0, double(INFINITY)})
  for (double mu_og : {0.0, malt::limits::interface_friction_max})
  for (unsigned teeth : {1U, malt::limits::tooth_count_max})
  for (auto mode : {malt::FailureMode::general, malt::FailureMode::punching})
  for (auto rule : {malt::CohesionRule::as_given, malt::CohesionRule::table7})
  for (bool eq15 : {false, true}) {
    if (!row.uses_prism_length && l_c != 1e-6) continue;  // l_c unused
    Case<T> c;
    c.soil.friction_angle = static_cast<T>(phi);
    c.soil.grain_density = static_cast<T>(rho);
    c.soil.packing_fraction = static_cast<T>(psi);
    c.soil.gravity = static_cast<T>(g);
    c.soil.cohesion = static_cast<T>(cohesion);
    c.tool.shape = row.shape;
    c.tool.tip_half_angle = static_cast<T>(theta);
    c.tool.base_half_width = static_cast<T>(l);
    c.tool.prism_length = static_cast<T>(l_c);
    c.tool.body_length = static_cast<T>(body);
    c.tool.interface_friction = static_cast<T>(mu_og);
    c.tool.tooth_count = static_cast<std::uint16_t>(teeth);
    c.opt.failure_mode = mode;
    c.opt.cohesion_rule = rule;
    c.opt.interface_friction = eq15;
    c.opt.accuracy = static_cast<malt::Accuracy>(id % 4);
    // μ_gg: its upper bound, or the smallest the other fields allow.
    const malt::FieldRange<T> range = malt::field_range(malt::Field::grain_friction, c.soil, c.tool, c.opt);
    c.soil.grain_friction =
        mu_gg_smallest ? (range.lo_open ? std::nextafter(range.lo, T(1)) : range.lo) : static_cast<T>(range.hi);
    ++id;

    malt::Model<T> model;
    const malt::ConfigResult r = malt::Model<T>::configure(c.soil, c.tool, c.opt, model);
    EXPECT_TRUE(r.ok()) << "case " << id << ": " << malt::field_name(r.field) << " " << malt::status_name(r.status);
    if (!r.ok()) continue;
    const auto& k = model.coefficients();
    for (T v : {k.K_phi, k.K_c, k.tip_correction, k.bulk_cohesion, k.characteristic_depth, k.friction_factor})
      ASSERT_TRUE(std::isfinite(v)) << "coefficient of case " << id;
    EXPECT_LE(static_cast<double>(k.bulk_cohesion), malt::limits::cohesion_max * (1 + 1e-6)) << id;

    double rel = std::max(coefficient_tolerance(c.opt.accuracy, mode), type_floor);
    if (phi == 0.0 && mode == malt::FailureMode::general) rel = std::max(rel, kZeroPhiTolerance);
    const T h = model.geometry().tip_height();
    const T end = model.geometry().total_length();
    const T inf = std::numeric_limits<T>::infinity();
    const T depth_max = malt::Model<T>::depth_limit;
    std::vector<T> depths = {-depth_max, T(-0.0), T(0), h / T(1000), h / T(2), h, std::nextafter(h, inf), depth_max};
    if (std::isfinite(end) && end < depth_max) {
      depths.push_back(end);
      depths.push_back(std::nextafter(end, inf));
    }
    for (T z : depths) {
      if (std::fabs(z) > depth_max) continue;
      const malt::ForceResult<T> f = model.force(z);
      ASSERT_EQ(f.status, malt::Status::ok) << id;
      const Expected e = expected(c, static_cast<LD>(z));
      expect_close(f.force, e.force, rel, abs_floor, "force", id, z);
      expect_close(f.friction, e.friction, rel, abs_floor, "friction", id, z);
      expect_close(f.cohesion, e.cohesion, rel, abs_floor, "cohesion", id, z);
      ASSERT_TRUE(std::isfinite(f.slope)) << id;
      const bool on_a_joint = z == h || z == std::nextafter(h, inf) || z == end;  // one-sided derivatives
      if (!on_a_joint) expect_close(f.slope, e.slope, rel, abs_floor, "slope", id, z);
    }
    // Continuous across the tip height and the body's end.
    const T at_h = model.force(h).force, past_h = model.force(std::nextafter(h, inf)).force;
    EXPECT_LE(std::fabs(past_h - at_h), T(4) * static_cast<T>(type_floor) * at_h + static_cast<T>(abs_floor)) << id;
    if (std::isfinite(end) && end < depth_max) {
      EXPECT_EQ(model.force(std::nextafter(end, inf)).force, model.force(end).force) << id;
      EXPECT_EQ(model.force(depth_max).force, model.force(end).force) << id;
    }
    EXPECT_EQ(model.force(T(0)).force, T(0));
    EXPECT_EQ(model.force(-depth_max).force, T(0));
  }
}

}  // namespace

TEST(Corners, EveryCornerOfTheAcceptedBoxIsFiniteAndMatchesEq4InDouble) {
  int cases = 0;
  check_corners<double>(cases);
  EXPECT_EQ(cases, 65536);
}

TEST(Corners, EveryCornerOfTheAcceptedBoxIsFiniteAndMatchesEq4InFloat) {
  int cases = 0;
  check_corners<float>(cases);
  EXPECT_EQ(cases, 65536);
}

// The case that made Inf and NaN with Status::ok: punching, table7, a tiny
// μ_gg. It is now refused by name, with the bound that keeps C' finite.
TEST(Corners, TinyGrainFrictionNoLongerOverflowsTheBulkCohesion) {
  malt::Soilf s;
  s.cohesion = 1e9f;
  s.grain_friction = 1e-38f;
  const malt::Options punching = malt::Options::modified(malt::FailureMode::punching);
  malt::Modelf m;
  const malt::ConfigResult r = malt::Modelf::configure(s, malt::Intruderf{}, punching, m);
  EXPECT_EQ(r.status, malt::Status::inconsistent);
  EXPECT_EQ(r.field, malt::Field::grain_friction);
  EXPECT_FALSE(m.configured());
  const malt::FieldRange<float> range = malt::field_range(malt::Field::grain_friction, s, malt::Intruderf{}, punching);
  EXPECT_TRUE(range.depends);
  EXPECT_FLOAT_EQ(range.lo, 0.6f);  // ψ C / 1e9
  s.grain_friction = range.lo;
  ASSERT_TRUE(malt::Modelf::configure(s, malt::Intruderf{}, punching, m).ok());
  for (float z : {-0.01f, 0.0f, 0.02f, 1.0f}) {
    const auto f = m.force(z);
    EXPECT_TRUE(std::isfinite(f.force) && std::isfinite(f.slope)) << z;
  }
  // The rule that does not divide keeps every μ_gg.
  malt::Options as_given = punching;
  as_given.cohesion_rule = malt::CohesionRule::as_given;
  s.grain_friction = 0.0f;
  EXPECT_TRUE(malt::Modelf::configure(s, malt::Intruderf{}, as_given, m).ok());
}

// Eq. 15 at φ = 0: n = μ_og / tan φ has no limit at (μ_og, φ) = (0, 0).
// The model takes μ_og = 0 as a frictionless tool (factor 1/2 for every φ,
// as the paper states) and any μ_og > 0 at φ = 0 as saturated (n = 1): both
// finite, each continuous along its own path, and the jump between them is
// Eq. 15's own (docs/model.md, "Eq. 15 at the edges").
TEST(Corners, InterfaceFrictionZeroAgainstZeroPlusAtZeroFrictionAngle) {
  for (auto mode : {malt::FailureMode::general, malt::FailureMode::punching}) {
    const malt::Options opt = malt::Options::modified(mode);
    auto force_at = [&](double phi, double mu_og) {
      malt::Soil s;
      s.friction_angle = phi;
      s.cohesion = 500;
      malt::Intruder t;
      t.interface_friction = mu_og;
      malt::Modeld m;
      EXPECT_TRUE(malt::Modeld::configure(s, t, opt, m).ok());
      const auto f = m.force(0.03);
      EXPECT_TRUE(std::isfinite(f.force));
      return f.force;
    };
    const double smooth = force_at(0.0, 0.0);
    const double rough = force_at(0.0, std::numeric_limits<double>::denorm_min());
    EXPECT_NEAR(smooth / rough, 0.5, 1e-15);  // the factor 1/2 against 1
    // Along μ_og = 0 the force is continuous in φ → 0 ...
    EXPECT_NEAR(force_at(1e-9, 0.0) / smooth, 1.0, 1e-6);
    // ... and along φ = 0 in μ_og → 0⁺.
    EXPECT_NEAR(force_at(0.0, 1e-12) / rough, 1.0, 1e-15);
    // For φ > 0 the factor is continuous in μ_og at 0: n = μ_og / tan φ → 0.
    EXPECT_NEAR(force_at(0.1, 1e-12) / force_at(0.1, 0.0), 1.0, 1e-9);
  }
}
