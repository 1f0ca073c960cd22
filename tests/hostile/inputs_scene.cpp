// Hostile inputs (issue 19, item 12): scene files that used to be accepted
// and then crashed, ran on meaningless physics or blew up seconds later are
// refused up front, with the file, the real line and the key.
#include <gtest/gtest.h>

#include <string>

#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"

namespace {
using namespace malt::sim;

// A small valid scene; each test changes or appends one thing.
const std::string kBase = R"([scene]
name = "hostile"
[material]
youngs_modulus = 1e7
[bed]
size_x = 0.012
size_y = 0.012
particles = 250
[engine]
timestep = 2e-5
[intruder]
base_half_width = 0.003
body_length = 0.01
)";

std::string refusal(const std::string& text) {
  Scene s;
  std::string error;
  EXPECT_FALSE(parse_scene(text, "hostile.toml", s, error)) << "accepted:\n" << text;
  return error;
}

bool starts_with(const std::string& s, const std::string& head) { return s.rfind(head, 0) == 0; }

TEST(InputsScene, TheBaseSceneIsAccepted) {
  Scene s;
  std::string error;
  EXPECT_TRUE(parse_scene(kBase, "hostile.toml", s, error)) << error;
}

// std::discrete_distribution with all weights zero is undefined behaviour.
TEST(InputsScene, ANumberRatioOfAllZerosIsRefused) {
  const std::string text = R"([material]
youngs_modulus = 1e7
[bed]
size_x = 0.012
size_y = 0.012
number_ratio = [0, 0, 0]
[engine]
timestep = 2e-5
[intruder]
base_half_width = 0.003
)";
  const std::string error = refusal(text);
  EXPECT_TRUE(starts_with(error, "hostile.toml:6: bed.number_ratio needs at least one entry > 0")) << error;
}

TEST(InputsScene, AnIntruderWiderThanTheBoxIsRefused) {
  std::string text = kBase;
  text.replace(text.find("base_half_width = 0.003"), 23, "base_half_width = 0.007");  // 14 mm in a 12 mm box
  const std::string error = refusal(text);
  EXPECT_TRUE(starts_with(error, "hostile.toml:12: intruder is 14 mm wide along x, not narrower than the periodic box "
                                 "(bed.size_x = 12 mm)"))
      << error;
}

TEST(InputsScene, ATriangularPrismLongerThanTheBoxIsRefused) {
  const std::string error = refusal(kBase + "shape = \"triangular_prism\"\nprism_length = 0.02\n");
  EXPECT_NE(error.find("hostile.toml:15: intruder is 20 mm wide along y"), std::string::npos) << error;
}

// With every size a default, the default intruder (R = 28.6 mm) does not fit
// the default 40 mm box: said without a made-up line number.
TEST(InputsScene, DefaultsThatDoNotFitAreRefusedNamingOnlyTheFile) {
  const std::string error = refusal("[material]\nyoungs_modulus = 1e7\n[engine]\ntimestep = 2e-5\n");
  EXPECT_TRUE(starts_with(error, "hostile.toml: intruder is 57.2 mm wide")) << error;
}

TEST(InputsScene, GrainCohesionWithoutTheCohesionEffectIsAnError) {
  const std::string text = R"([material]
youngs_modulus = 1e7
[grains]
friction = 0.5
cohesion = 800
[bed]
size_x = 0.012
size_y = 0.012
[engine]
timestep = 2e-5
[intruder]
base_half_width = 0.003
)";
  const std::string error = refusal(text);
  EXPECT_TRUE(starts_with(error, "hostile.toml:5: grains.cohesion is 800 Pa but effects.cohesion is off")) << error;
  // With the effect on, the same scene is accepted.
  Scene s;
  std::string e;
  EXPECT_TRUE(parse_scene(text + "[effects]\ncohesion = true\n", "hostile.toml", s, e)) << e;
}

// Mismatched lengths named ":0:" when bed.number_ratio was left at its default.
TEST(InputsScene, MismatchedDiametersAndRatiosNameTheirRealLine) {
  const std::string only_diameters = R"([material]
youngs_modulus = 1e7
[bed]
size_x = 0.012
diameters = [1.7e-3, 2.0e-3]
)";
  std::string error = refusal(only_diameters);
  EXPECT_TRUE(starts_with(error, "hostile.toml:5: bed.number_ratio must have one entry per bed.diameters entry (3 "
                                 "against 2)"))
      << error;
  error = refusal("[bed]\n\nnumber_ratio = [1, 1]\n");
  EXPECT_TRUE(starts_with(error, "hostile.toml:3: bed.number_ratio must have one entry per bed.diameters entry"))
      << error;
}

// A box side narrower than two of the largest grains: the grains at one
// height cannot keep clear of each other's periodic images, and the run
// ended in an "overlap blow-up ... time step too large" seconds in (3 mm
// here: measured after 1 s of simulated time), instead of a refusal.
TEST(InputsScene, ABedThatCannotHoldItsGrainsIsRefusedUpFront) {
  std::string text = kBase;
  text.replace(text.find("size_y = 0.012"), 14, "size_y = 0.003");
  const std::string error = refusal(text);
  EXPECT_TRUE(starts_with(error, "hostile.toml:7: bed.size_y = 3 mm cannot hold the grains: 2 of the largest (2.3 mm) "
                                 "side by side need 4.6 mm"))
      << error;
  // Scaled-down grains fit the same box.
  Scene s;
  std::string e;
  text.replace(text.find("[engine]"), 8, "diameter_scale = 0.6\n[engine]");
  text.replace(text.find("base_half_width = 0.003"), 23, "base_half_width = 0.0012");
  EXPECT_TRUE(parse_scene(text, "hostile.toml", s, e)) << e;
}

// Found by fuzz_scene's kind of input: a box far wider than its grains
// fill (10 m of 10 µm grains) made the neighbour grid ask for one cell per
// grain width squared, ~2e11 cells: std::bad_alloc, an abort. The grid now
// takes larger cells instead (engine/neighbor_list.cpp, CellGrid).
TEST(InputsScene, ABoxFarWiderThanItsGrainsFillRainsAndSteps) {
  const std::string text = R"([material]
youngs_modulus = 1e7
[bed]
size_x = 10
size_y = 10
particles = 20
diameters = [1e-5]
number_ratio = [1]
[engine]
timestep = 1e-7
)";
  Scene s;
  std::string error;
  ASSERT_TRUE(parse_scene(text, "sparse.toml", s, error)) << error;
  PenetrationRun run(s);
  run.start();
  StepError step_error;
  EXPECT_TRUE(run.world().step(step_error)) << step_error.message();
  EXPECT_EQ(run.world().particles().size(), 20U);
}

}  // namespace
