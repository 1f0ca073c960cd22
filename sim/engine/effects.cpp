#include "engine/effects.hpp"

namespace malt::sim {

const char* effect_name(Effect e) {
  switch (e) {
    case kDamping: return "damping";
    case kTangential: return "tangential";
    case kRolling: return "rolling";
    case kTwisting: return "twisting";
    case kCohesion: return "cohesion";
  }
  return "?";
}

std::string effect_list(std::uint32_t mask) {
  std::string s = "hertz";
  for (std::uint32_t b = 0; b < kEffectCount; ++b)
    if (mask & (1U << b)) s += std::string(",") + effect_name(static_cast<Effect>(1U << b));
  return s;
}

}  // namespace malt::sim
