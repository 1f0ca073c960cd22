// The tiny penetration scene of the run tests: ~250 soft grains in a 12 mm
// box and a small cone, well under a second (soft grains allow a large
// step; the tests also run under the sanitizers).
#pragma once

namespace malt::sim::test {
inline constexpr const char* kTinyScene = R"(
[scene]
name = "tiny"
seed = 3
[material]
youngs_modulus = 1e7
[grains]
friction = 0.5
rolling_shape = 0.3
[bed]
size_x = 0.012
size_y = 0.012
particles = 250
[engine]
timestep = 2e-5
[preparation]
settle_speed = 0.05
relax_time = 0.004
[intruder]
shape = "cone"
tip_half_angle_deg = 30
base_half_width = 0.003
body_length = 0.01
[penetration]
velocity = 0.1
start_gap = 0.0005
target_depth = 0.002
sample_dz = 0.0005
)";
}  // namespace malt::sim::test
