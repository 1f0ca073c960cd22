// Synthetic penetration runs of known answer for the identifier: the model
// itself (Eq. 4) at the true soil, pushed through a free surface at z0, with
// relative Gaussian noise, outliers and the CAN frame's force quantum.
// Shared by tests/firmware/test_identifier.cpp and tools/identifier_error_table.cpp.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>
#include <cstddef>
#include <vector>

#include "malt/malt.hpp"
#include "test_helpers.hpp"

namespace malt_test {

/// MEASURED_FORCE's resolution in msgs/can/malt_node.dbc (0.1 N) and the
/// FORCE frame's (0.5 N); test_identifier checks both against the DBC.
constexpr double kMeasuredForceQuantum = 0.1;
constexpr double kForceFrameQuantum = 0.5;

struct SynthRun {
  PaperType type{kTypes[2]};
  bool cohesive{false};
  malt::Shape shape{malt::Shape::cone};
  double noise{0.01};       ///< σ of the relative force noise [-]
  int outliers{0};          ///< samples replaced by 3 F or by 0 (alternately), after the first 30 %
  double offset{0.0};       ///< true free surface at z = offset [m]
  double quantum{0.0};      ///< force rounded to this [N]; 0: not rounded
  double depth_end{0.0};    ///< deepest nominal depth [m]; 0: 1.5 tip heights
  int samples{600};
  std::uint32_t seed{1};
};

struct Truth {
  double phi{};       ///< [rad]
  double cohesion{};  ///< C' [Pa]
  malt::FailureMode mode{};
  double tip_height{};
};

struct Sample {
  double z, force;
};

inline malt::Intruder intruder_of(malt::Shape shape) {
  malt::Intruder t;  // 30° tip, Table 2 dimensions
  t.shape = shape;
  if (shape != malt::Shape::cone) t.base_half_width = 0.025;
  return t;
}

inline malt::Options options_of(const PaperType& p) { return malt::Options::modified(p.mode); }

inline Truth truth_of(const SynthRun& r) {
  malt::Modeld m;
  malt::Modeld::configure(soil_of(r.type, r.cohesive), intruder_of(r.shape), options_of(r.type), m);
  return Truth{r.type.phi_deg * kDeg, m.coefficients().bulk_cohesion, r.type.mode, m.geometry().tip_height()};
}

inline std::vector<Sample> synthesize(const SynthRun& r) {
  malt::Modeld m;
  malt::Modeld::configure(soil_of(r.type, r.cohesive), intruder_of(r.shape), options_of(r.type), m);
  const double z_end = r.depth_end > 0 ? r.depth_end : 1.5 * m.geometry().tip_height();
  std::mt19937 rng(r.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Sample> out;
  out.reserve(static_cast<std::size_t>(r.samples));
  const int first_outlier = r.samples * 3 / 10;
  const int spacing = r.outliers > 0 ? (r.samples - first_outlier) / (r.outliers + 1) : 0;
  for (int i = 1; i <= r.samples; ++i) {
    const double z = z_end * i / r.samples;
    double f = m.force(z - r.offset).force * (1.0 + r.noise * gauss(rng));
    const int k = i - first_outlier;
    if (r.outliers > 0 && k > 0 && k % spacing == 0 && k / spacing <= r.outliers) f = (k / spacing) % 2 ? 3.0 * f : 0.0;
    if (r.quantum > 0) f = std::round(f / r.quantum) * r.quantum;
    out.push_back(Sample{z, std::fmax(f, 0.0)});  // the frame's force is unsigned
  }
  return out;
}

/// Soil, intruder and options the identifier is configured with: the true
/// ones, except what it identifies.
inline malt::Soil known_soil_of(const PaperType& p) {
  malt::Soil s = soil_of(p, false);
  s.friction_angle = 30.0 * kDeg;  // unknown to it; any valid value
  return s;
}

}  // namespace malt_test
