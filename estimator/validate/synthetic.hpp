// Synthetic DEM runs made from the model itself, with a known answer:
// F_DEM = F_modified(z) / k_true · (1 + noise·N(0, 1)), so the validator's
// modified-model k must come out ≈ k_true. With `faults`, the stream also
// carries every kind of bad input the validator must diagnose.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "paper/conditions.hpp"

namespace malt::validate {

struct SyntheticOptions {
  double k_true{1.3};        ///< F_model / F_DEM [-]
  double noise{0.02};        ///< relative Gaussian noise on F_DEM [-]
  std::uint32_t seed{1};     ///< fixed seed: the same stream every run
  int samples_per_run{50};   ///< samples from z = 0 to the tip height
  bool faults{false};        ///< add corrupt, duplicate, orphan, unknown and rejected input
  std::string run_id_suffix; ///< appended to every run id, e.g. "-seed2" (a study's seed)
};

struct LcmMessage {
  std::int64_t utime{0};  ///< [us]
  std::string channel;
  std::vector<std::uint8_t> bytes;
};

std::vector<LcmMessage> synthetic_stream(const std::vector<paper::Condition>& conditions, const SyntheticOptions& opt);

/// A small paper-like set: 4 types x dry/cohesive x cone at 30° and 60° (16 runs).
std::vector<paper::Condition> small_condition_set();

}  // namespace malt::validate
