#include "engine/effects.hpp"

namespace malt::sim {

const char* effect_name(Effect e) {
  for (std::uint32_t b = 0; b < kEffectCount; ++b)
    if (e == (1U << b)) return kEffectNames[b];
  return "?";
}

std::string effect_list(std::uint32_t mask) {
  std::string s = "hertz";
  for (std::uint32_t b = 0; b < kEffectCount; ++b)
    if (mask & (1U << b)) s += std::string(",") + kEffectNames[b];
  return s;
}

}  // namespace malt::sim
