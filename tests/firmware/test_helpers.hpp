// Shared fixtures of the firmware_lib tests: the paper's four bed types.
#pragma once
#include "malt/malt.hpp"

namespace malt_test {

constexpr double kDeg = malt::limits::deg;

struct PaperType {
  char name;
  double phi_deg;
  double mu_gg;   // grain friction, Table 1
  double cohesion;  // cohesive runs, C/μ_gg = 1000 Pa
  malt::FailureMode mode;  // Table 7 assignment
};

constexpr PaperType kTypes[4] = {
    {'A', 17.3, 0.1, 100.0, malt::FailureMode::punching},
    {'B', 25.0, 0.2, 200.0, malt::FailureMode::punching},
    {'C', 35.6, 0.8, 800.0, malt::FailureMode::general},
    {'D', 38.6, 1.0, 1000.0, malt::FailureMode::general},
};

template <typename T = double>
malt::SoilT<T> soil_of(const PaperType& p, bool cohesive) {
  malt::SoilT<T> s;
  s.friction_angle = static_cast<T>(p.phi_deg * kDeg);
  s.grain_friction = static_cast<T>(p.mu_gg);
  s.cohesion = cohesive ? static_cast<T>(p.cohesion) : T(0);
  return s;
}

}  // namespace malt_test
