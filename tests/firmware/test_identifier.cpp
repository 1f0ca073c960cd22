// The online soil identifier on synthetic runs of known answer
// (identifier_synth.hpp): recovery within tolerances derived from the
// noise, the hard cases, input handling, float against double.
//
// Tolerances. The identifier reports 1σ of φ and C' by the delta method
// from its own covariance (σ² M⁻¹ with σ² from the residual) plus z0's
// share. MonteCarloSigmaIsCalibrated checks that σ against the scatter
// of 40 independent noise draws; the recovery tests then allow 4σ plus a
// floor for what the noise does not explain: 0.1° and 2 % + 5 Pa (the
// MEASURED_FORCE quantum of 0.1 N, the z0 grid interpolation). On top,
// σ itself must stay below a bound proportional to the noise level, so a
// test cannot pass by reporting a huge σ.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "identifier_synth.hpp"
#include "malt/malt.hpp"

namespace {

using malt_test::kDeg;
using malt_test::SynthRun;

template <typename T = double>
malt::SoilEstimate<T> identify(const SynthRun& run, malt::IdentifierConfigT<T> cfg = {}, bool every_sample = false) {
  malt::Identifier<T> id;
  const malt::Soil ks = malt_test::known_soil_of(run.type);
  const malt::Intruder ki = malt_test::intruder_of(run.shape);
  malt::SoilT<T> soil;
  soil.friction_angle = static_cast<T>(ks.friction_angle);
  soil.grain_density = static_cast<T>(ks.grain_density);
  soil.packing_fraction = static_cast<T>(ks.packing_fraction);
  soil.gravity = static_cast<T>(ks.gravity);
  malt::IntruderT<T> tool;
  tool.shape = ki.shape;
  tool.tip_half_angle = static_cast<T>(ki.tip_half_angle);
  tool.base_half_width = static_cast<T>(ki.base_half_width);
  tool.prism_length = static_cast<T>(ki.prism_length);
  tool.interface_friction = static_cast<T>(ki.interface_friction);
  const malt::IdentifierConfigResult r =
      malt::Identifier<T>::configure(soil, tool, malt_test::options_of(run.type), cfg, id);
  EXPECT_TRUE(r.ok());
  malt::SoilEstimate<T> e;
  int i = 0;
  for (const malt_test::Sample& s : malt_test::synthesize(run)) {
    id.update(static_cast<T>(s.z), static_cast<T>(s.force));
    // The gate needs estimates along the way, as a node computes them.
    if (every_sample || ++i % 10 == 0) e = id.estimate();
  }
  return id.estimate();
}

const char* shape_label(malt::Shape s) { return malt::describe(s).label; }

struct Tolerance {
  double phi, cohesion;
};

Tolerance tolerance_of(const malt::SoilEstimate<double>& e, const malt_test::Truth& t) {
  return Tolerance{4 * e.friction_angle_sigma + 0.1 * kDeg, 4 * e.bulk_cohesion_sigma + 0.02 * t.cohesion + 5.0};
}

// Types A-D, dry and cohesive, three shapes; every run with 3 outliers,
// the surface 2 mm below nominal and the MEASURED_FORCE quantum.
class Recovery : public ::testing::TestWithParam<double> {};

TEST_P(Recovery, EveryTypeSoilAndShapeWithinNoiseTolerance) {
  const double noise = GetParam();
  for (const auto& type : malt_test::kTypes) {
    for (bool cohesive : {false, true}) {
      for (int shape = 0; shape < 3; ++shape) {
        SynthRun run;
        run.type = type;
        run.cohesive = cohesive;
        run.shape = static_cast<malt::Shape>(shape);
        run.noise = noise;
        run.outliers = 3;
        run.offset = 0.002;
        run.quantum = malt_test::kMeasuredForceQuantum;
        const malt_test::Truth truth = malt_test::truth_of(run);
        const malt::SoilEstimate<double> e = identify(run);
        SCOPED_TRACE(testing::Message() << type.name << (cohesive ? " cohesive " : " dry ") << shape_label(run.shape)
                                        << " noise " << noise);
        ASSERT_TRUE(e.valid);
        const Tolerance tol = tolerance_of(e, truth);
        EXPECT_NEAR(e.friction_angle, truth.phi, tol.phi);
        EXPECT_NEAR(e.bulk_cohesion, truth.cohesion, tol.cohesion);
        EXPECT_EQ(e.mode, truth.mode);
        EXPECT_NEAR(e.surface_offset, run.offset, 0.5e-3 + 4 * e.surface_offset_sigma);
        // σ grows with the noise, and no faster than it: 1.5° and 40 %
        // (or 80 Pa dry) at 10 %.
        EXPECT_LT(e.friction_angle_sigma, 15.0 * noise * kDeg);
        EXPECT_LT(e.bulk_cohesion_sigma, 4.0 * noise * std::fmax(truth.cohesion, 200.0));
        EXPECT_EQ(e.flags & (malt::id_flag_depth_range | malt::id_flag_not_separable | malt::id_flag_outside_model), 0);
        EXPECT_GE(e.outliers, 1U);  // the 3 F and 0 N samples were gated
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Noise, Recovery, ::testing::Values(0.01, 0.05, 0.10));

TEST(Identifier, MonteCarloSigmaIsCalibrated) {
  // Type C cohesive cone, 5 % noise: the scatter of φ and C' over 40 draws
  // against the mean reported σ.
  double sum_phi = 0, sum_coh = 0, sq_phi = 0, sq_coh = 0, sig_phi = 0, sig_coh = 0;
  const int draws = 40;
  for (int i = 0; i < draws; ++i) {
    SynthRun run;
    run.cohesive = true;
    run.noise = 0.05;
    run.offset = 0.002;
    run.seed = static_cast<std::uint32_t>(100 + i);
    const malt_test::Truth t = malt_test::truth_of(run);
    const auto e = identify(run);
    const double dp = e.friction_angle - t.phi, dc = e.bulk_cohesion - t.cohesion;
    sum_phi += dp;
    sum_coh += dc;
    sq_phi += dp * dp;
    sq_coh += dc * dc;
    sig_phi += e.friction_angle_sigma / draws;
    sig_coh += e.bulk_cohesion_sigma / draws;
  }
  const double rms_phi = std::sqrt(sq_phi / draws), rms_coh = std::sqrt(sq_coh / draws);
  EXPECT_GT(sig_phi, 0.4 * rms_phi);
  EXPECT_LT(sig_phi, 2.5 * rms_phi);
  EXPECT_GT(sig_coh, 0.4 * rms_coh);
  EXPECT_LT(sig_coh, 2.5 * rms_coh);
  // Unbiased within the scatter of the mean.
  EXPECT_LT(std::fabs(sum_phi / draws), 3 * rms_phi / std::sqrt(double(draws)) + 0.02 * kDeg);
  EXPECT_LT(std::fabs(sum_coh / draws), 3 * rms_coh / std::sqrt(double(draws)) + 0.01 * 800);
}

TEST(Identifier, SigmaCoversWithTheSurfaceSearched) {
  // Type C 800 Pa cone, z0 searched over the default ±5 mm, a constant noise
  // σ (0.3 % of the deepest force), 20 seeds: the RMS of error/σ of φ, C'
  // and z0 lies near 1 (here 0.95, 0.96, 1.01 with the surface on a grid
  // point, 1.12, 1.15, 1.19 between two). With z0 from a parabola through
  // the grid and its share taken as uncorrelated (before z0 was fitted) it
  // was 1.97, 2.08 and 2.72 on the grid point, failing the bound, and
  // 0.84-0.88 between.
  malt::Soil s;
  s.cohesion = 800;
  const malt::Intruder tool;
  const malt::Options options = malt::Options::modified(malt::FailureMode::general);
  malt::Modeld m;
  ASSERT_TRUE(malt::Modeld::configure(s, tool, options, m).ok());
  const double h = m.geometry().tip_height();
  const double noise = 0.003 * m.force(1.5 * h).force;
  malt::Soil known = s;  // what the identifier is told: not φ, not C
  known.friction_angle = 0.5;
  known.cohesion = 0;
  for (double surface : {0.0, 0.0006}) {
    double phi2 = 0, coh2 = 0, z2 = 0;
    const int seeds = 20;
    for (int seed = 1; seed <= seeds; ++seed) {
      malt::Identifierd id;
      ASSERT_TRUE(malt::Identifierd::configure(known, tool, options, {}, id).ok());
      std::mt19937 rng(static_cast<std::uint32_t>(seed));
      std::normal_distribution<double> gauss(0, 1);
      for (int i = 1; i <= 600; ++i) {
        const double z = 1.5 * h * i / 600;
        id.update(z, m.force(z - surface).force + noise * gauss(rng));
        if (i % 10 == 0) id.estimate();
      }
      const auto e = id.estimate();
      const auto& g = e.candidates[0];
      ASSERT_TRUE(e.valid);
      ASSERT_FALSE(g.outside_model);
      ASSERT_EQ(e.flags & malt::id_flag_offset_not_separable, 0);
      phi2 += std::pow((g.friction_angle - s.friction_angle) / g.friction_angle_sigma, 2) / seeds;
      coh2 += std::pow((g.bulk_cohesion - m.coefficients().bulk_cohesion) / g.bulk_cohesion_sigma, 2) / seeds;
      z2 += std::pow((e.surface_offset - surface) / e.surface_offset_sigma, 2) / seeds;
    }
    SCOPED_TRACE(surface);
    EXPECT_GT(std::sqrt(phi2), 0.5);
    EXPECT_LT(std::sqrt(phi2), 1.6);
    EXPECT_GT(std::sqrt(coh2), 0.5);
    EXPECT_LT(std::sqrt(coh2), 1.6);
    EXPECT_GT(std::sqrt(z2), 0.5);
    EXPECT_LT(std::sqrt(z2), 1.6);
  }
}

TEST(Identifier, ForceFrameQuantumNoNoise) {
  // The FORCE frame's 0.5 N resolution alone (no noise): the worst of the
  // quantisation a bus-recorded force can carry.
  for (const auto& type : malt_test::kTypes) {
    SynthRun run;
    run.type = type;
    run.cohesive = true;
    run.noise = 0.0;
    run.quantum = malt_test::kForceFrameQuantum;
    const malt_test::Truth t = malt_test::truth_of(run);
    const auto e = identify(run);
    SCOPED_TRACE(type.name);
    EXPECT_NEAR(e.friction_angle, t.phi, 0.2 * kDeg);
    EXPECT_NEAR(e.bulk_cohesion, t.cohesion, 0.05 * t.cohesion);
  }
}

TEST(Identifier, KnownSurfaceExact) {
  // No noise, no offset, the surface known: the truth to solve tolerance.
  malt::IdentifierConfig cfg;
  cfg.offset_half_range = 0;
  for (const auto& type : malt_test::kTypes) {
    SynthRun run;
    run.type = type;
    run.cohesive = true;
    run.noise = 0.0;
    const malt_test::Truth t = malt_test::truth_of(run);
    const auto e = identify(run, cfg);
    EXPECT_NEAR(e.friction_angle, t.phi, 1e-6);
    EXPECT_NEAR(e.bulk_cohesion, t.cohesion, 1e-5 * t.cohesion);
    EXPECT_EQ(e.surface_offset, 0.0);
  }
}

// Samples in all three parts of a short-bodied cone (tip, body, past the
// body, where the model holds the force at full burial) for every z0 grid
// point: the sums kept by part must rebuild the same fit.
TEST(Identifier, TipBodyAndPastTheBody) {
  malt::Intruder tool;
  malt::Modeld probe;
  ASSERT_TRUE(malt::Modeld::configure(malt::Soil{}, tool, malt::Options{}, probe).ok());
  const double h = probe.geometry().tip_height();
  tool.body_length = 0.5 * h;
  for (const double offset : {0.0, 0.002}) {
    for (const auto& type : malt_test::kTypes) {
      SCOPED_TRACE(std::string(1, type.name) + (offset > 0 ? ", surface searched" : ", surface known"));
      const malt::Soil soil = malt_test::soil_of(type, true);
      malt::Modeld m;
      ASSERT_TRUE(malt::Modeld::configure(soil, tool, malt::Options::modified(type.mode), m).ok());
      malt::IdentifierConfig cfg;
      if (offset == 0.0) cfg.offset_half_range = 0;
      malt::Identifierd id;
      ASSERT_TRUE(malt::Identifierd::configure(soil, tool, malt::Options::modified(type.mode), cfg, id).ok());
      int past = 0;
      for (int i = 1; i <= 600; ++i) {
        const double z = 2.5 * h * i / 600;
        const malt::ForceResult<double> f = m.force(z - offset);
        past += (f.flags & malt::flag_past_body) != 0;
        ASSERT_EQ(id.update(z, f.force), malt::SampleStatus::accepted);
        if (i % 50 == 0) id.estimate();
      }
      ASSERT_GT(past, 100);
      const auto e = id.estimate();
      ASSERT_TRUE(e.valid);
      const double tol_phi = offset == 0.0 ? 1e-6 : 0.2 * kDeg;
      const double tol_coh = offset == 0.0 ? 1e-5 : 0.05;
      EXPECT_NEAR(e.candidates[static_cast<int>(type.mode)].friction_angle, type.phi_deg * kDeg, tol_phi);
      EXPECT_NEAR(e.candidates[static_cast<int>(type.mode)].bulk_cohesion, m.coefficients().bulk_cohesion,
                  tol_coh * m.coefficients().bulk_cohesion);
      if (offset > 0) {
        EXPECT_NEAR(e.surface_offset, offset, 1e-4);
      }
    }
  }
}

// ---- hard cases: finite and flagged ----

void expect_finite(const malt::SoilEstimate<double>& e) {
  for (const auto& c : e.candidates) {
    EXPECT_TRUE(std::isfinite(c.friction_angle));
    EXPECT_TRUE(std::isfinite(c.friction_angle_sigma));
    EXPECT_TRUE(std::isfinite(c.bulk_cohesion));
    EXPECT_TRUE(std::isfinite(c.bulk_cohesion_sigma));
  }
  EXPECT_TRUE(std::isfinite(e.friction_angle));
  EXPECT_TRUE(std::isfinite(e.bulk_cohesion));
  EXPECT_TRUE(std::isfinite(e.surface_offset));
  EXPECT_FALSE(std::isnan(e.condition));
}

// A run from an arbitrary soil (not a paper type).
malt::SoilEstimate<double> identify_soil(const malt::Soil& soil, const malt::Intruder& tool, malt::FailureMode mode,
                                         double noise, malt::IdentifierConfig cfg = {}) {
  malt::Modeld m;
  EXPECT_TRUE(malt::Modeld::configure(soil, tool, malt::Options::modified(mode), m).ok());
  malt::Identifierd id;
  malt::Soil known = soil;
  known.friction_angle = 0.5;
  known.cohesion = 0;
  EXPECT_TRUE(malt::Identifierd::configure(known, tool, malt::Options::modified(mode), cfg, id).ok());
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  const double h = m.geometry().tip_height();
  for (int i = 1; i <= 600; ++i) {
    const double z = 1.5 * h * i / 600;
    id.update(z, m.force(z).force * (1 + noise * g(rng)));
    if (i % 10 == 0) id.estimate();
  }
  return id.estimate();
}

TEST(IdentifierHard, PhiNearZeroAndNearSixty) {
  malt::Intruder tool;
  for (double deg : {0.5, 2.0, 58.0, 59.5}) {
    malt::Soil s;
    s.friction_angle = deg * kDeg;
    s.cohesion = 0;
    const auto mode = deg < 30 ? malt::FailureMode::punching : malt::FailureMode::general;
    const auto e = identify_soil(s, tool, mode, 0.01);
    SCOPED_TRACE(deg);
    expect_finite(e);
    ASSERT_TRUE(e.valid);
    EXPECT_NEAR(e.friction_angle, s.friction_angle, 4 * e.friction_angle_sigma + 0.5 * kDeg);
  }
}

TEST(IdentifierHard, BeyondTheModelIsClampedAndFlagged) {
  // A force far above what φ = 60° gives, and one far below φ = 0's.
  malt::Identifierd id;
  malt::IdentifierConfig cfg;
  cfg.offset_half_range = 0;
  ASSERT_TRUE(malt::Identifierd::configure(malt::Soil{}, malt::Intruder{}, malt::Options{}, cfg, id).ok());
  malt::Modeld m;
  malt::Soil hard;
  hard.friction_angle = 60 * kDeg;
  malt::Modeld::configure(hard, malt::Intruder{}, malt::Options{}, m);
  for (int i = 1; i <= 200; ++i) id.update(0.0005 * i, 3 * m.force(0.0005 * i).force);
  auto e = id.estimate();
  expect_finite(e);
  EXPECT_NE(e.flags & malt::id_flag_outside_model, 0);
  EXPECT_NEAR(e.friction_angle, 60 * kDeg, 1e-9);

  id.reset();
  for (int i = 1; i <= 200; ++i) id.update(0.0005 * i, 1e-6 * m.force(0.0005 * i).force);
  e = id.estimate();
  expect_finite(e);
  EXPECT_NE(e.flags & malt::id_flag_outside_model, 0);
  EXPECT_EQ(e.friction_angle, 0.0);
}

TEST(IdentifierHard, VeryCohesiveSmallFrictionTerm) {
  // a << b: C = 1 MPa, the friction term a thousandth of the cohesion term
  // at full burial. The cohesion gain b = K_c C' is well known; splitting it
  // into K_c(φ) and C' needs φ, which rests on the tiny friction term: the
  // estimate stays finite and reports a σ of φ of degrees. (Here σ
  // under-covers: the φ error is about 2.3 σ with z0 fitted, 4.6 σ before
  // it was; with the surface known it is 1.6 σ. docs/identifier.md, "Limits".)
  malt::Soil s;
  s.cohesion = 1e6;
  malt::Modeld m;
  malt::Modeld::configure(s, malt::Intruder{}, malt::Options{}, m);
  const auto e = identify_soil(s, malt::Intruder{}, malt::FailureMode::general, 0.01);
  expect_finite(e);
  ASSERT_TRUE(e.valid);
  const double b_true = m.coefficients().K_c * m.coefficients().bulk_cohesion;
  const auto& g = e.candidates[0];
  EXPECT_NEAR(g.b, b_true, 4 * g.b_sigma + 0.02 * b_true);
  EXPECT_GT(e.friction_angle_sigma, 1.0 * kDeg);
}

TEST(IdentifierHard, InterfaceFrictionAboveTanPhi) {
  // μ_og = 0.7 > tan 17.3° = 0.31: Eq. 15 saturated (n = 1).
  malt::Soil s;
  s.friction_angle = 17.3 * kDeg;
  s.cohesion = 100;
  s.grain_friction = 0.1;
  malt::Intruder tool;
  tool.interface_friction = 0.7;
  const auto e = identify_soil(s, tool, malt::FailureMode::punching, 0.01);
  expect_finite(e);
  EXPECT_NEAR(e.friction_angle, s.friction_angle, 4 * e.friction_angle_sigma + 0.1 * kDeg);
}

TEST(IdentifierHard, DrySoilCohesionNearZero) {
  SynthRun run;
  run.noise = 0.05;
  const auto e = identify(run);
  expect_finite(e);
  EXPECT_GE(e.bulk_cohesion, 0.0);
  EXPECT_LT(e.bulk_cohesion, 4 * e.bulk_cohesion_sigma + 5.0);
}

TEST(IdentifierHard, OneRepeatedDepthAndDepthZero) {
  for (double z : {0.02, 0.0}) {
    malt::Identifierd id;
    ASSERT_TRUE(malt::Identifierd::configure(malt::Soil{}, malt::Intruder{}, malt::Options{}, {}, id).ok());
    int ignored = 0;
    for (int i = 0; i < 100; ++i) ignored += id.update(z, 10.0) == malt::SampleStatus::ignored_motion;
    EXPECT_EQ(ignored, 99);  // only the first is new depth
    const auto e = id.estimate();
    SCOPED_TRACE(z);
    expect_finite(e);
    EXPECT_FALSE(e.valid);
    EXPECT_NE(e.flags & malt::id_flag_depth_range, 0);
    EXPECT_NE(e.flags & malt::id_flag_motion_ignored, 0);
  }
}

TEST(IdentifierHard, ShallowTipOnlyIsFlaggedBeforeEnoughRange) {
  SynthRun run;
  run.cohesive = true;
  run.depth_end = 0.004;  // 4 mm, less than min_depth_range
  run.samples = 40;
  const auto e = identify(run);
  expect_finite(e);
  EXPECT_NE(e.flags & malt::id_flag_depth_range, 0);
}

TEST(IdentifierHard, SurfaceOutsideTheSearchIsFlagged) {
  // The surface 8 mm below nominal, searched over ±5 mm: the residual has
  // no interior minimum.
  SynthRun run;
  run.cohesive = true;
  run.noise = 0.01;
  run.offset = 0.008;
  const auto e = identify(run);
  expect_finite(e);
  EXPECT_NE(e.flags & malt::id_flag_offset_not_separable, 0);
  EXPECT_NEAR(e.surface_offset, 0.005, 1e-9);
}

TEST(IdentifierHard, DryBedOffsetLooksLikeCohesion) {
  // V(ζ + δ) ≈ V(ζ) + δ S(ζ): for a dry bed a surface shift is, to first
  // order, a cohesion term. Flagged, and C"s σ then covers the truth (0).
  SynthRun run;
  run.type = malt_test::kTypes[0];
  run.noise = 0.05;
  run.offset = 0.002;
  const auto e = identify(run);
  EXPECT_NE(e.flags & malt::id_flag_offset_not_separable, 0);
  EXPECT_LT(e.bulk_cohesion, 3 * e.bulk_cohesion_sigma);
}

// ---- input handling ----

TEST(IdentifierInput, BadSamplesRejectedStateKept) {
  // Two identical identifiers; one also gets bad samples, then both the
  // same estimate() calls: the results must be bit-identical.
  SynthRun run;
  run.cohesive = true;
  malt::Identifierd clean, fed;
  ASSERT_TRUE(malt::Identifierd::configure(malt_test::known_soil_of(run.type), malt_test::intruder_of(run.shape),
                                           malt_test::options_of(run.type), {}, clean)
                  .ok());
  fed = clean;
  for (const auto& s : malt_test::synthesize(run)) {
    clean.update(s.z, s.force);
    fed.update(s.z, s.force);
  }
  clean.estimate();
  fed.estimate();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double bad[][2] = {{nan, 1}, {1, nan}, {inf, 1}, {1, -inf}, {2000, 1}, {1, 1e9}};
  for (const auto& b : bad) EXPECT_EQ(fed.update(b[0], b[1]), malt::SampleStatus::rejected_input);
  const auto before = clean.estimate();
  const auto after = fed.estimate();
  EXPECT_EQ(after.friction_angle, before.friction_angle);
  EXPECT_EQ(after.bulk_cohesion, before.bulk_cohesion);
  EXPECT_EQ(after.accepted, before.accepted);
  EXPECT_EQ(after.rejected, 6U);
  EXPECT_NE(after.flags & malt::id_flag_input_rejected, 0);
  // Retracting and stationary: ignored, the statistics unchanged.
  EXPECT_EQ(fed.update(0.01, 5.0), malt::SampleStatus::ignored_motion);
  EXPECT_EQ(fed.update(run.depth_end > 0 ? run.depth_end : 1.5 * malt_test::truth_of(run).tip_height, 5.0),
            malt::SampleStatus::ignored_motion);
  const auto back = fed.estimate();
  EXPECT_EQ(back.friction_angle, clean.estimate().friction_angle);
  EXPECT_EQ(back.ignored, 2U);
  EXPECT_NE(back.flags & malt::id_flag_motion_ignored, 0);
}

TEST(IdentifierInput, NotConfigured) {
  malt::Identifierd id;
  EXPECT_EQ(id.update(0.01, 1.0), malt::SampleStatus::not_configured);
  EXPECT_FALSE(id.estimate().valid);
}

TEST(IdentifierInput, SettingsAreValidatedAndNamed) {
  malt::Identifierd id;
  malt::IdentifierConfig cfg;
  cfg.forgetting_factor = 1.5;
  auto r = malt::Identifierd::configure(malt::Soil{}, malt::Intruder{}, malt::Options{}, cfg, id);
  EXPECT_EQ(r.status, malt::Status::out_of_range);
  EXPECT_EQ(r.setting, malt::IdentifierSetting::forgetting_factor);
  EXPECT_STREQ(malt::identifier_setting_name(r.setting), "identifier.forgetting_factor");
  EXPECT_FALSE(id.configured());
  cfg = {};
  cfg.offset_count = 4;
  EXPECT_EQ(malt::Identifierd::configure(malt::Soil{}, malt::Intruder{}, malt::Options{}, cfg, id).setting,
            malt::IdentifierSetting::offset_count);
  cfg = {};
  cfg.condition_limit = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(malt::Identifierd::configure(malt::Soil{}, malt::Intruder{}, malt::Options{}, cfg, id).status,
            malt::Status::not_finite);
  malt::Soil s;
  s.grain_density = -1;
  r = malt::Identifierd::configure(s, malt::Intruder{}, malt::Options{}, {}, id);
  EXPECT_EQ(r.field, malt::Field::grain_density);
}

TEST(IdentifierInput, ForgettingTracksALayerChange) {
  // Type C down to 40 mm, then type B: with λ < 1 the estimate follows.
  malt::Modeld c, b;
  malt::Soil sc = malt_test::soil_of(malt_test::kTypes[2], false);
  malt::Soil sb = sc;
  sb.friction_angle = 30 * kDeg;
  malt::Modeld::configure(sc, malt::Intruder{}, malt::Options{}, c);
  malt::Modeld::configure(sb, malt::Intruder{}, malt::Options{}, b);
  malt::IdentifierConfig cfg;
  cfg.forgetting_factor = 0.98;
  cfg.offset_half_range = 0;
  cfg.mode = malt::ModeChoice::general;
  malt::Identifierd id;
  ASSERT_TRUE(malt::Identifierd::configure(malt::Soil{}, malt::Intruder{}, malt::Options{}, cfg, id).ok());
  for (int i = 1; i <= 800; ++i) {
    const double z = 0.1 * i / 800;
    id.update(z, z < 0.04 ? c.force(z).force : b.force(z).force);
    if (i % 10 == 0) id.estimate();
  }
  EXPECT_NEAR(id.estimate().friction_angle, 30 * kDeg, 0.5 * kDeg);
}

TEST(IdentifierModes, FixedModeAndAmbiguity) {
  // Truth general failure at φ = 28° (below the 30.3° boundary): neither
  // candidate is in its own regime, flagged; fixed general recovers 28°.
  malt::Soil s;
  s.friction_angle = 28 * kDeg;
  auto e = identify_soil(s, malt::Intruder{}, malt::FailureMode::general, 0.01);
  EXPECT_NE(e.flags & malt::id_flag_mode_ambiguous, 0);
  EXPECT_NEAR(e.candidates[0].friction_angle, 28 * kDeg, 0.3 * kDeg);
  EXPECT_GT(e.candidates[1].friction_angle, e.candidates[0].friction_angle);
  malt::IdentifierConfig cfg;
  cfg.mode = malt::ModeChoice::general;
  e = identify_soil(s, malt::Intruder{}, malt::FailureMode::general, 0.01, cfg);
  EXPECT_EQ(e.mode, malt::FailureMode::general);
  EXPECT_EQ(e.flags & malt::id_flag_mode_ambiguous, 0);
  EXPECT_NEAR(e.friction_angle, 28 * kDeg, 0.3 * kDeg);
}

// ---- float against double ----

TEST(IdentifierFloat, AgreesWithDouble) {
  // Bound: 0.1° in φ and 0.5 % + σ/2 in C', on the same samples. The
  // float statistics lose digits in the residual sums, which moves the z0
  // refinement; that shows most where C' is small against its σ. The bound
  // is empirical, not derived: 0.05° and σ/10 held on x86-64, but on
  // aarch64 (other libm, other noise samples) type C, dry, prism came out
  // 0.052° and 10 Pa (0.42 σ) apart.
  for (const auto& type : malt_test::kTypes) {
    for (bool cohesive : {false, true}) {
      for (int shape = 0; shape < 3; ++shape) {
        SynthRun run;
        run.type = type;
        run.cohesive = cohesive;
        run.shape = static_cast<malt::Shape>(shape);
        run.noise = 0.05;
        run.offset = 0.002;
        const auto d = identify<double>(run);
        const auto f = identify<float>(run);
        SCOPED_TRACE(testing::Message() << type.name << cohesive << shape);
        ASSERT_TRUE(f.valid);
        EXPECT_NEAR(static_cast<double>(f.friction_angle), d.friction_angle, 0.1 * kDeg);
        EXPECT_NEAR(static_cast<double>(f.bulk_cohesion), d.bulk_cohesion, 0.005 * d.bulk_cohesion + 0.5 * d.bulk_cohesion_sigma);
        EXPECT_EQ(f.mode, d.mode);
      }
    }
  }
}

}  // namespace
