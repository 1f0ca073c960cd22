// The physical effects a scene can ask for, as compile-time flags. A scene's
// list of effects picks one instantiation of the contact kernel
// (contact_kernel.hpp), so an absent effect costs nothing in the inner loop:
// its code is removed by `if constexpr`, not skipped by a runtime test. A new
// effect takes the next bit (raise kEffectCount), a name and a flag in
// Effects; docs/simulator.md ("Adding an effect") lists the rest.
#pragma once
#include <cstdint>
#include <string>

namespace malt::sim {

enum Effect : std::uint32_t {
  kDamping = 1U << 0,     ///< normal and tangential dashpots from the restitution coefficient
  kTangential = 1U << 1,  ///< Mindlin tangential spring with Coulomb limit (μ)
  kRolling = 1U << 2,     ///< rolling resistance of Eq. 2 (M_r)
  kTwisting = 1U << 3,    ///< twisting resistance of Eq. 2 (M_s)
  kCohesion = 1U << 4,    ///< cohesion of Eq. 3 with its separation tail
};
constexpr std::uint32_t kEffectCount = 5;
constexpr std::uint32_t kAllEffects = (1U << kEffectCount) - 1;
/// Each effect's name (bit b: kEffectNames[b]), as scenes and logs spell it.
constexpr const char* kEffectNames[kEffectCount] = {"damping", "tangential", "rolling", "twisting", "cohesion"};

/// The effects of one kernel instantiation. Hertz normal elasticity and
/// gravity are always on: without them there is no granular bed.
template <std::uint32_t Mask>
struct Effects {
  static constexpr bool damping = (Mask & kDamping) != 0;
  static constexpr bool tangential = (Mask & kTangential) != 0;
  static constexpr bool rolling = (Mask & kRolling) != 0;
  static constexpr bool twisting = (Mask & kTwisting) != 0;
  static constexpr bool cohesion = (Mask & kCohesion) != 0;
  static constexpr std::uint32_t mask = Mask;
};

const char* effect_name(Effect e);
/// "hertz,damping,tangential" style list for headers and logs.
std::string effect_list(std::uint32_t mask);

}  // namespace malt::sim
