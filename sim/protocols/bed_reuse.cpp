#include "protocols/bed_reuse.hpp"

#include <cstdio>

namespace malt::sim {
namespace {
std::string differs(const char* key, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s differs: bed %.9g, scene %.9g", key, a, b);
  return buf;
}
}  // namespace

std::string bed_mismatch(const Scene& bed, const Scene& run) {
  const WorldSettings &a = bed.world, &b = run.world;
  const std::pair<const char*, std::pair<double, double>> keys[] = {
      {"scene.seed", {bed.seed, run.seed}},
      {"material.youngs_modulus", {a.material.youngs_modulus, b.material.youngs_modulus}},
      {"material.poisson_ratio", {a.material.poisson_ratio, b.material.poisson_ratio}},
      {"material.restitution", {a.material.restitution, b.material.restitution}},
      {"material.density", {a.material.density, b.material.density}},
      {"grains.friction", {a.grains.friction, b.grains.friction}},
      {"grains.rolling_shape", {a.grains.rolling_shape, b.grains.rolling_shape}},
      {"grains.rolling_radius (0 reduced, 1 grain)",
       {static_cast<double>(a.grains.rolling_radius), static_cast<double>(b.grains.rolling_radius)}},
      {"grains.cohesion", {a.grains.cohesion, b.grains.cohesion}},
      {"grains.cohesion_range", {a.grains.cohesion_range, b.grains.cohesion_range}},
      {"effects (bit mask)", {static_cast<double>(a.effects), static_cast<double>(b.effects)}},
      {"engine.timestep", {a.timestep, b.timestep}},
      {"engine.gravity", {a.gravity, b.gravity}},
      {"engine.skin_fraction", {a.skin_fraction, b.skin_fraction}},
      {"bed.size_x", {bed.bed.size_x, run.bed.size_x}},
      {"bed.size_y", {bed.bed.size_y, run.bed.size_y}},
      {"bed.particles", {static_cast<double>(bed.bed.particles), static_cast<double>(run.bed.particles)}},
      {"bed.diameter_scale", {bed.bed.diameter_scale, run.bed.diameter_scale}},
      {"preparation.rain_friction", {bed.preparation.rain_friction, run.preparation.rain_friction}},
      {"preparation.rain_rolling_shape", {bed.preparation.rain_rolling_shape, run.preparation.rain_rolling_shape}},
      {"preparation.settle_speed", {bed.preparation.settle_speed, run.preparation.settle_speed}},
      {"preparation.relax_time", {bed.preparation.relax_time, run.preparation.relax_time}},
  };
  for (const auto& [key, v] : keys)
    if (v.first != v.second) return differs(key, v.first, v.second);
  if (bed.bed.diameters != run.bed.diameters) return "bed.diameters differ";
  if (bed.bed.number_ratio != run.bed.number_ratio) return "bed.number_ratio differs";
  return "";
}

}  // namespace malt::sim
